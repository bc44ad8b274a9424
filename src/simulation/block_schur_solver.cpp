#include "allmin/simulation/block_schur_solver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace allmin {

namespace {

// The inverse of a block of at most kMaxBlockSize: closed forms for 1 x 1 to 3 x 3 (the
// muscle and contact blocks; a generic LU on these tiny matrices cost more than the rest of
// the elimination), full-pivoting LU beyond. False if singular or not finite.
template <class Matrix>
bool invert_small(const Matrix& A, Matrix& inverse) {
  constexpr int n = Matrix::RowsAtCompileTime;
  if constexpr (n == 1) {
    inverse(0, 0) = 1 / A(0, 0);
    return std::isfinite(inverse(0, 0));
  } else if constexpr (n == 2) {
    const double det = A(0, 0) * A(1, 1) - A(0, 1) * A(1, 0);
    if (!(det != 0) || !std::isfinite(det)) return false;
    const double inv = 1 / det;
    inverse(0, 0) = A(1, 1) * inv;
    inverse(0, 1) = -A(0, 1) * inv;
    inverse(1, 0) = -A(1, 0) * inv;
    inverse(1, 1) = A(0, 0) * inv;
    return true;
  } else if constexpr (n == 3) {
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
  } else {
    const Eigen::FullPivLU<Matrix> lu(A);
    if (!lu.isInvertible()) return false;
    inverse = lu.inverse();
    return inverse.allFinite();
  }
}

// Calls f(std::integral_constant<int, NB>{}) for a block of `size` entries (1 to 4), so that
// the per-block loops are compiled for each fixed size.
template <class F>
void with_block_size(int size, F&& f) {
  switch (size) {
    case 1:
      return f(std::integral_constant<int, 1>{});
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    default:
      return f(std::integral_constant<int, 4>{});
  }
}

[[noreturn]] void invalid(const std::ostringstream& message) {
  throw std::invalid_argument("BlockSchurSolver: " + message.str());
}

}  // namespace

BlockSchurSolver::BlockSchurSolver(int size, const std::vector<std::vector<int>>& blocks,
                                   const std::vector<std::pair<int, int>>& kinematic)
    : size_(size), nc_(0) {
  std::vector<char> in_block(static_cast<size_t>(size), 0);
  for (const std::vector<int>& index : blocks) {
    if (index.empty() || index.size() > kMaxBlockSize) {
      std::ostringstream message;
      message << "a block has " << index.size() << " entries (1 to " << kMaxBlockSize
              << " allowed)";
      invalid(message);
    }
    for (const int i : index) {
      if (i < 0 || i >= size || in_block[i]) {
        std::ostringstream message;
        message << "index " << i << " is out of range or in two blocks";
        invalid(message);
      }
      in_block[i] = 1;
    }
  }
  std::vector<int> core_position(static_cast<size_t>(size), -1);
  for (int i = 0; i < size; ++i) {
    if (in_block[i]) continue;
    core_position[i] = static_cast<int>(core_.size());
    core_.push_back(i);
  }
  nc_ = static_cast<int>(core_.size());
  core_first_ = nc_ > 0 ? core_[0] : 0;
  core_contiguous_ = nc_ == 0 || core_.back() - core_first_ == nc_ - 1;
  const int nc = nc_;
  for (const std::vector<int>& index : blocks) {
    Block b;
    b.size = static_cast<int>(index.size());
    std::copy(index.begin(), index.end(), b.index.begin());
    b.inverse.setZero();
    b.column_offset = static_cast<long>(blocks_.size()) * nc;
    b.value_offset = b.column_offset * kMaxBlockSize;
    blocks_.push_back(b);
  }
  columns_.assign(blocks_.size() * nc, 0);
  coupling_.assign(blocks_.size() * nc * kMaxBlockSize, 0.0);
  core_rows_.assign(blocks_.size() * nc * kMaxBlockSize, 0.0);
  schur_.resize(nc, nc);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(nc);
  core_rhs_.resize(nc);
  core_solution_.resize(nc);

  std::vector<char> is_p(static_cast<size_t>(nc), 0), is_v(static_cast<size_t>(nc), 0);
  for (const auto& [p, v] : kinematic) {
    const bool in_core =
        p >= 0 && p < size && v >= 0 && v < size && core_position[p] >= 0 && core_position[v] >= 0;
    if (!in_core || p == v || is_p[core_position[p]] || is_v[core_position[v]]) {
      std::ostringstream message;
      message << "kinematic pair (" << p << ", " << v
              << ") is out of range, in a block or repeats an index";
      invalid(message);
    }
    is_p[core_position[p]] = 1;
    is_v[core_position[v]] = 1;
    p_state_.push_back(p);
    v_state_.push_back(v);
    p_core_.push_back(core_position[p]);
    v_core_.push_back(core_position[v]);
  }
  std::vector<int> rest_position(static_cast<size_t>(nc), -1);
  for (int c = 0; c < nc; ++c) {
    if (is_p[c] && is_v[c]) {
      std::ostringstream message;
      message << "state " << core_[c] << " is both a kinematic row and a kinematic column";
      invalid(message);
    }
    if (is_p[c]) continue;
    rest_position[c] = static_cast<int>(rest_.size());
    rest_.push_back(c);
  }
  for (const int v : v_core_) v_rest_.push_back(rest_position[v]);
  p_contiguous_ = !p_state_.empty();
  for (size_t k = 1; k < p_state_.size(); ++k)
    p_contiguous_ &= p_state_[k] == p_state_[0] + static_cast<int>(k);
  const int nr = static_cast<int>(rest_.size()), np = static_cast<int>(p_state_.size());
  g_.assign(np, 0.0);
  if (np > 0) {
    reduced_matrix_.resize(nr, nr);
    schur_rp_.resize(nr, np);
    reduced_lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(nr);
    reduced_rhs_.resize(nr);
    reduced_solution_.resize(nr);
  }
}

// Row p of M = scale X + shift I (diagonal entries fma(scale, x, shift), rounded once) is
// e_p - g e_v for every pair, g = -M(p, v): M(p, p) == 1, and X has no other nonzero in the p
// rows than X(p, p) and X(p, v) (scale != 0; an entry of X that scale underflows to 0 only
// makes the test stricter). Counting the nonzeros of the p rows column by column reads X
// contiguously (the p rows of a hinge model are one range).
bool BlockSchurSolver::kinematic_rows_exact(const double* X, double scale, double shift,
                                            bool same_pattern) {
  const long n = size_;
  const int np = static_cast<int>(p_state_.size());
  long expected = 0;
  for (int k = 0; k < np; ++k) {
    const long p = p_state_[k];
    const double diagonal = X[p * n + p], coupling = X[v_state_[k] * n + p];
    if (std::fma(scale, diagonal, shift) != 1) return false;
    g_[k] = -(scale * coupling);
    if (!std::isfinite(g_[k])) return false;
    expected += (diagonal != 0) + (coupling != 0);
  }
  // The count depends on X's nonzeros only.
  if (same_pattern) return kinematic_pattern_;
  long nonzeros = 0;  // NaN counts
  if (p_contiguous_) {
    // A branch-free count over one range per column: vectorized.
    const double* rows = X + p_state_[0];
    for (long j = 0; j < n; ++j) {
      const double* column = rows + j * n;
      int count = 0;
      for (int k = 0; k < np; ++k) count += column[k] != 0;
      nonzeros += count;
    }
  } else {
    const int* p = p_state_.data();
    for (long j = 0; j < n; ++j) {
      const double* column = X + j * n;
      for (int k = 0; k < np; ++k) nonzeros += column[p[k]] != 0;
    }
  }
  return nonzeros == expected;
}

template <int NB>
bool BlockSchurSolver::eliminate(Block& b, const double* X, double scale, double shift,
                                 bool same_pattern) {
  using Matrix = Eigen::Matrix<double, NB, NB>;
  using Vector = Eigen::Matrix<double, NB, 1>;
  const long n = size_;
  const int nc = nc_;
  // Locals: the stores below through int* and double* could otherwise alias the members, which
  // the compiler would reload every iteration.
  std::array<long, NB> idx;
  for (int i = 0; i < NB; ++i) idx[i] = b.index[i];
  const bool contiguous = core_contiguous_;
  const long first = core_first_;
  const int* core = core_.data();
  const auto core_state = [&](int c) { return contiguous ? first + c : long{core[c]}; };
  Matrix block, inverse;
  for (int j = 0; j < NB; ++j) {
    for (int i = 0; i < NB; ++i) {
      const double x = X[idx[j] * n + idx[i]];
      block(i, j) = i == j ? std::fma(scale, x, shift) : scale * x;
    }
  }
  if (!invert_small(block, inverse)) return false;
  b.inverse.template topLeftCorner<NB, NB>() = inverse;

  // A_bb^-1 A_bc on the core columns the block's rows reach (a muscle: the q and qd of the DoFs
  // it spans).
  int* columns = columns_.data() + b.column_offset;
  double* coupling = coupling_.data() + b.value_offset;
  double nonfinite = 0;  // sum of 0 * entry: 0 unless an entry is infinite or NaN
  int k = 0;
  const auto couple = [&](int c) {
    const double* column = X + core_state(c) * n;
    Vector a;
    for (int i = 0; i < NB; ++i) a[i] = scale * column[idx[i]];
    const Vector w = inverse * a;
    for (int i = 0; i < NB; ++i) {
      coupling[k * NB + i] = w[i];
      nonfinite += 0 * w[i];
    }
    columns[k++] = c;
  };
  if (same_pattern) {
    for (int kc = 0, count = b.ncols; kc < count; ++kc) couple(columns[kc]);
  } else {
    for (int c = 0; c < nc; ++c) {
      const double* column = X + core_state(c) * n;
      bool nonzero = false;
      for (int i = 0; i < NB; ++i) nonzero |= column[idx[i]] != 0;
      if (nonzero) couple(c);
    }
    b.ncols = k;
  }
  // A zero A_cb row times an infinite coupling would put NaN into S below.
  if (!(nonfinite == 0)) return false;

  // The range of core rows reaching the block (a muscle: every qd row, through M^-1), from the
  // nonzeros of X.
  if (!same_pattern) {
    int lo = nc, hi = 0;
    for (int j = 0; j < NB; ++j) {
      const double* column = X + idx[j] * n;
      for (int r = 0; r < lo; ++r) {
        if (column[core_state(r)] != 0) {
          lo = r;
          break;
        }
      }
      for (int r = nc; r > hi; --r) {
        if (column[core_state(r - 1)] != 0) {
          hi = r;
          break;
        }
      }
    }
    b.row_begin = lo;
    b.row_end = std::max(hi, lo);
  }
  const int lo = b.row_begin, hi = b.row_end;
  const int m = hi - lo;
  double* rows = core_rows_.data() + b.value_offset;
  for (int j = 0; j < NB; ++j) {
    const double* column = X + idx[j] * n;
    double* to = rows + j * nc;
    if (contiguous) {
      const double* from = column + first + lo;
      for (int r = 0; r < m; ++r) to[r] = scale * from[r];
    } else {
      for (int r = 0; r < m; ++r) to[r] = scale * column[core[lo + r]];
    }
  }

  // S -= A_cb A_bb^-1 A_bc on the reached columns and the row range.
  double* S = schur_.data();
  for (int kc = 0; kc < k; ++kc) {
    double* s = S + static_cast<long>(columns[kc]) * nc + lo;
    const double* w = coupling + kc * NB;
    for (int r = 0; r < m; ++r) {
      double sum = 0;
      for (int j = 0; j < NB; ++j) sum += rows[j * nc + r] * w[j];
      s[r] -= sum;
    }
  }
  return true;
}

bool BlockSchurSolver::factor(Eigen::PartialPivLU<Eigen::MatrixXd>& lu,
                              const Eigen::MatrixXd& matrix) {
  lu.compute(matrix);
  // PartialPivLU does not report singularity; a zero or non-finite pivot means it failed.
  const auto& diagonal = lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < diagonal.size(); ++i) {
    if (!(std::abs(diagonal[i]) > 0) || !std::isfinite(diagonal[i])) return false;
  }
  return true;
}

bool BlockSchurSolver::factorize(const double* X, double scale, double shift, bool same_pattern) {
  const long n = size_;
  const int nc = nc_;
  // Cleared until this factorization completes: a failed one leaves no pattern to reuse.
  same_pattern = same_pattern && pattern_valid_;
  pattern_valid_ = false;
  if (!same_pattern) kinematic_pattern_ = false;
  reduced_ = !p_state_.empty() && kinematic_rows_exact(X, scale, shift, same_pattern);
  if (!same_pattern && reduced_) kinematic_pattern_ = true;
  double* S = schur_.data();
  for (int c = 0; c < nc; ++c) {
    const double* column = X + core_index(c) * n;
    double* s = S + static_cast<long>(c) * nc;
    if (core_contiguous_) {
      const double* from = column + core_first_;
      for (int r = 0; r < nc; ++r) s[r] = scale * from[r];
    } else {
      for (int r = 0; r < nc; ++r) s[r] = scale * column[core_[r]];
    }
    s[c] = std::fma(scale, column[core_index(c)], shift);
  }
  for (Block& b : blocks_) {
    bool ok = false;
    with_block_size(b.size,
                    [&](auto nb) { ok = eliminate<nb()>(b, X, scale, shift, same_pattern); });
    if (!ok) return false;
  }
  pattern_valid_ = true;
  if (nc == 0) return true;
  if (!reduced_) return factor(lu_, schur_);

  // W = S_rr + S_rp G, keeping S_rp for the right-hand side.
  const int nr = static_cast<int>(rest_.size()), np = static_cast<int>(p_state_.size());
  for (int j = 0; j < nr; ++j) {
    const double* s = S + static_cast<long>(rest_[j]) * nc;
    double* w = reduced_matrix_.data() + static_cast<long>(j) * nr;
    for (int i = 0; i < nr; ++i) w[i] = s[rest_[i]];
  }
  for (int k = 0; k < np; ++k) {
    const double* s = S + static_cast<long>(p_core_[k]) * nc;
    double* srp = schur_rp_.data() + static_cast<long>(k) * nr;
    double* w = reduced_matrix_.data() + static_cast<long>(v_rest_[k]) * nr;
    const double g = g_[k];
    for (int i = 0; i < nr; ++i) {
      srp[i] = s[rest_[i]];
      w[i] += g * srp[i];
    }
  }
  return factor(reduced_lu_, reduced_matrix_);
}

template <int NB>
void BlockSchurSolver::forward(Block& b, const double* x) {
  const int nc = nc_;
  std::array<double, NB> local;
  for (int i = 0; i < NB; ++i) {
    double sum = 0;
    for (int j = 0; j < NB; ++j) sum += b.inverse(i, j) * x[b.index[j]];
    local[i] = b.local[i] = sum;
  }
  // A local copy and restrict: stores to rhs cannot change `local` or `rows`, so the row loop
  // runs four rows per instruction.
  const double* __restrict rows = core_rows_.data() + b.value_offset;
  double* __restrict rhs = core_rhs_.data() + b.row_begin;
  const int m = b.row_end - b.row_begin;
  for (int r = 0; r < m; ++r) {
    double sum = 0;
    for (int j = 0; j < NB; ++j) sum += rows[j * nc + r] * local[j];
    rhs[r] -= sum;
  }
}

template <int NB>
void BlockSchurSolver::backward(const Block& b, double* x) const {
  const int* columns = columns_.data() + b.column_offset;
  const double* coupling = coupling_.data() + b.value_offset;
  const double* xc = core_solution_.data();
  std::array<double, NB> sum;
  for (int i = 0; i < NB; ++i) sum[i] = b.local[i];
  for (int kc = 0; kc < b.ncols; ++kc) {
    const double value = xc[columns[kc]];
    for (int i = 0; i < NB; ++i) sum[i] -= coupling[kc * NB + i] * value;
  }
  for (int i = 0; i < NB; ++i) x[b.index[i]] = sum[i];
}

void BlockSchurSolver::solve(double* x) {
  const int nc = nc_;
  double* rhs = core_rhs_.data();
  if (core_contiguous_) {
    std::copy_n(x + core_first_, nc, rhs);
  } else {
    for (int r = 0; r < nc; ++r) rhs[r] = x[core_[r]];
  }
  for (Block& b : blocks_) with_block_size(b.size, [&](auto nb) { forward<nb()>(b, x); });
  if (nc > 0 && reduced_) {
    // W x_r = b_r - S_rp b_p (the p rows of the right-hand side are untouched by the blocks),
    // then x_p = b_p + g x_v.
    const int nr = static_cast<int>(rest_.size()), np = static_cast<int>(p_state_.size());
    double* reduced_rhs = reduced_rhs_.data();
    for (int i = 0; i < nr; ++i) reduced_rhs[i] = rhs[rest_[i]];
    for (int k = 0; k < np; ++k) {
      const double bp = rhs[p_core_[k]];
      const double* srp = schur_rp_.data() + static_cast<long>(k) * nr;
      for (int i = 0; i < nr; ++i) reduced_rhs[i] -= srp[i] * bp;
    }
    reduced_solution_.noalias() = reduced_lu_.solve(reduced_rhs_);
    double* xc = core_solution_.data();
    for (int i = 0; i < nr; ++i) xc[rest_[i]] = reduced_solution_[i];
    for (int k = 0; k < np; ++k) {
      xc[p_core_[k]] = rhs[p_core_[k]] + g_[k] * reduced_solution_[v_rest_[k]];
    }
  } else if (nc > 0) {
    core_solution_.noalias() = lu_.solve(core_rhs_);
  }
  if (core_contiguous_) {
    std::copy_n(core_solution_.data(), nc, x + core_first_);
  } else {
    for (int r = 0; r < nc; ++r) x[core_[r]] = core_solution_[r];
  }
  for (const Block& b : blocks_) with_block_size(b.size, [&](auto nb) { backward<nb()>(b, x); });
}

}  // namespace allmin
