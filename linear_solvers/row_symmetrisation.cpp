#include "linear_solvers/row_symmetrisation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mpslab {

bool RowSymmetrisation::find(const SparseMatrix& A, double tolerance) {
  if (A.rows() != A.cols() || !A.isCompressed())
    return false;
  const int m = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const double* value = A.valuePtr();
  mismatch_ = 0.0;

  // a_ji for every stored a_ij, found from the upper triangle: row i asks row j > i for column i,
  // and i only grows, so one cursor per row walks each row once; both entries are then set. An
  // entry left unset (NaN) has no partner: an unsymmetric pattern, or unsorted columns.
  transposed_.assign(static_cast<std::size_t>(outer[m]), std::numeric_limits<double>::quiet_NaN());
  cursor_.assign(outer, outer + m);
  for (int i = 0; i < m; ++i)
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      const int j = column[p];
      if (p > outer[i] && column[p - 1] >= j)
        return false;
      if (j <= i)
        continue;
      int& c = cursor_[static_cast<std::size_t>(j)];
      while (c < outer[j + 1] && column[c] < i)
        ++c;
      if (c < outer[j + 1] && column[c] == i) {
        transposed_[static_cast<std::size_t>(p)] = value[c];
        transposed_[static_cast<std::size_t>(c)] = value[p];
      }
    }

  // e along a breadth-first spanning tree of each connected component (a division per tree edge;
  // the other entries are left to the check below).
  scale_.assign(static_cast<std::size_t>(m), 0.0);
  component_.resize(static_cast<std::size_t>(m));
  queue_.resize(static_cast<std::size_t>(m));
  int components = 0;
  for (int root = 0; root < m; ++root) {
    if (scale_[static_cast<std::size_t>(root)] != 0.0)
      continue;
    scale_[static_cast<std::size_t>(root)] = 1.0;
    component_[static_cast<std::size_t>(root)] = components;
    int head = 0, tail = 0;
    queue_[static_cast<std::size_t>(tail++)] = root;
    while (head < tail) {
      const int i = queue_[static_cast<std::size_t>(head++)];
      const double e_i = scale_[static_cast<std::size_t>(i)];
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const int j = column[p];
        if (scale_[static_cast<std::size_t>(j)] != 0.0)
          continue; // j == i, or reached already
        const double a = value[p], t = transposed_[static_cast<std::size_t>(p)];
        if (a == 0.0 && (t == 0.0 || std::isnan(t)))
          continue; // a stored zero (against a zero or a missing entry): no coupling
        const double e_j = e_i * (a / t);
        if (!(e_j > 0.0) || !std::isfinite(e_j))
          return false; // opposite signs, a one-sided zero or no partner: no positive scaling
        scale_[static_cast<std::size_t>(j)] = e_j;
        component_[static_cast<std::size_t>(j)] = components;
        queue_[static_cast<std::size_t>(tail++)] = j;
      }
    }
    ++components;
  }

  // The cycle condition, checked on every entry: |e_i a_ij - e_j a_ji| <= tolerance * max(|.|),
  // with a division only where the largest mismatch so far grows.
  for (int i = 0; i < m; ++i) {
    const double e_i = scale_[static_cast<std::size_t>(i)];
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      const int j = column[p];
      if (j == i)
        continue;
      const double t = transposed_[static_cast<std::size_t>(p)];
      if (std::isnan(t)) {
        if (value[p] != 0.0)
          return false; // a_ij without a stored a_ji
        continue;       // a stored zero against a missing entry
      }
      const double left = e_i * value[p];
      const double right = scale_[static_cast<std::size_t>(j)] * t;
      const double size = std::max(std::abs(left), std::abs(right));
      const double difference = std::abs(left - right);
      if (!(difference <= tolerance * size))
        return false;
      if (difference > mismatch_ * size)
        mismatch_ = difference / size;
    }
  }
  return true;
}

} // namespace mpslab
