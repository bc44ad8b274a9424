// A direct solver for the Newton matrix of a system whose states fall into a "core" (the
// skeleton's q, qd) and many small "local blocks" (one muscle's l_CE and gamma, one contact's
// anchor) that couple to the core but not to each other:
//
//   [ A_cc  A_c1  A_c2 ... ]        A_bb (1 x 1 to 4 x 4) inverted directly,
//   [ A_1c  A_11   0   ... ]        S = A_cc - sum_b A_cb A_bb^-1 A_bc  (core x core).
//   [ A_2c   0    A_22 ... ]
//
// Kinematic rows: for a hinge, dq_i/dt = qd_i exactly, so row q_i of J is e_{qd_i}^T and row
// q_i of A = I - g J is e_{q_i} - g e_{qd_i} (no block entries, so also of S). With such
// (position row p, velocity column v) pairs declared, x_p = b_p + g x_v eliminates the p rows
// and columns from S, leaving the core minus the p states (the bundled model: the 20 qd):
//
//   W = S_rr + S_rp G   (G: column p onto column v, times g),
//   W x_r = b_r - S_rp b_p,  then x_p = b_p + g x_v.
//
// factorize verifies every declared row exactly (1 on the diagonal, -g at v, zero elsewhere,
// g read from A) and otherwise factors the whole of S for that matrix, so a Jacobian whose q
// rows are not exact (difference quotients) is still solved correctly.
//
// For the bundled model (40 core states, 36 muscle blocks) this replaces a 112 x 112 dense LU
// (~4.7e5 multiply-adds) by a 20 x 20 one (~2.7e3) plus the eliminations, which touch only the
// core columns each block's rows reach and the range of core rows reaching it (a muscle: the q
// and qd of the DoFs it spans; all qd rows through the mass matrix). No allocation after
// construction.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <utility>
#include <vector>

namespace allmin {

class BlockSchurSolver {
 public:
  static constexpr int kMaxBlockSize = 4;

  // `blocks`: disjoint groups of indices in [0, size), each at most kMaxBlockSize long.
  // `kinematic`: (row p, column v) pairs of core indices where row p of J is exactly e_v^T
  // (p distinct, v distinct, no p also a v); empty: no reduction. Throws
  // std::invalid_argument otherwise.
  BlockSchurSolver(int size, const std::vector<std::vector<int>>& blocks,
                   const std::vector<std::pair<int, int>>& kinematic = {});

  // Factorizes A (column-major, size x size). Entries that couple two different blocks are
  // ignored (they must be zero for the solve to be exact). Returns false if a block or the
  // Schur complement is singular or not finite.
  bool factorize(const double* A) { return factorize(A, 1.0, 0.0, false); }
  // Factorizes the Newton matrix I - gamma J from J without forming it: each entry it needs is
  // read as -gamma J(i, j), on the diagonal fma(-gamma, J(i, i), 1) (rounded once, where
  // SUNMatScaleAddI rounds twice). `same_jacobian`: the last successful factorization was
  // factorize_newton of a J with the same values, and its nonzero pattern (the core columns
  // and rows each block reaches, the kinematic rows' check) is reused; CVODE refactors for a
  // new gamma about ten times per Jacobian. (After a failed one the pattern is found again.)
  bool factorize_newton(const double* J, double gamma, bool same_jacobian = false) {
    return factorize(J, -gamma, 1.0, same_jacobian);
  }
  // Solves A x = b in place (after a successful factorize).
  void solve(double* b);

  int size() const { return size_; }
  int core_size() const { return nc_; }
  // Whether the last factorize used the kinematic reduction (all declared rows exact).
  bool reduced() const { return reduced_; }

 private:
  using BlockMatrix = Eigen::Matrix<double, kMaxBlockSize, kMaxBlockSize>;
  struct Block {
    int size = 0;
    std::array<int, kMaxBlockSize> index{};  // state indices
    BlockMatrix inverse;                     // A_bb^-1 (top-left size x size)
    // The ncols core positions c with A_bc(:, c) != 0 (columns_ from column_offset), and
    // A_bb^-1 A_bc on them (coupling_ from value_offset, size x ncols, column-major).
    int ncols = 0;
    long column_offset = 0, value_offset = 0;
    // The core positions [row_begin, row_end) spanning the nonzero rows of A_cb, whose values
    // are in core_rows_ from value_offset (column j of A_cb at j * nc).
    int row_begin = 0, row_end = 0;
    std::array<double, kMaxBlockSize> local{};  // A_bb^-1 b_b during a solve
  };

  // The factorization of M = scale X + shift I, reading X; with `same_pattern`, X's nonzero
  // pattern is that of the last successful call.
  bool factorize(const double* X, double scale, double shift, bool same_pattern);
  template <int NB>
  bool eliminate(Block& b, const double* X, double scale, double shift, bool same_pattern);
  template <int NB>
  void forward(Block& b, const double* x);
  template <int NB>
  void backward(const Block& b, double* x) const;
  bool kinematic_rows_exact(const double* X, double scale, double shift, bool same_pattern);
  bool factor(Eigen::PartialPivLU<Eigen::MatrixXd>& lu, const Eigen::MatrixXd& matrix);
  long core_index(int c) const { return core_contiguous_ ? core_first_ + c : core_[c]; }

  int size_, nc_;
  std::vector<int> core_;  // state indices in no block
  bool core_contiguous_ = false;
  int core_first_ = 0;
  std::vector<Block> blocks_;
  std::vector<int> columns_;
  std::vector<double> coupling_, core_rows_;
  Eigen::MatrixXd schur_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd core_rhs_, core_solution_;

  // Kinematic reduction: pair k has position row p_state_[k] (core position p_core_[k]),
  // velocity column at core position v_core_[k] = rest_[v_rest_[k]], factor g_[k].
  std::vector<int> p_state_, v_state_, p_core_, v_core_, v_rest_;
  std::vector<int> rest_;  // core positions not in a kinematic row
  std::vector<double> g_;
  bool p_contiguous_ = false;  // p_state_ is one range (a hinge model's q)
  bool reduced_ = false;
  // The last factorization completed, so its pattern (Block::columns, rows) can be reused;
  // and whether its X's kinematic rows had exactly the declared nonzeros.
  bool pattern_valid_ = false, kinematic_pattern_ = false;
  Eigen::MatrixXd reduced_matrix_, schur_rp_;  // W and S_rp
  Eigen::PartialPivLU<Eigen::MatrixXd> reduced_lu_;
  Eigen::VectorXd reduced_rhs_, reduced_solution_;
};

}  // namespace allmin
