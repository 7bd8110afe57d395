// Driver of the solver-comparison experiment (README.md in this folder).
//
//   solver_comparison case --kind classic|emps --n N --solver NAME [--config LABEL] [--petsc
//   "OPTIONS"]
//                          [--tolerance 1e-8] [--max-iterations 100000] [--cap SECONDS] [--seed S]
//                          [--matrix A.mtx --rhs b.mtx] [--dump DIR] [--cache DIR] --out cases.csv
//       builds one PPE-like system (or reads one from Matrix Market), runs compute() and solve() of
//       one registered solver and appends one row to cases.csv (rank 0 only): setup and solve wall
//       times, iterations, the true relative residual, and describe(). A case that outruns --cap
//       seconds (set-up plus solve) is recorded as status "timeout" and the process exits with code
//       124; a refused matrix is recorded as "refused".
//       --dump writes the system as Matrix Market (for outside tools); --cache keeps a binary copy
//       of each generated system so the cases of one (kind, N) build it once.
//   solver_comparison fit --in cases.csv --out fits.csv [--min-n 10000]
//       GSL least-squares slope of log10(time) against log10(N) per configuration, kind and rank
//       count.
//
// The systems (synthetic; the MPS step's own PPE systems are written by solver.dump_time): a water
// column of N fluid particles on a square lattice of spacing l0 (width : height = 1 : 2), each
// particle moved by a seeded uniform jitter of
// +-0.1 l0, the top two rows Dirichlet (free surface, p = 0: identity rows, their columns
// eliminated). Classic MPS Laplacian weights w(r, re l0) = re l0 / r - 1, re = 3.1, within the
// cloud, density 1000 kg/m3:
//   classic: -(1/rho) lap p_i = -(2d / (rho lambda0 n0)) sum_j w_ij (p_j - p_i)      symmetric
//   emps:    -(1/rho) lap p_i = -(2d / (rho sum_j r_ij^2 w_ij)) sum_j w_ij (p_j - p_i) row-scaled:
//   non-symmetric
// Right-hand side (1/dt^2) (n*_i - n0)/n0 with dt = 1e-3 s and a seeded uniform density deviation
// in +-1e-3.
#include "linear_solvers/linear_solver.hpp"
#include "linear_solvers/matrix_market.hpp"
#include "linear_solvers/petsc_session.hpp"

#include <gsl/gsl_fit.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

using namespace mpslab;

namespace {

constexpr double l0 = 0.005;       // m, the fluid particle diameter of Toyota & Kobayashi's case
constexpr double re_lap = 3.1;     // Laplacian radius in l0
constexpr double density = 1000.0; // kg/m3
constexpr double dt = 1e-3;        // s
constexpr double jitter = 0.1;     // l0
constexpr double deviation = 1e-3; // |n* - n0| / n0
constexpr int surface_rows = 2;

double weight(double r, double R) {
  return (r > 0.0 && r < R) ? R / r - 1.0 : 0.0;
}

struct Rng {
  explicit Rng(unsigned long seed) : rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free) {
    gsl_rng_set(rng.get(), seed);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * gsl_rng_uniform(rng.get()); }
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng;
};

struct System {
  SparseMatrix A;
  Eigen::VectorXd b;
  MatrixSymmetry symmetry = MatrixSymmetry::general;
};

// n0 and lambda0 = sum r^2 w / sum w on the perfect lattice around one particle (docs/method.md
// section 2).
std::pair<double, double> lattice_reference(double R) {
  double n0 = 0.0, r2w = 0.0;
  const int reach = static_cast<int>(std::ceil(R / l0));
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j) {
      const double r = l0 * std::hypot(i, j);
      n0 += weight(r, R);
      r2w += r * r * weight(r, R);
    }
  return {n0, r2w / n0};
}

System water_column(const std::string& kind, long target, unsigned long seed) {
  if (kind != "classic" && kind != "emps")
    throw std::invalid_argument("--kind must be classic or emps");
  const int nx = std::max(2, static_cast<int>(std::lround(std::sqrt(target / 2.0))));
  const int ny = 2 * nx;
  const int n = nx * ny;
  Rng rng(seed);
  std::vector<double> x(n), y(n);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      x[j * nx + i] = (i + 0.5 + rng.uniform(-jitter, jitter)) * l0;
      y[j * nx + i] = (j + 0.5 + rng.uniform(-jitter, jitter)) * l0;
    }
  const auto is_dirichlet = [&](int k) { return k / nx >= ny - surface_rows; };
  // Cell list, cell size R.
  const double R = re_lap * l0;
  const int cx = static_cast<int>(std::ceil((nx + 1) * l0 / R)) + 1;
  const int cy = static_cast<int>(std::ceil((ny + 1) * l0 / R)) + 1;
  const auto cell_of = [&](int k) {
    const int i = std::clamp(static_cast<int>((x[k] + l0) / R), 0, cx - 1);
    const int j = std::clamp(static_cast<int>((y[k] + l0) / R), 0, cy - 1);
    return std::pair{i, j};
  };
  std::vector<int> start(cx * cy + 1, 0), members(n);
  for (int k = 0; k < n; ++k) {
    const auto [i, j] = cell_of(k);
    ++start[j * cx + i + 1];
  }
  for (int c = 0; c < cx * cy; ++c)
    start[c + 1] += start[c];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int k = 0; k < n; ++k) {
      const auto [i, j] = cell_of(k);
      members[fill[j * cx + i]++] = k;
    }
  }
  const auto [n0, lambda0] = lattice_reference(R);
  const double d = 2.0;
  System system;
  system.symmetry = kind == "classic" ? MatrixSymmetry::symmetric : MatrixSymmetry::general;
  system.A.resize(n, n);
  system.A.reserve(static_cast<Eigen::Index>(n) * 30);
  system.b.resize(n);
  std::vector<std::pair<int, double>> row;
  for (int k = 0; k < n; ++k) {
    system.A.startVec(k);
    if (is_dirichlet(k)) {
      system.A.insertBack(k, k) = 1.0;
      system.b[k] = 0.0;
      continue;
    }
    row.clear();
    double sum_w = 0.0, sum_r2w = 0.0;
    const auto [ci, cj] = cell_of(k);
    for (int j = std::max(0, cj - 1); j <= std::min(cy - 1, cj + 1); ++j)
      for (int i = std::max(0, ci - 1); i <= std::min(cx - 1, ci + 1); ++i)
        for (int m = start[j * cx + i]; m < start[j * cx + i + 1]; ++m) {
          const int other = members[m];
          if (other == k)
            continue;
          const double r = std::hypot(x[other] - x[k], y[other] - y[k]);
          const double w = weight(r, R);
          if (w == 0.0)
            continue;
          sum_w += w;
          sum_r2w += r * r * w;
          if (!is_dirichlet(other))
            row.emplace_back(other, w);
        }
    const double scale =
        kind == "classic" ? 2.0 * d / (density * lambda0 * n0) : 2.0 * d / (density * sum_r2w);
    row.emplace_back(k, 0.0);
    std::sort(row.begin(), row.end());
    for (const auto& [column, w] : row)
      system.A.insertBack(k, column) = column == k ? scale * sum_w : -scale * w;
    system.b[k] = rng.uniform(-deviation, deviation) / (dt * dt);
  }
  system.A.finalize();
  system.A.makeCompressed();
  return system;
}

// A binary copy of a generated system, so that the cases of one (kind, N) build it once.
void save_system(const std::string& path, const System& s) {
  std::ofstream out(path + ".part", std::ios::binary);
  const std::int64_t n = s.A.rows(), nnz = s.A.nonZeros(),
                     symmetric = s.symmetry == MatrixSymmetry::symmetric;
  for (const std::int64_t v : {n, nnz, symmetric})
    out.write(reinterpret_cast<const char*>(&v), sizeof v);
  out.write(reinterpret_cast<const char*>(s.A.outerIndexPtr()), (n + 1) * sizeof(int));
  out.write(reinterpret_cast<const char*>(s.A.innerIndexPtr()), nnz * sizeof(int));
  out.write(reinterpret_cast<const char*>(s.A.valuePtr()), nnz * sizeof(double));
  out.write(reinterpret_cast<const char*>(s.b.data()), n * sizeof(double));
  out.close();
  if (!out)
    throw std::runtime_error("cannot write '" + path + "'");
  std::filesystem::rename(path + ".part", path);
}

bool load_system(const std::string& path, System& s) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    return false;
  std::int64_t n = 0, nnz = 0, symmetric = 0;
  for (std::int64_t* v : {&n, &nnz, &symmetric})
    in.read(reinterpret_cast<char*>(v), sizeof *v);
  std::vector<int> outer(n + 1), inner(nnz);
  std::vector<double> values(nnz);
  s.b.resize(n);
  in.read(reinterpret_cast<char*>(outer.data()), (n + 1) * sizeof(int));
  in.read(reinterpret_cast<char*>(inner.data()), nnz * sizeof(int));
  in.read(reinterpret_cast<char*>(values.data()), nnz * sizeof(double));
  in.read(reinterpret_cast<char*>(s.b.data()), n * sizeof(double));
  if (!in)
    throw std::runtime_error("truncated system cache '" + path + "'");
  s.A = Eigen::Map<const SparseMatrix>(n, n, nnz, outer.data(), inner.data(), values.data());
  s.symmetry = symmetric ? MatrixSymmetry::symmetric : MatrixSymmetry::general;
  return true;
}

// ---- command line
// -------------------------------------------------------------------------------------------

struct Arguments {
  std::map<std::string, std::string> values;
  std::string get(const std::string& key, const std::string& fallback = "") const {
    const auto it = values.find(key);
    return it == values.end() ? fallback : it->second;
  }
  std::string require(const std::string& key) const {
    const auto it = values.find(key);
    if (it == values.end())
      throw std::invalid_argument("missing --" + key);
    return it->second;
  }
};

Arguments parse(int argc, char** argv, int first) {
  Arguments args;
  for (int i = first; i < argc; ++i) {
    const std::string token = argv[i];
    if (token.rfind("--", 0) != 0 || i + 1 >= argc)
      throw std::invalid_argument("expected '--key value', got '" + token + "'");
    args.values[token.substr(2)] = argv[++i];
  }
  return args;
}

std::string csv_quote(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

constexpr const char* csv_header =
    "config,solver,kind,ranks,n,nnz,status,setup_s,solve_s,total_s,iterations,relative_residual,"
    "converged,cap_s,describe\n";

struct Row {
  std::string config, solver, kind, status = "running", describe;
  int ranks = 1;
  long n = 0, nnz = 0;
  double setup = NAN, solve = NAN, cap = 0;
  int iterations = -1;
  double residual = NAN;
  bool converged = false;
};

void append_row(const std::string& path, const Row& r) {
  if (mpi_rank() != 0)
    return;
  const bool fresh = !std::filesystem::exists(path);
  std::ofstream out(path, std::ios::app);
  if (!out)
    throw std::runtime_error("cannot write '" + path + "'");
  if (fresh)
    out << csv_header;
  char numbers[256];
  std::snprintf(numbers, sizeof numbers, "%.6g,%.6g,%.6g,%d,%.3e,%d,%g", r.setup, r.solve,
                r.setup + r.solve, r.iterations, r.residual, r.converged ? 1 : 0, r.cap);
  out << r.config << ',' << r.solver << ',' << r.kind << ',' << r.ranks << ',' << r.n << ','
      << r.nnz << ',' << r.status << ',' << numbers << ',' << csv_quote(r.describe) << '\n';
}

// Records a timeout row and ends the process when the case outlives its cap.
class Watchdog {
public:
  Watchdog(double cap_seconds, std::string path, Row& row, std::mutex& row_mutex)
      : thread_([this, cap_seconds, path = std::move(path), &row, &row_mutex] {
          std::unique_lock lock(mutex_);
          if (cv_.wait_for(lock, std::chrono::duration<double>(cap_seconds),
                           [this] { return done_; }))
            return;
          std::lock_guard row_lock(row_mutex);
          row.status = "timeout";
          append_row(path, row);
          std::fprintf(stderr, "%s %s N=%ld: over the %g s cap, recorded as timeout\n",
                       row.config.c_str(), row.kind.c_str(), row.n, cap_seconds);
          std::fflush(nullptr);
          std::_Exit(124);
        }) {}
  ~Watchdog() {
    {
      std::lock_guard lock(mutex_);
      done_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

private:
  std::mutex mutex_;
  std::condition_variable cv_;
  bool done_ = false;
  std::thread thread_;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int run_case(const Arguments& args) {
  Row row;
  row.solver = args.require("solver");
  row.config = args.get("config", row.solver);
  row.kind = args.get("kind", "classic");
  row.cap = std::stod(args.get("cap", "60"));
  const std::string out = args.require("out");
  LinearSolverSettings settings;
  settings.name = row.solver;
  settings.tolerance = std::stod(args.get("tolerance", "1e-8"));
  settings.max_iterations = std::stoi(args.get("max-iterations", "100000"));
  if (!args.get("petsc").empty())
    settings.petsc_options = {args.get("petsc")};
  std::unique_ptr<PetscSession> petsc;
  if (row.solver == "petsc" || std::getenv("OMPI_COMM_WORLD_SIZE"))
    petsc = std::make_unique<PetscSession>();
  row.ranks = mpi_size();

  System system;
  if (!args.get("matrix").empty()) {
    auto read = read_matrix_market(args.get("matrix"));
    system.A = std::move(read.A);
    system.symmetry = read.symmetry;
    system.b = read_matrix_market_vector(args.require("rhs"));
    row.kind = args.get("kind", system.symmetry == MatrixSymmetry::symmetric ? "file_symmetric"
                                                                             : "file_general");
  } else {
    const long target = std::stol(args.require("n"));
    const unsigned long seed = std::stoul(args.get("seed", "2026"));
    const std::string cache = args.get("cache");
    const std::string cached =
        cache + "/" + row.kind + "_" + std::to_string(target) + "_" + std::to_string(seed) + ".bin";
    if (cache.empty() || !load_system(cached, system)) {
      system = water_column(row.kind, target, seed);
      if (!cache.empty() && mpi_rank() == 0) {
        std::filesystem::create_directories(cache);
        save_system(cached, system);
      }
    }
  }
  row.n = system.A.rows();
  row.nnz = system.A.nonZeros();
  if (!args.get("dump").empty() && mpi_rank() == 0) {
    std::filesystem::create_directories(args.get("dump"));
    const std::string stem = args.get("dump") + "/" + row.kind + "_" + std::to_string(row.n);
    write_matrix_market(stem + "_A.mtx", system.A, system.symmetry);
    write_matrix_market_vector(stem + "_b.mtx", system.b);
  }

  auto solver = make_linear_solver(settings);
  std::mutex row_mutex;
  Watchdog watchdog(row.cap, out, row, row_mutex);
  auto start = std::chrono::steady_clock::now();
  try {
    solver->compute(system.A, system.symmetry);
  } catch (const SolverRefusal& e) {
    std::lock_guard lock(row_mutex);
    row.status = "refused";
    row.describe = e.what();
    append_row(out, row);
    return 0;
  }
  {
    std::lock_guard lock(row_mutex);
    row.setup = seconds_since(start);
    row.describe = solver->describe();
  }
  Eigen::VectorXd x;
  start = std::chrono::steady_clock::now();
  const SolveResult result = solver->solve(system.b, x);
  const double solve_time = seconds_since(start);
  std::lock_guard lock(row_mutex);
  row.solve = solve_time;
  row.iterations = result.iterations;
  row.residual = relative_residual(system.A, system.b, x);
  row.converged = result.converged;
  row.status = result.converged ? "ok" : "not_converged";
  append_row(out, row);
  if (mpi_rank() == 0)
    std::printf("%-28s %-7s ranks %d N %8ld setup %8.3f s solve %8.3f s it %6d res %.2e %s\n",
                row.config.c_str(), row.kind.c_str(), row.ranks, row.n, row.setup, row.solve,
                row.iterations, row.residual, row.status.c_str());
  return 0;
}

// ---- fits
// ---------------------------------------------------------------------------------------------------

std::vector<std::string> split_csv_prefix(const std::string& line, std::size_t fields) {
  std::vector<std::string> out;
  std::stringstream stream(line);
  std::string field;
  while (out.size() < fields && std::getline(stream, field, ','))
    out.push_back(field);
  return out;
}

int run_fit(const Arguments& args) {
  std::ifstream in(args.require("in"));
  if (!in)
    throw std::runtime_error("cannot read '" + args.require("in") + "'");
  const long min_n = std::stol(args.get("min-n", "10000"));
  using Key = std::tuple<std::string, std::string, int>;
  std::map<Key, std::vector<std::array<double, 3>>> points; // log10 N, log10 total, log10 solve
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const auto f = split_csv_prefix(line, 13);
    if (f.size() < 13 || f[6] != "ok")
      continue;
    const long n = std::stol(f[4]);
    if (n < min_n)
      continue;
    points[{f[0], f[2], std::stoi(f[3])}].push_back(
        {std::log10(double(n)), std::log10(std::stod(f[9])), std::log10(std::stod(f[8]))});
  }
  std::ofstream out(args.require("out"));
  out << "config,kind,ranks,points,slope_total,stderr_total,slope_solve,stderr_solve\n";
  for (const auto& [key, p] : points) {
    if (p.size() < 2)
      continue;
    std::vector<double> lx, lt, ls;
    for (const auto& q : p) {
      lx.push_back(q[0]);
      lt.push_back(q[1]);
      ls.push_back(q[2]);
    }
    const auto fit = [&](const std::vector<double>& ly) {
      double c0, c1, cov00, cov01, cov11, sumsq;
      gsl_fit_linear(lx.data(), 1, ly.data(), 1, lx.size(), &c0, &c1, &cov00, &cov01, &cov11,
                     &sumsq);
      return std::pair{c1, lx.size() > 2 ? std::sqrt(cov11) : NAN};
    };
    const auto [st, et] = fit(lt);
    const auto [ss, es] = fit(ls);
    out << std::get<0>(key) << ',' << std::get<1>(key) << ',' << std::get<2>(key) << ',' << p.size()
        << ',' << st << ',' << et << ',' << ss << ',' << es << '\n';
  }
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 1 ? argv[1] : "";
    if (mode == "case")
      return run_case(parse(argc, argv, 2));
    if (mode == "fit")
      return run_fit(parse(argc, argv, 2));
    std::fprintf(stderr, "usage: solver_comparison case|fit --key value ... (see the header of "
                         "experiments/solver_comparison/solver_comparison.cpp)\n");
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
