// The integrators' vector and dense-matrix kernels (simulation/serial_vector_ops.hpp) must
// give bit for bit what SUNDIALS' own serial kernels give, so that replacing them changes no
// simulation result: every operation CVODE and ARKODE use, with the coefficient cases the
// library treats separately (a = +-1, a = +-b) and with the result aliasing an operand.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <array>
#include <random>

#include "simulation/serial_vector_ops.hpp"

namespace allmin {
namespace {

class SerialVectorOps : public ::testing::Test {
 protected:
  static constexpr int kLength = 37;  // not a multiple of any SIMD width
  void SetUp() override {
    ASSERT_EQ(SUNContext_Create(nullptr, &context_), 0);
    std::mt19937 generator(7);
    std::uniform_real_distribution<double> value(-3, 3);
    for (int k = 0; k < kVectors; ++k) {
      library_[k] = N_VNew_Serial(kLength, context_);
      for (int i = 0; i < kLength; ++i) NV_Ith_S(library_[k], i) = value(generator);
      // Positive weights and a 0/1 mask for the norms.
      if (k == kWeight) {
        for (int i = 0; i < kLength; ++i) NV_Ith_S(library_[k], i) = std::abs(value(generator));
      }
      if (k == kMask) {
        for (int i = 0; i < kLength; ++i) NV_Ith_S(library_[k], i) = i % 3 == 0 ? 0.0 : 1.0;
      }
      N_Vector fast_template = N_VNew_Serial(kLength, context_);
      install_fast_serial_ops(fast_template);
      fast_[k] = N_VClone(fast_template);  // the integrators use clones
      N_VDestroy(fast_template);
      for (int i = 0; i < kLength; ++i) NV_Ith_S(fast_[k], i) = NV_Ith_S(library_[k], i);
    }
  }
  void TearDown() override {
    for (int k = 0; k < kVectors; ++k) {
      N_VDestroy(library_[k]);
      N_VDestroy(fast_[k]);
    }
    SUNContext_Free(&context_);
  }
  // Bitwise equality of vector k in both sets.
  void expect_same(int k, const char* what) {
    for (int i = 0; i < kLength; ++i) {
      ASSERT_EQ(NV_Ith_S(library_[k], i), NV_Ith_S(fast_[k], i)) << what << ", entry " << i;
    }
  }
  static constexpr int kVectors = 6, kWeight = 4, kMask = 5;
  SUNContext context_ = nullptr;
  std::array<N_Vector, kVectors> library_{}, fast_{};
};

TEST_F(SerialVectorOps, ClonesKeepTheFastOperations) {
  EXPECT_NE(fast_[0]->ops->nvlinearsum, library_[0]->ops->nvlinearsum);
  EXPECT_NE(fast_[0]->ops->nvlinearcombination, nullptr);
  EXPECT_EQ(library_[0]->ops->nvlinearcombination, nullptr);  // SUNDIALS' default: not fused
}

TEST_F(SerialVectorOps, LinearSumRoundsAsTheLibraryInEveryCase) {
  const double coefficients[][2] = {{1, 1},     {1, -1},     {-1, 1},    {-1, -1},
                                    {0.3, 0.3}, {0.3, -0.3}, {1, 0.7},   {0.7, 1},
                                    {-1, 0.7},  {0.7, -1},   {0.3, 0.7}, {-2.5, 1e-3}};
  for (const auto& c : coefficients) {
    const auto sum = [&](std::array<N_Vector, kVectors>& v, int out_x, int out_y) {
      N_VLinearSum(c[0], v[0], c[1], v[1], v[2]);      // separate result
      N_VLinearSum(c[0], v[2], c[1], v[1], v[out_x]);  // result aliases x
      N_VLinearSum(c[0], v[0], c[1], v[3], v[out_y]);  // result aliases y
    };
    sum(library_, 2, 3);
    sum(fast_, 2, 3);
    expect_same(2, "linear sum");
    expect_same(3, "linear sum into y");
  }
}

TEST_F(SerialVectorOps, ElementwiseOperationsAndNormsEqualTheLibrary) {
  for (std::array<N_Vector, kVectors>* v : {&library_, &fast_}) {
    N_VProd((*v)[0], (*v)[1], (*v)[2]);
    N_VDiv((*v)[2], (*v)[kWeight], (*v)[2]);
    N_VScale(0.37, (*v)[2], (*v)[3]);
    N_VScale(-1, (*v)[3], (*v)[3]);
    N_VAbs((*v)[3], (*v)[3]);
    N_VAddConst((*v)[3], 0.25, (*v)[3]);
    N_VInv((*v)[3], (*v)[3]);
  }
  expect_same(2, "product and quotient");
  expect_same(3, "scale, abs, add constant, inverse");
  EXPECT_EQ(N_VDotProd(library_[0], library_[1]), N_VDotProd(fast_[0], fast_[1]));
  EXPECT_EQ(N_VMaxNorm(library_[0]), N_VMaxNorm(fast_[0]));
  EXPECT_EQ(N_VMin(library_[1]), N_VMin(fast_[1]));
  EXPECT_EQ(N_VWrmsNorm(library_[0], library_[kWeight]), N_VWrmsNorm(fast_[0], fast_[kWeight]));
  EXPECT_EQ(N_VWrmsNormMask(library_[0], library_[kWeight], library_[kMask]),
            N_VWrmsNormMask(fast_[0], fast_[kWeight], fast_[kMask]));
  N_VConst(2.5, library_[2]);
  N_VConst(2.5, fast_[2]);
  expect_same(2, "constant");
}

// The fused operations against SUNDIALS' fallback for vectors without them (one scale, then
// one linear sum per further vector), including z = X[0].
TEST_F(SerialVectorOps, FusedOperationsEqualTheLibrarysFallback) {
  double c[] = {0.5, -1.5, 2.25, 1};
  N_VLinearCombination(4, c, library_.data(), library_[4]);
  N_VLinearCombination(4, c, fast_.data(), fast_[4]);
  expect_same(4, "linear combination");
  N_VLinearCombination(3, c, library_.data(), library_[0]);
  N_VLinearCombination(3, c, fast_.data(), fast_[0]);
  expect_same(0, "linear combination into X[0]");
  N_Vector lib_y[] = {library_[1], library_[2]}, lib_z[] = {library_[1], library_[3]};
  N_Vector fast_y[] = {fast_[1], fast_[2]}, fast_z[] = {fast_[1], fast_[3]};
  N_VScaleAddMulti(2, c, library_[0], lib_y, lib_z);
  N_VScaleAddMulti(2, c, fast_[0], fast_y, fast_z);
  expect_same(1, "scale-add-multi into Y");
  expect_same(3, "scale-add-multi");
  N_VScaleVectorArray(2, c, lib_y, lib_z);
  N_VScaleVectorArray(2, c, fast_y, fast_z);
  expect_same(3, "scale vector array");
  N_VLinearSumVectorArray(2, 0.3, lib_y, 0.3, lib_z, lib_z);
  N_VLinearSumVectorArray(2, 0.3, fast_y, 0.3, fast_z, fast_z);
  expect_same(3, "linear sum vector array");
  double lib_norms[2], fast_norms[2];
  N_Vector lib_w[] = {library_[kWeight], library_[kWeight]};
  N_Vector fast_w[] = {fast_[kWeight], fast_[kWeight]};
  N_VWrmsNormVectorArray(2, lib_y, lib_w, lib_norms);
  N_VWrmsNormVectorArray(2, fast_y, fast_w, fast_norms);
  EXPECT_EQ(lib_norms[0], fast_norms[0]);
  EXPECT_EQ(lib_norms[1], fast_norms[1]);
  N_VConstVectorArray(2, -4, lib_z);
  N_VConstVectorArray(2, -4, fast_z);
  expect_same(3, "constant vector array");
}

TEST(FastDenseOps, ZeroCopyAndIPlusCAEqualTheLibrary) {
  SUNContext context = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &context), 0);
  const int n = 5;
  SUNMatrix library = SUNDenseMatrix(n, n, context), fast = SUNDenseMatrix(n, n, context);
  install_fast_dense_ops(fast);
  for (int i = 0; i < n * n; ++i) {
    SUNDenseMatrix_Data(library)[i] = SUNDenseMatrix_Data(fast)[i] = 0.1 * i - 1.3;
  }
  SUNMatrix library_copy = SUNMatClone(library), fast_copy = SUNMatClone(fast);
  EXPECT_EQ(fast_copy->ops->scaleaddi, fast->ops->scaleaddi);  // clones keep the fast ops
  ASSERT_EQ(SUNMatCopy(library, library_copy), 0);
  ASSERT_EQ(SUNMatCopy(fast, fast_copy), 0);
  ASSERT_EQ(SUNMatScaleAddI(-0.37, library_copy), 0);
  ASSERT_EQ(SUNMatScaleAddI(-0.37, fast_copy), 0);
  for (int i = 0; i < n * n; ++i) {
    EXPECT_EQ(SUNDenseMatrix_Data(library_copy)[i], SUNDenseMatrix_Data(fast_copy)[i]) << i;
  }
  ASSERT_EQ(SUNMatZero(fast_copy), 0);
  for (int i = 0; i < n * n; ++i) EXPECT_EQ(SUNDenseMatrix_Data(fast_copy)[i], 0.0);
  for (SUNMatrix A : {library, fast, library_copy, fast_copy}) SUNMatDestroy(A);
  SUNContext_Free(&context);
}

}  // namespace
}  // namespace allmin
