#include "simulation/block_schur_solver.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace allmin {

namespace {

// The inverse of a block of at most kMaxBlockSize: closed forms for 1 x 1 to 3 x 3 (the
// muscle and contact blocks; a generic LU on these tiny matrices cost more than the rest of
// the elimination), full-pivoting LU beyond. False if singular or not finite.
template <class Matrix>
bool invert_small(const Matrix& A, Matrix& inverse) {
  const auto n = A.rows();
  if (n == 1) {
    inverse(0, 0) = 1 / A(0, 0);
    return std::isfinite(inverse(0, 0));
  }
  if (n == 2) {
    const double det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    if (!(det != 0) || !std::isfinite(det)) return false;
    const double inv = 1 / det;
    inverse(0, 0) = A(1, 1) * inv;
    inverse(0, 1) = -A(0, 1) * inv;
    inverse(1, 0) = -A(1, 0) * inv;
    inverse(1, 1) = A(0, 0) * inv;
    return true;
  }
  if (n == 3) {
    const double c00 = A(1, 1) * A(2, 2) - A(1, 2) * A(2, 1);
    const double c01 = A(1, 2) * A(2, 0) - A(1, 0) * A(2, 2);
    const double c02 = A(1, 0) * A(2, 1) - A(1, 1) * A(2, 0);
    const double det = A(0, 0) * c00 + A(0, 1) * c01 + A(0, 2) * c02;
    if (!(det != 0) || !std::isfinite(det)) return false;
    const double inv = 1 / det;
    inverse(0, 0) = c00 * inv;
    inverse(1, 0) = c01 * inv;
    inverse(2, 0) = c02 * inv;
    inverse(0, 1) = (A(0, 2) * A(2, 1) - A(0, 1) * A(2, 2)) * inv;
    inverse(1, 1) = (A(0, 0) * A(2, 2) - A(0, 2) * A(2, 0)) * inv;
    inverse(2, 1) = (A(0, 1) * A(2, 0) - A(0, 0) * A(2, 1)) * inv;
    inverse(0, 2) = (A(0, 1) * A(1, 2) - A(0, 2) * A(1, 1)) * inv;
    inverse(1, 2) = (A(0, 2) * A(1, 0) - A(0, 0) * A(1, 2)) * inv;
    inverse(2, 2) = (A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0)) * inv;
    return true;
  }
  const Eigen::FullPivLU<Matrix> lu(A);
  if (!lu.isInvertible()) return false;
  inverse = lu.inverse();
  return inverse.allFinite();
}

}  // namespace

BlockSchurSolver::BlockSchurSolver(int size, const std::vector<std::vector<int>>& blocks)
    : size_(size) {
  std::vector<char> in_block(static_cast<size_t>(size), 0);
  for (const std::vector<int>& index : blocks) {
    if (index.empty() || index.size() > kMaxBlockSize) {
      throw std::invalid_argument("BlockSchurSolver: a block has " + std::to_string(index.size()) +
                                  " entries (1 to " + std::to_string(kMaxBlockSize) + " allowed)");
    }
    for (const int i : index) {
      if (i < 0 || i >= size || in_block[i]) {
        throw std::invalid_argument("BlockSchurSolver: index " + std::to_string(i) +
                                    " is out of range or in two blocks");
      }
      in_block[i] = 1;
    }
  }
  for (int i = 0; i < size; ++i) {
    if (!in_block[i]) core_.push_back(i);
  }
  const int nc = core_size();
  for (const std::vector<int>& index : blocks) {
    Block b;
    const int nb = static_cast<int>(index.size());
    b.index = index;
    b.inverse.resize(nb, nb);
    b.local.resize(nb);
    b.columns.reserve(nc);
    b.rows.reserve(nc);
    b.coupling.resize(nb, nc);
    b.core_rows.resize(nc, nb);
    blocks_.push_back(std::move(b));
  }
  schur_.resize(nc, nc);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(nc);
  core_rhs_.resize(nc);
  core_solution_.resize(nc);
}

bool BlockSchurSolver::factorize(const double* A) {
  const auto at = [A, n = size_](int row, int col) { return A[static_cast<long>(col) * n + row]; };
  const int nc = core_size();
  for (int c = 0; c < nc; ++c) {
    for (int r = 0; r < nc; ++r) schur_(r, c) = at(core_[r], core_[c]);
  }
  for (Block& b : blocks_) {
    const int nb = static_cast<int>(b.index.size());
    BlockMatrix block(nb, nb);
    for (int i = 0; i < nb; ++i) {
      for (int j = 0; j < nb; ++j) block(i, j) = at(b.index[i], b.index[j]);
    }
    if (!invert_small(block, b.inverse)) return false;
    // Which core columns and rows the block touches (a muscle: the q and qd of the DoFs it
    // spans; every qd row through the mass matrix).
    b.columns.clear();
    b.rows.clear();
    for (int c = 0; c < nc; ++c) {
      bool nonzero = false;
      for (int i = 0; i < nb; ++i) nonzero |= at(b.index[i], core_[c]) != 0;
      if (!nonzero) continue;
      const int k = static_cast<int>(b.columns.size());
      b.columns.push_back(c);
      for (int i = 0; i < nb; ++i) {
        double sum = 0;
        for (int j = 0; j < nb; ++j) sum += b.inverse(i, j) * at(b.index[j], core_[c]);
        b.coupling(i, k) = sum;
      }
    }
    for (int r = 0; r < nc; ++r) {
      bool nonzero = false;
      for (int j = 0; j < nb; ++j) nonzero |= at(core_[r], b.index[j]) != 0;
      if (!nonzero) continue;
      const int k = static_cast<int>(b.rows.size());
      b.rows.push_back(r);
      for (int j = 0; j < nb; ++j) b.core_rows(k, j) = at(core_[r], b.index[j]);
    }
    // S -= A_cb A_bb^-1 A_bc on the touched rows and columns only.
    for (size_t kc = 0; kc < b.columns.size(); ++kc) {
      for (size_t kr = 0; kr < b.rows.size(); ++kr) {
        double sum = 0;
        for (int j = 0; j < nb; ++j) sum += b.core_rows(kr, j) * b.coupling(j, kc);
        schur_(b.rows[kr], b.columns[kc]) -= sum;
      }
    }
  }
  if (nc == 0) return true;
  lu_.compute(schur_);
  // PartialPivLU does not report singularity; a zero or non-finite pivot means it failed.
  const auto& diagonal = lu_.matrixLU().diagonal();
  for (int i = 0; i < nc; ++i) {
    if (!(std::abs(diagonal[i]) > 0) || !std::isfinite(diagonal[i])) return false;
  }
  return true;
}

void BlockSchurSolver::solve(double* x) {
  const int nc = core_size();
  for (int r = 0; r < nc; ++r) core_rhs_[r] = x[core_[r]];
  for (Block& b : blocks_) {
    const int nb = static_cast<int>(b.index.size());
    for (int i = 0; i < nb; ++i) {
      double sum = 0;
      for (int j = 0; j < nb; ++j) sum += b.inverse(i, j) * x[b.index[j]];
      b.local[i] = sum;
    }
    for (size_t kr = 0; kr < b.rows.size(); ++kr) {
      double sum = 0;
      for (int j = 0; j < nb; ++j) sum += b.core_rows(kr, j) * b.local[j];
      core_rhs_[b.rows[kr]] -= sum;
    }
  }
  if (nc > 0) core_solution_ = lu_.solve(core_rhs_);
  for (int r = 0; r < nc; ++r) x[core_[r]] = core_solution_[r];
  for (Block& b : blocks_) {
    const int nb = static_cast<int>(b.index.size());
    for (int i = 0; i < nb; ++i) {
      double sum = b.local[i];
      for (size_t kc = 0; kc < b.columns.size(); ++kc) {
        sum -= b.coupling(i, kc) * core_solution_[b.columns[kc]];
      }
      x[b.index[i]] = sum;
    }
  }
}

}  // namespace allmin
