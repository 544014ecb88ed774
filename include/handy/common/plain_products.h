// The step's small products on plain doubles, each sum taken in the order Eigen's fixed-size
// products take it, so that code written with them gives Eigen's bits. Why: built with Eigen,
// the step's 3x3 and 6-vector temporaries were written entry by entry and read back as packets
// through memory, which stalls; on plain doubles they stay in registers (VehicleModel::
// StateDerivative 30 % faster in a microbenchmark, a sweep 11 % faster, the same bits;
// tests/model/vehicle_model_test.cc checks it). The same bits hold where no multiply-add is
// fused (x86-64 without -march, the project's builds); with FMA both round otherwise.
#pragma once

#include "handy/common/types.h"

namespace handy::plain {

/// y = A x for a column-major 6x6 A (Eigen's storage), each y_i summed over k = 0..5 in order.
HANDY_STEP_INLINE void Product6(const double* A, const double* x, double* y) noexcept {
  for (int i = 0; i < 6; ++i) {
    double s = A[i] * x[0];
    for (int k = 1; k < 6; ++k) s = A[i + 6 * k] * x[k] + s;
    y[i] = s;
  }
}

/// y = R x for a 3x3 R given row by row: Eigen sums rows 0 and 1 left to right (one packet)
/// and row 2 as a + (b + c) (its unrolled reduction).
HANDY_STEP_INLINE void Product3(const double (&R)[9], const double* x, double* y) noexcept {
  y[0] = (R[0] * x[0] + R[1] * x[1]) + R[2] * x[2];
  y[1] = (R[3] * x[0] + R[4] * x[1]) + R[5] * x[2];
  y[2] = R[6] * x[0] + (R[7] * x[1] + R[8] * x[2]);
}

/// c = a x b, as Eigen's cross.
HANDY_STEP_INLINE void Cross3(const double* a, const double* b, double* c) noexcept {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace handy::plain
