#include "linear_solvers/row_symmetrisation.hpp"

#include <algorithm>
#include <cmath>

namespace mpslab {

bool RowSymmetrisation::find(const SparseMatrix& A, double tolerance) {
  if (A.rows() != A.cols() || !A.isCompressed())
    return false;
  const int m = static_cast<int>(A.rows());
  const int* outer = A.outerIndexPtr();
  const int* column = A.innerIndexPtr();
  const double* value = A.valuePtr();
  mismatch_ = 0.0;

  // a_ji for every stored a_ij: row i asks row j for column i, and i only grows, so one cursor per
  // row walks each row once. A missing a_ji (unsymmetric pattern) or unsorted columns fail.
  transposed_.resize(static_cast<std::size_t>(outer[m]));
  cursor_.assign(outer, outer + m);
  for (int i = 0; i < m; ++i)
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      const int j = column[p];
      if (p > outer[i] && column[p - 1] >= j)
        return false;
      int& c = cursor_[static_cast<std::size_t>(j)];
      while (c < outer[j + 1] && column[c] < i)
        ++c;
      if (c == outer[j + 1] || column[c] != i) {
        if (value[p] != 0.0)
          return false;
        transposed_[static_cast<std::size_t>(p)] = 0.0; // a stored zero against a missing entry
        continue;
      }
      transposed_[static_cast<std::size_t>(p)] = value[c];
    }

  // e along a breadth-first spanning tree of each connected component.
  scale_.assign(static_cast<std::size_t>(m), 0.0);
  queue_.resize(static_cast<std::size_t>(m));
  for (int root = 0; root < m; ++root) {
    if (scale_[static_cast<std::size_t>(root)] != 0.0)
      continue;
    scale_[static_cast<std::size_t>(root)] = 1.0;
    int head = 0, tail = 0;
    queue_[static_cast<std::size_t>(tail++)] = root;
    while (head < tail) {
      const int i = queue_[static_cast<std::size_t>(head++)];
      const double e_i = scale_[static_cast<std::size_t>(i)];
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const int j = column[p];
        const double a = value[p], t = transposed_[static_cast<std::size_t>(p)];
        if (j == i || (a == 0.0 && t == 0.0))
          continue;
        const double ratio = a / t;
        if (!(ratio > 0.0) || !std::isfinite(ratio))
          return false; // opposite signs or a one-sided zero: no positive scaling exists
        if (scale_[static_cast<std::size_t>(j)] == 0.0) {
          const double e_j = e_i * ratio;
          if (!(e_j > 0.0) || !std::isfinite(e_j))
            return false;
          scale_[static_cast<std::size_t>(j)] = e_j;
          queue_[static_cast<std::size_t>(tail++)] = j;
        }
      }
    }
  }

  // The cycle condition, checked on every entry.
  for (int i = 0; i < m; ++i) {
    const double e_i = scale_[static_cast<std::size_t>(i)];
    for (int p = outer[i]; p < outer[i + 1]; ++p) {
      const int j = column[p];
      if (j == i)
        continue;
      const double left = e_i * value[p];
      const double right =
          scale_[static_cast<std::size_t>(j)] * transposed_[static_cast<std::size_t>(p)];
      const double size = std::max(std::abs(left), std::abs(right));
      if (size == 0.0)
        continue;
      const double mismatch = std::abs(left - right) / size;
      if (!(mismatch <= tolerance))
        return false;
      mismatch_ = std::max(mismatch_, mismatch);
    }
  }
  return true;
}

} // namespace mpslab
