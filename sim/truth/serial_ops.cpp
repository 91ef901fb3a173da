#include "sim/truth/serial_ops.hpp"

#include "sim/truth/ode_system.hpp"

// Every kernel below computes each element from the same operands with the same IEEE double
// operations, in the same order, as the SUNDIALS serial kernel it replaces; only the loop around
// them is compiled better. No FMA: the project builds for the x86-64 baseline (no -mfma), where
// GCC cannot contract a * x + y into one rounding.

namespace sim {

namespace {

double* data(N_Vector v) { return NV_DATA_S(v); }
sunindextype length(N_Vector v) { return NV_LENGTH_S(v); }

// y <- a x + y, with nvector_serial's special cases: a = 1 adds, a = -1 subtracts (a product by
// +-1 is exact, but the special case also keeps a NaN's sign as the library does).
void axpy(sunrealtype a, const double* x, double* y, sunindextype n) {
  if (a == 1.0) {
    for (sunindextype i = 0; i < n; ++i) y[i] += x[i];
  } else if (a == -1.0) {
    for (sunindextype i = 0; i < n; ++i) y[i] -= x[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) y[i] += a * x[i];
  }
}

// The fallback N_VLinearCombination on whole vectors: z = c0 X0 (N_VScale), then
// z <- c_i X_i + z for i = 1.. (N_VLinearSum with b = 1 into z, the axpy case). Correct for any
// aliasing of z with the X_i, since it is the library's own sequence of vector operations.
void combine_sequential(int nvec, const sunrealtype* c, N_Vector* X, N_Vector z) {
  serial_scale(c[0], X[0], z);
  const sunindextype n = length(z);
  for (int i = 1; i < nvec; ++i) axpy(c[i], data(X[i]), data(z), n);
}

// The same sums element by element in registers, for a state-sized vector z that no X_i (i >= 1)
// aliases: element j still sees c0 X0[j], then + c1 X1[j], + c2 X2[j], ... in that order, so
// each element is rounded exactly as in combine_sequential; only the stores of the partial sums
// between columns are gone. (X0 may be z: its element is read before z is written.)
template <int N>
void combine_fixed(int nvec, const sunrealtype* c, N_Vector* X, N_Vector z) {
  double acc[N];
  const double* x0 = data(X[0]);
  if (X[0] == z) {  // N_VScale in place: always the product
    _Pragma("GCC unroll 16") for (int j = 0; j < N; ++j) acc[j] = c[0] * x0[j];
  } else if (c[0] == 1.0) {
    _Pragma("GCC unroll 16") for (int j = 0; j < N; ++j) acc[j] = x0[j];
  } else if (c[0] == -1.0) {
    _Pragma("GCC unroll 16") for (int j = 0; j < N; ++j) acc[j] = -x0[j];
  } else {
    _Pragma("GCC unroll 16") for (int j = 0; j < N; ++j) acc[j] = c[0] * x0[j];
  }
  for (int i = 1; i < nvec; ++i) {
    const double* xi = data(X[i]);
    const double ci = c[i];
    if (ci == 1.0) {
      _Pragma("GCC unroll 16") for (int j = 0; j < N; ++j) acc[j] += xi[j];
    } else if (ci == -1.0) {
      _Pragma("GCC unroll 16") for (int j = 0; j < N; ++j) acc[j] -= xi[j];
    } else {
      _Pragma("GCC unroll 16") for (int j = 0; j < N; ++j) acc[j] += ci * xi[j];
    }
  }
  double* zd = data(z);
  _Pragma("GCC unroll 16") for (int j = 0; j < N; ++j) zd[j] = acc[j];
}

}  // namespace

void serial_scale(sunrealtype c, N_Vector x, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  double* zd = data(z);
  if (z == x) {  // in place: the product, whatever c is
    for (sunindextype i = 0; i < n; ++i) zd[i] *= c;
  } else if (c == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i];
  } else if (c == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = -xd[i];
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
  }
}

// nvector_serial's case analysis, in its order: the axpy cases first, then a, b = +-1, then
// a == b (c (x + y): one product, not two) and a == -b (c (x - y)), then the general a x + b y.
void serial_linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
  const sunindextype n = length(x);
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  if (b == 1.0 && z == y) return axpy(a, xd, zd, n);
  if (a == 1.0 && z == x) return axpy(b, yd, zd, n);
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if (a == 1.0 && b == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
    return;
  }
  if (a == -1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
    return;
  }
  if (a == 1.0) {  // b y + x
    for (sunindextype i = 0; i < n; ++i) zd[i] = (b * yd[i]) + xd[i];
    return;
  }
  if (b == 1.0) {  // a x + y
    for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + yd[i];
    return;
  }
  if (a == -1.0) {  // b y - x
    for (sunindextype i = 0; i < n; ++i) zd[i] = (b * yd[i]) - xd[i];
    return;
  }
  if (b == -1.0) {  // a x - y
    for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) - yd[i];
    return;
  }
  if (a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = (a * xd[i]) + (b * yd[i]);
}

int serial_linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  bool aliased = false;
  for (int i = 1; i < nvec; ++i) aliased = aliased || X[i] == z;
  if (!aliased && length(z) == kStateSize)
    combine_fixed<kStateSize>(nvec, c, X, z);
  else
    combine_sequential(nvec, c, X, z);
  return 0;
}

void install_serial_ops(N_Vector v) {
  v->ops->nvlinearsum = serial_linear_sum;
  v->ops->nvscale = serial_scale;
  v->ops->nvlinearcombination = serial_linear_combination;
}

}  // namespace sim
