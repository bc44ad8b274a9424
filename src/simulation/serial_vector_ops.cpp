#include "simulation/serial_vector_ops.hpp"

#include <nvector/nvector_serial.h>

#include <algorithm>
#include <cmath>

namespace allmin {

namespace {

// Each loop reads element i of every operand before writing element i of the result, so any
// result may be one of the operands (SUNDIALS allows that for all of these operations).
inline double* data(N_Vector v) {
  return NV_DATA_S(v);
}
inline sunindextype length(N_Vector v) {
  return NV_LENGTH_S(v);
}

// As N_VLinearSum_Serial rounds: a (x + y) when a = b and a (x - y) when a = -b; its other
// special cases (a or b = +-1) round as a x + b y does.
void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  const sunindextype n = length(x);
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}
void constant(realtype c, N_Vector z) {
  std::fill_n(data(z), length(z), c);
}
void product(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] * yd[i];
}
void divide(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] / yd[i];
}
void scale(realtype c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = c * xd[i];
}
void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = std::abs(xd[i]);
}
void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = 1 / xd[i];
}
void add_constant(N_Vector x, realtype b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  for (sunindextype i = 0, n = length(x); i < n; ++i) zd[i] = xd[i] + b;
}
realtype dot_product(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  double sum = 0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}
realtype max_norm(N_Vector x) {
  const double* xd = data(x);
  double max = 0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) max = std::max(max, std::abs(xd[i]));
  return max;
}
realtype weighted_square_sum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  double sum = 0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}
realtype weighted_square_sum_mask(N_Vector x, N_Vector w, N_Vector id) {
  const double *xd = data(x), *wd = data(w), *idd = data(id);
  double sum = 0;
  for (sunindextype i = 0, n = length(x); i < n; ++i) {
    if (idd[i] > 0) {
      const double p = xd[i] * wd[i];
      sum += p * p;
    }
  }
  return sum;
}
realtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(length(x)));
}
realtype wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return std::sqrt(weighted_square_sum_mask(x, w, id) / static_cast<double>(length(x)));
}
realtype minimum(N_Vector x) {
  const double* xd = data(x);
  double min = xd[0];
  for (sunindextype i = 1, n = length(x); i < n; ++i) min = std::min(min, xd[i]);
  return min;
}

// Fused operations: z = sum_i c_i X_i, and Z_i = a_i x + Y_i, in one pass each.
int linear_combination(int count, realtype* c, N_Vector* X, N_Vector z) {
  double* zd = data(z);
  const sunindextype n = length(z);
  for (sunindextype j = 0; j < n; ++j) {
    double sum = c[0] * data(X[0])[j];
    for (int i = 1; i < count; ++i) sum += c[i] * data(X[i])[j];
    zd[j] = sum;
  }
  return 0;
}
int scale_add_multi(int count, realtype* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = data(x);
  const sunindextype n = length(x);
  for (int i = 0; i < count; ++i) {
    const double *yd = data(Y[i]), ai = a[i];
    double* zd = data(Z[i]);
    for (sunindextype j = 0; j < n; ++j) zd[j] = ai * xd[j] + yd[j];
  }
  return 0;
}
int linear_sum_array(int count, realtype a, N_Vector* X, realtype b, N_Vector* Y, N_Vector* Z) {
  for (int i = 0; i < count; ++i) linear_sum(a, X[i], b, Y[i], Z[i]);
  return 0;
}
int scale_array(int count, realtype* c, N_Vector* X, N_Vector* Z) {
  for (int i = 0; i < count; ++i) scale(c[i], X[i], Z[i]);
  return 0;
}
int constant_array(int count, realtype c, N_Vector* Z) {
  for (int i = 0; i < count; ++i) constant(c, Z[i]);
  return 0;
}
int wrms_norm_array(int count, N_Vector* X, N_Vector* W, realtype* norms) {
  for (int i = 0; i < count; ++i) norms[i] = wrms_norm(X[i], W[i]);
  return 0;
}

// Dense matrices: contiguous column-major storage, so flat loops.
int dense_zero(SUNMatrix A) {
  std::fill_n(SUNDenseMatrix_Data(A), SUNDenseMatrix_LData(A), 0.0);
  return SUNMAT_SUCCESS;
}
int dense_copy(SUNMatrix from, SUNMatrix to) {
  const sunindextype n = SUNDenseMatrix_LData(from);
  if (SUNDenseMatrix_LData(to) != n) return SUNMAT_ILL_INPUT;
  std::copy_n(SUNDenseMatrix_Data(from), n, SUNDenseMatrix_Data(to));
  return SUNMAT_SUCCESS;
}
// A = c A + I.
int dense_scale_add_identity(realtype c, SUNMatrix A) {
  const sunindextype rows = SUNDenseMatrix_Rows(A), n = SUNDenseMatrix_LData(A);
  realtype* values = SUNDenseMatrix_Data(A);
  for (sunindextype i = 0; i < n; ++i) values[i] *= c;
  for (sunindextype i = 0; i < std::min(rows, SUNDenseMatrix_Columns(A)); ++i)
    values[i * rows + i] += 1;
  return SUNMAT_SUCCESS;
}
SUNMatrix dense_clone(SUNMatrix A) {
  SUNMatrix clone = SUNDenseMatrix(SUNDenseMatrix_Rows(A), SUNDenseMatrix_Columns(A), A->sunctx);
  if (clone) install_fast_dense_ops(clone);
  return clone;
}

}  // namespace

void install_fast_serial_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = add_constant;
  ops->nvdotprod = dot_product;
  ops->nvdotprodlocal = dot_product;
  ops->nvmaxnorm = max_norm;
  ops->nvmaxnormlocal = max_norm;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwrmsnormmask = wrms_norm_mask;
  ops->nvwsqrsumlocal = weighted_square_sum;
  ops->nvwsqrsummasklocal = weighted_square_sum_mask;
  ops->nvmin = minimum;
  ops->nvminlocal = minimum;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvlinearsumvectorarray = linear_sum_array;
  ops->nvscalevectorarray = scale_array;
  ops->nvconstvectorarray = constant_array;
  ops->nvwrmsnormvectorarray = wrms_norm_array;
}

void install_fast_dense_ops(SUNMatrix A) {
  A->ops->zero = dense_zero;
  A->ops->copy = dense_copy;
  A->ops->scaleaddi = dense_scale_add_identity;
  A->ops->clone = dense_clone;
}

}  // namespace allmin
