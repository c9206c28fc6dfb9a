#pragma once
// Leaner arithmetic for SUNDIALS' serial vectors and dense matrices of the simulator.
//
// CVODE spends most of its own time in vector operations on the state (2n = 12 numbers for the
// paper's arm): some thirty per step (the Nordsieck predictor alone adds q(q + 1)/2 linear sums).
// Debian's serial N_Vector does each with a run of special-case branches around loops that the
// library's build does not vectorise, some 280 instructions for a 12-element linear sum
// (callgrind, docs/performance.md). These replacements compute the same element-wise formulas,
// in plain loops that GCC vectorises; CVODE clones its work vectors from the state and the
// clones inherit the operations table.
//
// This makes up for the build flags of Debian's SUNDIALS, not for anything in SUNDIALS itself: a
// SUNDIALS built with optimisation and vectorisation makes it unnecessary. It fills SUNDIALS 6's
// operation tables (the top-level CMakeLists.txt refuses SUNDIALS 7, whose tables differ).

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace flexarm::detail {

/// Replaces the arithmetic operations of a serial vector (and so of every vector CVODE clones from
/// it) with the leaner ones; enables the fused operations. The results are those of the serial
/// implementation up to the order of floating-point summation in the norms and dot products.
void useLeanVectorOperations(N_Vector vector);

/// Replaces the copy and the I + c A update of a dense matrix (those CVODE's linear-solver setup
/// applies to its Newton matrix: both are element-wise loops over the 4n² entries, at about fifty
/// instructions an entry in Debian's build). Clones do not inherit them (SUNMatClone_Dense makes
/// a fresh matrix); CVODE's copy back from its saved Jacobian keeps the serial one.
void useLeanDenseMatrixOperations(SUNMatrix matrix);

}  // namespace flexarm::detail
