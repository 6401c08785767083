// The libm-bound kernels of batch_kernels.cpp: angular_distance_pairs
// (batch_algebra.hpp) and the kernels of batch_conversions.hpp, on double
// data in w x y z order (batch_kernels.cpp copies them in and out), built
// for size (-Oz, wasm/CMakeLists.txt): the scalar functions they call are
// then the out-of-line ones the single-operation exports use, not a second
// inlined copy.
#include "batch_conversions.hpp"

#include <quatkit/batch_algebra.hpp>
#include <quatkit/batch_conversions.hpp>

namespace quatkit_wasm {

void run_conversion(int k, const double* a, const double* b, double* out, std::size_t m, int c) noexcept {
  constexpr quatkit::component_order wxyz = quatkit::component_order::wxyz;
  const quatkit::euler_convention conv = quatkit::all_euler_conventions[static_cast<std::size_t>(c) % 24];
  switch (k) {
    case 0: quatkit::angular_distance_pairs(a, b, out, m, wxyz); return;
    case 1: quatkit::from_mat3(a, out, m, wxyz); return;
    case 2: quatkit::from_euler(a, conv, out, m, wxyz); return;
    case 3: quatkit::to_euler(a, conv, out, m, wxyz); return;
    case 4: quatkit::from_rotation_vector(a, out, m, wxyz); return;
    default: quatkit::to_rotation_vector(a, out, m, wxyz); return;
  }
}

}  // namespace quatkit_wasm
