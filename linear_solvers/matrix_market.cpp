// Matrix Market reader and writer (see matrix_market.hpp). Plain streams; %.17g keeps doubles
// exact.
#include "linear_solvers/matrix_market.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace mpslab {
namespace {

constexpr const char* symmetry_comment = "% mpslab symmetry: symmetric";

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::unique_ptr<std::FILE, FileCloser> open_for_writing(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "w"));
  if (!file)
    throw std::runtime_error("cannot write Matrix Market file '" + path + "'");
  return file;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

[[noreturn]] void malformed(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

struct Header {
  std::string format;   // coordinate | array
  std::string symmetry; // general | symmetric
  bool mpslab_symmetric = false;
};

// Reads the banner and the comment lines; leaves the stream at the size line.
Header read_header(std::istream& in, const std::string& path, int& line_number) {
  std::string line;
  if (!std::getline(in, line))
    malformed(path, 1, "empty file");
  line_number = 1;
  std::istringstream banner(line);
  std::string tag, object, format, field, symmetry;
  banner >> tag >> object >> format >> field >> symmetry;
  if (tag != "%%MatrixMarket")
    malformed(path, 1, "missing %%MatrixMarket banner");
  Header header{lower(format), lower(symmetry)};
  if (lower(field) != "real" && lower(field) != "integer")
    malformed(path, 1, "only real or integer fields are supported, got '" + field + "'");
  if (header.symmetry != "general" && header.symmetry != "symmetric")
    malformed(path, 1, "only general or symmetric matrices are supported, got '" + symmetry + "'");
  while (in.peek() == '%') {
    std::getline(in, line);
    ++line_number;
    if (line.rfind(symmetry_comment, 0) == 0)
      header.mpslab_symmetric = true;
  }
  return header;
}

} // namespace

void write_matrix_market(const std::string& path, const SparseMatrix& A, MatrixSymmetry symmetry) {
  auto file = open_for_writing(path);
  std::fprintf(file.get(), "%%%%MatrixMarket matrix coordinate real general\n");
  if (symmetry == MatrixSymmetry::symmetric)
    std::fprintf(file.get(), "%s\n", symmetry_comment);
  std::fprintf(file.get(), "%ld %ld %ld\n", static_cast<long>(A.rows()),
               static_cast<long>(A.cols()), static_cast<long>(A.nonZeros()));
  for (int row = 0; row < A.outerSize(); ++row)
    for (SparseMatrix::InnerIterator it(A, row); it; ++it)
      std::fprintf(file.get(), "%d %d %.17g\n", row + 1, static_cast<int>(it.col()) + 1,
                   it.value());
  if (std::ferror(file.get()))
    throw std::runtime_error("error writing '" + path + "'");
}

void write_matrix_market_vector(const std::string& path, const Eigen::VectorXd& v) {
  auto file = open_for_writing(path);
  std::fprintf(file.get(), "%%%%MatrixMarket matrix array real general\n%ld 1\n",
               static_cast<long>(v.size()));
  for (Eigen::Index i = 0; i < v.size(); ++i)
    std::fprintf(file.get(), "%.17g\n", v[i]);
  if (std::ferror(file.get()))
    throw std::runtime_error("error writing '" + path + "'");
}

MatrixMarketSystem read_matrix_market(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot open Matrix Market file '" + path + "'");
  int line_number = 0;
  const Header header = read_header(in, path, line_number);
  if (header.format != "coordinate")
    malformed(path, 1, "a sparse matrix must be in coordinate format");
  long rows = 0, cols = 0, entries = 0;
  ++line_number;
  if (!(in >> rows >> cols >> entries) || rows < 0 || cols < 0 || entries < 0)
    malformed(path, line_number, "bad size line");
  const bool mirror = header.symmetry == "symmetric";
  std::vector<Eigen::Triplet<double, int>> triplets;
  triplets.reserve(static_cast<std::size_t>(mirror ? 2 * entries : entries));
  for (long k = 0; k < entries; ++k) {
    ++line_number;
    long i = 0, j = 0;
    double value = 0.0;
    if (!(in >> i >> j >> value))
      malformed(path, line_number, "expected 'row column value'");
    if (i < 1 || i > rows || j < 1 || j > cols)
      malformed(path, line_number, "index out of range");
    triplets.emplace_back(static_cast<int>(i - 1), static_cast<int>(j - 1), value);
    if (mirror && i != j)
      triplets.emplace_back(static_cast<int>(j - 1), static_cast<int>(i - 1), value);
  }
  MatrixMarketSystem system;
  system.A.resize(rows, cols);
  system.A.setFromTriplets(triplets.begin(), triplets.end());
  system.A.makeCompressed();
  system.symmetry =
      (mirror || header.mpslab_symmetric) ? MatrixSymmetry::symmetric : MatrixSymmetry::general;
  return system;
}

Eigen::VectorXd read_matrix_market_vector(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot open Matrix Market file '" + path + "'");
  int line_number = 0;
  const Header header = read_header(in, path, line_number);
  if (header.format != "array")
    malformed(path, 1, "a vector must be in array format");
  long rows = 0, cols = 0;
  ++line_number;
  if (!(in >> rows >> cols) || rows < 0 || cols != 1)
    malformed(path, line_number, "bad size line");
  Eigen::VectorXd v(rows);
  for (long i = 0; i < rows; ++i) {
    ++line_number;
    if (!(in >> v[i]))
      malformed(path, line_number, "expected a value");
  }
  return v;
}

} // namespace mpslab
