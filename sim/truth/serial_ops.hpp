#pragma once
// Compiled replacements for the three N_Vector operations the truth's integrators spend their
// time in (issue 19 item 1, docs/montecarlo.md "Speed of one run"): N_VLinearSum, N_VScale and
// N_VLinearCombination on a serial vector.
//
// Why: CVodeGetDky's interpolation of each frame's state (q + 1 Nordsieck columns, up to 13) goes
// through SUNDIALS' generic N_VLinearCombination, one N_VLinearSum per column with the partial sums
// stored between them; here the columns are summed in registers. Against Debian's package, which
// is built without optimisation (its kernels spill every loop variable to the stack, about 25
// instructions an element), all three also stand in for the -O0 kernels; tools/deps/sundials.sh's
// -O2 build is the default now. These do the same IEEE operations on each element, in the same order, with the same
// special cases (a coefficient of +-1, a == b, a == -b, the output aliasing an input) as
// nvector_serial's N_VLinearSum_Serial / N_VScale_Serial and the generic N_VLinearCombination
// fallback (N_VScale of the first column, then N_VLinearSum of each next one into the sum), so
// the integrators' results are bit-identical (tests/sim/test_serial_ops.cpp checks every case
// against the library's own kernels).
#include <nvector/nvector_serial.h>

namespace sim {

// Sets the three operations on v's ops table. Vectors the solvers clone from v (CVodeInit,
// ERKStepCreate and the nonlinear solver clone the state vector) copy the table, so installing
// them on the state vector before the solver is created covers every vector it works on.
void install_serial_ops(N_Vector v);

// The operations themselves (for the test against the library's kernels).
void serial_linear_sum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z);
void serial_scale(sunrealtype c, N_Vector x, N_Vector z);
int serial_linear_combination(int nvec, sunrealtype* c, N_Vector* X, N_Vector z);

}  // namespace sim
