// A direct solver for the Newton matrix of a system whose states fall into a "core" (the
// skeleton's q, qd) and many small "local blocks" (one muscle's l_CE and gamma, one contact's
// anchor) that couple to the core but not to each other:
//
//   [ A_cc  A_c1  A_c2 ... ]        A_bb (2 x 2 or 3 x 3) inverted directly,
//   [ A_1c  A_11   0   ... ]        S = A_cc - sum_b A_cb A_bb^-1 A_bc  (core x core) by LU.
//   [ A_2c   0    A_22 ... ]
//
// For the bundled model (40 core states, 36 muscle blocks) this replaces a 112 x 112 dense LU
// (~4.7e5 multiply-adds) by a 40 x 40 one (~2e4) plus the eliminations, which touch only the
// few core columns each muscle's moment arms reach. No allocation after construction.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <vector>

namespace allmin {

class BlockSchurSolver {
 public:
  static constexpr int kMaxBlockSize = 4;

  // `blocks`: disjoint groups of indices in [0, size), each at most kMaxBlockSize long.
  // Throws std::invalid_argument otherwise.
  BlockSchurSolver(int size, const std::vector<std::vector<int>>& blocks);

  // Factorizes A (column-major, size x size). Entries that couple two different blocks are
  // ignored (they must be zero for the solve to be exact). Returns false if a block or the
  // Schur complement is singular.
  bool factorize(const double* A);
  // Solves A x = b in place (after a successful factorize).
  void solve(double* b);

  int size() const { return size_; }
  int core_size() const { return static_cast<int>(core_.size()); }

 private:
  using BlockMatrix =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxBlockSize, kMaxBlockSize>;
  using BlockVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxBlockSize, 1>;
  struct Block {
    std::vector<int> index;     // state indices
    BlockMatrix inverse;        // A_bb^-1
    std::vector<int> columns;   // core positions c with A_bc(:, c) != 0
    std::vector<int> rows;      // core positions r with A_cb(r, :) != 0
    Eigen::MatrixXd coupling;   // A_bb^-1 A_bc on `columns` (block size x core size)
    Eigen::MatrixXd core_rows;  // A_cb on `rows` (core size x block size)
    BlockVector local;          // A_bb^-1 b_b during a solve
  };

  int size_;
  std::vector<int> core_;  // state indices in no block
  std::vector<Block> blocks_;
  Eigen::MatrixXd schur_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  Eigen::VectorXd core_rhs_, core_solution_;
};

}  // namespace allmin
