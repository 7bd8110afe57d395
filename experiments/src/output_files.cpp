#include "experiments/src/output_files.hpp"

#include "experiments/src/hashing.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mpslab {

std::string write_error(const std::string& path, const char* what) {
  const int error = errno;
  return fmt::format("{}: {} ({})", path, what,
                     error ? std::strerror(error) : "the stream reported an error");
}

void write_file_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".partial";
  std::error_code ec;
  {
    errno = 0;
    std::ofstream out(temporary, std::ios::binary);
    if (!out)
      throw std::runtime_error(write_error(path, "cannot write"));
    out << content;
    out.flush();
    out.close();
    if (!out) {
      const std::string message = write_error(path, "write failed, the file is incomplete");
      std::filesystem::remove(temporary, ec);
      throw std::runtime_error(message);
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(
        fmt::format("{}: cannot rename the written file into place ({})", path, ec.message()));
  }
}

namespace {

template <class Get>
void data_array(std::string& out, const char* type, const std::string& name, int components,
                std::size_t n, Get&& get) {
  out += fmt::format(
      "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"ascii\">\n",
      type, name, components);
  for (std::size_t i = 0; i < n; ++i) {
    out += "          ";
    get(out, i);
    out += '\n';
  }
  out += "        </DataArray>\n";
}

} // namespace

void SnapshotWriter::write(const ParticleCloud<2>& c, double time,
                           const std::vector<ScalarField>& extra) {
  const std::size_t n = c.size();
  const std::string file = fmt::format("{}_{:04d}.vtu", stem_, entries_.size());
  std::string out;
  out.reserve(n * 200 + 1024);
  out += "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" "
         "byte_order=\"LittleEndian\">\n";
  out += fmt::format(
      "  <UnstructuredGrid>\n    <FieldData>\n      <DataArray type=\"Float64\" Name=\"TimeValue\" "
      "NumberOfTuples=\"1\" format=\"ascii\">{:.9g}</DataArray>\n    </FieldData>\n",
      time);
  out +=
      fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n      <Points>\n", n, n);
  data_array(out, "Float64", "position", 3, n, [&](std::string& s, std::size_t i) {
    s += fmt::format("{:.9g} {:.9g} 0", c.position[i].x(), c.position[i].y());
  });
  out += "      </Points>\n      <Cells>\n";
  data_array(out, "Int64", "connectivity", 1, n,
             [](std::string& s, std::size_t i) { s += fmt::format("{}", i); });
  data_array(out, "Int64", "offsets", 1, n,
             [](std::string& s, std::size_t i) { s += fmt::format("{}", i + 1); });
  data_array(out, "UInt8", "types", 1, n, [](std::string& s, std::size_t) { s += "1"; });
  out += "      </Cells>\n      <PointData>\n";
  data_array(out, "Int32", "kind", 1, n, [&](std::string& s, std::size_t i) {
    s += fmt::format("{}", static_cast<int>(c.kind[i]));
  });
  data_array(out, "Float64", "diameter", 1, n,
             [&](std::string& s, std::size_t i) { s += fmt::format("{:.9g}", c.diameter[i]); });
  data_array(out, "Float64", "density", 1, n,
             [&](std::string& s, std::size_t i) { s += fmt::format("{:.9g}", c.density[i]); });
  data_array(out, "Float64", "pressure", 1, n,
             [&](std::string& s, std::size_t i) { s += fmt::format("{:.9g}", c.pressure[i]); });
  data_array(out, "Float64", "velocity", 3, n, [&](std::string& s, std::size_t i) {
    s += fmt::format("{:.9g} {:.9g} 0", c.velocity[i].x(), c.velocity[i].y());
  });
  data_array(out, "Float64", "angular_velocity", 1, n, [&](std::string& s, std::size_t i) {
    s += fmt::format("{:.9g}", c.angular_velocity[i]);
  });
  data_array(out, "Int32", "group", 1, n,
             [&](std::string& s, std::size_t i) { s += fmt::format("{}", c.group[i]); });
  for (const auto& field : extra)
    data_array(out, "Float64", field.name, 1, n,
               [&](std::string& s, std::size_t i) { s += fmt::format("{:.9g}", field.values[i]); });
  out += "      </PointData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  write_file_atomically(folder_ + "/" + file, out);

  entries_.emplace_back(time, file);
  hashes_.push_back(fnv1a_64(out));
  std::string pvd =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\">\n  <Collection>\n";
  for (const auto& [t, f] : entries_)
    pvd +=
        fmt::format("    <DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", t, f);
  pvd += "  </Collection>\n</VTKFile>\n";
  write_file_atomically(folder_ + "/" + stem_ + ".pvd", pvd);
}

TimeSeriesWriter::TimeSeriesWriter(const std::string& path, std::vector<std::string> columns)
    : path_(path), columns_(std::move(columns)) {
  errno = 0;
  out_.open(path);
  if (!out_)
    throw std::runtime_error(write_error(path, "cannot write"));
  const std::string header = fmt::format("{}\n", fmt::join(columns_, ","));
  out_ << header;
  hash_ = fnv1a_64(header);
  check("write failed");
}

std::uint64_t file_prefix_hash(const std::string& path, std::uintmax_t bytes) {
  std::ifstream in(path, std::ios::binary);
  std::uint64_t h = fnv1a_64_basis;
  std::string block(1 << 16, '\0');
  std::uintmax_t left = bytes;
  while (in && left > 0) {
    in.read(block.data(),
            static_cast<std::streamsize>(std::min<std::uintmax_t>(left, block.size())));
    const auto got = static_cast<std::size_t>(in.gcount());
    h = fnv1a_64(std::string_view(block.data(), got), h);
    left -= got;
  }
  if (left > 0)
    throw std::invalid_argument(fmt::format("{}: cannot read its first {} bytes", path, bytes));
  return h;
}

void reopen_for_append(const std::string& path, std::uintmax_t bytes, std::ofstream& out) {
  std::error_code ec;
  std::filesystem::resize_file(path, bytes, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("{}: cannot cut back to {} bytes ({})", path, bytes, ec.message()));
  errno = 0;
  out.open(path, std::ios::app);
  if (!out)
    throw std::runtime_error(write_error(path, "cannot append"));
}

TimeSeriesWriter::TimeSeriesWriter(const std::string& path, std::vector<std::string> columns,
                                   std::uintmax_t bytes, std::uint64_t hash)
    : path_(path), columns_(std::move(columns)), hash_(hash) {
  reopen_for_append(path, bytes, out_);
}

void TimeSeriesWriter::check(const char* what) {
  if (!out_)
    throw std::runtime_error(write_error(path_, what));
}

void TimeSeriesWriter::flush() {
  errno = 0;
  out_.flush();
  check("write failed, the file is incomplete");
}

void TimeSeriesWriter::close() {
  flush();
  out_.close();
  check("write failed on close, the file is incomplete");
}

std::uintmax_t TimeSeriesWriter::bytes_written() {
  flush();
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path_, ec);
  if (ec)
    throw std::runtime_error(fmt::format("{}: cannot read its size ({})", path_, ec.message()));
  return size;
}

void TimeSeriesWriter::write(const std::vector<double>& values) {
  std::string line;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k)
      line += ',';
    line += std::isnan(values[k]) ? std::string("nan") : fmt::format("{:.10g}", values[k]);
  }
  line += '\n';
  errno = 0;
  out_ << line;
  hash_ = fnv1a_64(line, hash_);
  check("write failed, the file is incomplete");
}

} // namespace mpslab
