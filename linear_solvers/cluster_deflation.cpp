// Deflation of the large-particle clusters: see cluster_deflation.hpp for the formulas.
#include "linear_solvers/cluster_deflation.hpp"

#include <algorithm>
#include <limits>

namespace mpslab {
namespace {

// Connected components of the graph of S restricted to the rows with keep[i] (all rows when keep
// is empty), in order of their first row; returns the number of components.
int components(const SparseMatrix& S, const std::vector<char>& keep, std::vector<int>& label) {
  const int n = static_cast<int>(S.rows());
  const int* outer = S.outerIndexPtr();
  const int* column = S.innerIndexPtr();
  label.assign(static_cast<std::size_t>(n), -1);
  std::vector<int> queue;
  queue.reserve(static_cast<std::size_t>(n));
  int count = 0;
  for (int root = 0; root < n; ++root) {
    if (label[root] >= 0 || (!keep.empty() && !keep[root]))
      continue;
    queue.assign(1, root);
    label[root] = count;
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (int p = outer[queue[head]]; p < outer[queue[head] + 1]; ++p) {
        const int j = column[p];
        if (label[j] < 0 && (keep.empty() || keep[j])) {
          label[j] = count;
          queue.push_back(j);
        }
      }
    ++count;
  }
  return count;
}

} // namespace

void ClusterDeflation::build(const SparseMatrix& S, const std::vector<double>& e,
                             const std::vector<int>& given_component) {
  support_start_.assign(1, 0);
  support_row_.clear();
  w_start_.assign(1, 0);
  w_row_.clear();
  w_value_.clear();
  const int n = static_cast<int>(S.rows());
  const int* outer = S.outerIndexPtr();
  const int* column = S.innerIndexPtr();
  const double* value = S.valuePtr();
  if (static_cast<int>(e.size()) != n || n == 0)
    return;

  // Large rows: e_i > large_ratio e_min of the component. None can be when e_max <= large_ratio
  // e_min over all rows (every component's e_min is at least the global one): a uniform cloud
  // skips the component search.
  const auto [e_low, e_high] = std::minmax_element(e.begin(), e.end());
  if (!(*e_high > large_ratio * *e_low))
    return;
  std::vector<int> searched;
  const bool given = static_cast<int>(given_component.size()) == n;
  const int parts = given ? 1 + *std::max_element(given_component.begin(), given_component.end())
                          : components(S, {}, searched);
  const std::vector<int>& component = given ? given_component : searched;
  std::vector<double> e_min(static_cast<std::size_t>(parts), std::numeric_limits<double>::max());
  for (int i = 0; i < n; ++i)
    e_min[component[i]] = std::min(e_min[component[i]], e[i]);
  std::vector<char> large(static_cast<std::size_t>(n), 0);
  for (int i = 0; i < n; ++i)
    large[i] = e[i] > large_ratio * e_min[component[i]];
  if (std::find(large.begin(), large.end(), 1) == large.end())
    return;

  // Clusters of large rows, each with its neighbours (a neighbour of two goes to the one of
  // the lower large row), K columns.
  std::vector<int> cluster;
  const int clusters = components(S, large, cluster);
  const int K = std::min(clusters, max_vectors);
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  for (int i = 0; i < n; ++i)
    if (large[i])
      label[i] = static_cast<int>(static_cast<long>(cluster[i]) * K / clusters);
  for (int i = 0; i < n; ++i)
    if (large[i])
      for (int p = outer[i]; p < outer[i + 1]; ++p)
        if (label[column[p]] < 0)
          label[column[p]] = label[i];
  support_start_.assign(static_cast<std::size_t>(K) + 1, 0);
  for (int i = 0; i < n; ++i)
    if (label[i] >= 0)
      ++support_start_[label[i] + 1];
  for (int k = 0; k < K; ++k)
    support_start_[k + 1] += support_start_[k];
  support_row_.resize(static_cast<std::size_t>(support_start_[K]));
  std::vector<int> fill(support_start_.begin(), support_start_.end() - 1);
  for (int i = 0; i < n; ++i)
    if (label[i] >= 0)
      support_row_[fill[label[i]]++] = i;

  // W = S Z column by column (S symmetric: w_j = sum over the support of s_ij), and E = Z^T W.
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0);
  std::vector<char> touched(static_cast<std::size_t>(n), 0);
  std::vector<int> rows;
  Eigen::MatrixXd E = Eigen::MatrixXd::Zero(K, K);
  for (int k = 0; k < K; ++k) {
    rows.clear();
    for (int at = support_start_[k]; at < support_start_[k + 1]; ++at) {
      const int i = support_row_[at];
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const int j = column[p];
        if (!touched[j]) {
          touched[j] = 1;
          rows.push_back(j);
        }
        sum[j] += value[p];
      }
    }
    std::sort(rows.begin(), rows.end());
    for (int j : rows) {
      w_row_.push_back(j);
      w_value_.push_back(sum[j]);
      if (label[j] >= 0)
        E(label[j], k) += sum[j];
      sum[j] = 0.0;
      touched[j] = 0;
    }
    w_start_.push_back(static_cast<int>(w_row_.size()));
  }
  E_.compute(0.5 * (E + E.transpose()));
  if (E_.info() != Eigen::Success) { // Z^T S Z must be positive definite; give deflation up
    build(SparseMatrix(), {});
    return;
  }
  c_.resize(K);
}

void ClusterDeflation::start(double* x, double* r) const {
  const int K = vectors();
  for (int k = 0; k < K; ++k) {
    double t = 0.0;
    for (int at = support_start_[k]; at < support_start_[k + 1]; ++at)
      t += r[support_row_[at]];
    c_[k] = t;
  }
  c_ = E_.solve(c_);
  for (int k = 0; k < K; ++k) {
    for (int at = support_start_[k]; at < support_start_[k + 1]; ++at)
      x[support_row_[at]] += c_[k];
    for (int at = w_start_[k]; at < w_start_[k + 1]; ++at)
      r[w_row_[at]] -= w_value_[at] * c_[k];
  }
}

void ClusterDeflation::project(double* z) const {
  const int K = vectors();
  for (int k = 0; k < K; ++k) {
    double t = 0.0;
    for (int at = w_start_[k]; at < w_start_[k + 1]; ++at)
      t += w_value_[at] * z[w_row_[at]];
    c_[k] = t;
  }
  c_ = E_.solve(c_);
  for (int k = 0; k < K; ++k)
    for (int at = support_start_[k]; at < support_start_[k + 1]; ++at)
      z[support_row_[at]] -= c_[k];
}

} // namespace mpslab
