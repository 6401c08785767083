// The libm-bound kernels of wasm/src/batch_kernels.cpp, built for size in
// batch_conversions.cpp (their time is in sin, cos, atan2, sqrt and
// divisions, which -O3 does not speed up).
#pragma once

#include <cstddef>

namespace quatkit_wasm {

/// Conversion k (0 angular_distance_pairs, 1 from_mat3, 2 from_euler, 3 to_euler,
/// 4 from_rotation_vector, 5 to_rotation_vector) of m elements of double data, quaternions
/// w x y z; c: the Euler convention's index in quatkit::all_euler_conventions.
void run_conversion(int k, const double* a, const double* b, double* out, std::size_t m, int c) noexcept;

}  // namespace quatkit_wasm
