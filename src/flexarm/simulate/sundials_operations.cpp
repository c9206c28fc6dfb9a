#include "flexarm/simulate/sundials_operations.hpp"

#include <algorithm>
#include <cmath>

namespace flexarm::detail {
namespace {

// The data and length of a serial vector (the layout nvector_serial.h documents).
inline sunrealtype* data(N_Vector v) {
  return NV_DATA_S(v);
}
inline sunindextype length(N_Vector v) {
  return NV_LENGTH_S(v);
}

// z_i = op(x_i, y_i) and z_i = op(x_i): element-wise, so z may be x or y.
template <class Operation>
void binary(N_Vector x, N_Vector y, N_Vector z, Operation operation) {
  const sunrealtype* xd = data(x);
  const sunrealtype* yd = data(y);
  sunrealtype* zd = data(z);
  const sunindextype n = length(x);
  // z_i depends on x_i and y_i alone, so the loop vectorises even when z is x or y.
#pragma GCC ivdep
  for (sunindextype i = 0; i < n; ++i) {
    zd[i] = operation(xd[i], yd[i]);
  }
}

template <class Operation>
void unary(N_Vector x, N_Vector z, Operation operation) {
  const sunrealtype* xd = data(x);
  sunrealtype* zd = data(z);
  const sunindextype n = length(x);
#pragma GCC ivdep
  for (sunindextype i = 0; i < n; ++i) {
    zd[i] = operation(xd[i]);
  }
}

void linearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  binary(x, y, z, [a, b](sunrealtype xi, sunrealtype yi) { return a * xi + b * yi; });
}

void constant(sunrealtype c, N_Vector z) {
  std::fill_n(data(z), length(z), c);
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  binary(x, y, z, [](sunrealtype xi, sunrealtype yi) { return xi * yi; });
}

void divide(N_Vector x, N_Vector y, N_Vector z) {
  binary(x, y, z, [](sunrealtype xi, sunrealtype yi) { return xi / yi; });
}

void scale(sunrealtype c, N_Vector x, N_Vector z) {
  unary(x, z, [c](sunrealtype xi) { return c * xi; });
}

void absolute(N_Vector x, N_Vector z) {
  unary(x, z, [](sunrealtype xi) { return std::abs(xi); });
}

void inverse(N_Vector x, N_Vector z) {
  unary(x, z, [](sunrealtype xi) { return 1.0 / xi; });
}

void addConstant(N_Vector x, sunrealtype b, N_Vector z) {
  unary(x, z, [b](sunrealtype xi) { return xi + b; });
}

// Σ term(x_i, y_i).
template <class Term>
sunrealtype sumOf(N_Vector x, N_Vector y, Term term) {
  const sunrealtype* xd = data(x);
  const sunrealtype* yd = data(y);
  const sunindextype n = length(x);
  sunrealtype sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    sum += term(xd[i], yd[i]);
  }
  return sum;
}

sunrealtype dotProduct(N_Vector x, N_Vector y) {
  return sumOf(x, y, [](sunrealtype xi, sunrealtype yi) { return xi * yi; });
}

sunrealtype maximumNorm(N_Vector x) {
  const sunrealtype* xd = data(x);
  sunrealtype largest = 0.0;
  for (sunindextype i = 0; i < length(x); ++i) {
    largest = std::max(largest, std::abs(xd[i]));
  }
  return largest;
}

// Σ (x_i w_i)², the weighted sum of squares behind CVODE's error norms.
sunrealtype weightedSquareSum(N_Vector x, N_Vector w) {
  return sumOf(x, w, [](sunrealtype xi, sunrealtype wi) { return (xi * wi) * (xi * wi); });
}

sunrealtype weightedRmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(weightedSquareSum(x, w) / static_cast<sunrealtype>(length(x)));
}

// z = Σ c_k X_k. Each element is summed before it is written, so z may be one of the X_k. CVODE
// combines at most the q_max + 1 = 6 vectors of its Nordsieck history; longer sums go to the
// serial implementation.
int linearCombination(int count, sunrealtype* c, N_Vector* x, N_Vector z) {
  constexpr int kMostVectors = 6;
  if (count > kMostVectors) {
    return N_VLinearCombination_Serial(count, c, x, z);
  }
  const sunrealtype* xs[kMostVectors];
  for (int k = 0; k < count; ++k) {
    xs[k] = data(x[k]);
  }
  sunrealtype* zd = data(z);
  const sunindextype n = length(z);
  for (sunindextype i = 0; i < n; ++i) {
    sunrealtype sum = 0.0;
    for (int k = 0; k < count; ++k) {
      sum += c[k] * xs[k][i];
    }
    zd[i] = sum;
  }
  return 0;
}

// Z_k = a_k x + Y_k for k < count. Z_k may be Y_k; a Z_k that is x itself (later k would read the
// overwritten x) goes to the serial implementation.
int scaleAddMulti(int count, sunrealtype* a, N_Vector x, N_Vector* y, N_Vector* z) {
  const sunrealtype* xd = data(x);
  for (int k = 0; k < count; ++k) {
    if (data(z[k]) == xd) {
      return N_VScaleAddMulti_Serial(count, a, x, y, z);
    }
  }
  const sunindextype n = length(x);
  for (int k = 0; k < count; ++k) {
    const sunrealtype* yd = data(y[k]);
    sunrealtype* zd = data(z[k]);
    const sunrealtype ak = a[k];
    for (sunindextype i = 0; i < n; ++i) {
      zd[i] = ak * xd[i] + yd[i];
    }
  }
  return 0;
}

// B = A, for dense matrices of the same shape (SUNMatCopy's contract).
int copyDense(SUNMatrix a, SUNMatrix b) {
  if (SM_ROWS_D(a) != SM_ROWS_D(b) || SM_COLUMNS_D(a) != SM_COLUMNS_D(b)) {
    return SUNMAT_ILL_INPUT;
  }
  std::copy_n(SM_DATA_D(a), SM_LDATA_D(a), SM_DATA_D(b));
  return SUNMAT_SUCCESS;
}

// A = c A + I, for a square dense matrix.
int scaleAddIdentityDense(sunrealtype c, SUNMatrix a) {
  const sunindextype rows = SM_ROWS_D(a);
  if (rows != SM_COLUMNS_D(a)) {
    return SUNMAT_ILL_INPUT;
  }
  sunrealtype* entries = SM_DATA_D(a);
  const sunindextype count = SM_LDATA_D(a);
  for (sunindextype k = 0; k < count; ++k) {
    entries[k] *= c;
  }
  for (sunindextype j = 0; j < rows; ++j) {
    entries[j * rows + j] += 1.0;  // column-major
  }
  return SUNMAT_SUCCESS;
}

}  // namespace

void useLeanDenseMatrixOperations(SUNMatrix matrix) {
  matrix->ops->copy = copyDense;
  matrix->ops->scaleaddi = scaleAddIdentityDense;
}

void useLeanVectorOperations(N_Vector vector) {
  N_VEnableFusedOps_Serial(vector, SUNTRUE);
  N_Vector_Ops ops = vector->ops;
  ops->nvlinearsum = linearSum;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = addConstant;
  ops->nvdotprod = dotProduct;
  ops->nvdotprodlocal = dotProduct;
  ops->nvmaxnorm = maximumNorm;
  ops->nvmaxnormlocal = maximumNorm;
  ops->nvwrmsnorm = weightedRmsNorm;
  ops->nvwsqrsumlocal = weightedSquareSum;
  ops->nvlinearcombination = linearCombination;
  ops->nvscaleaddmulti = scaleAddMulti;
}

}  // namespace flexarm::detail
