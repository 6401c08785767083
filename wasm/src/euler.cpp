// Raw exports: Euler angles in the 24 conventions (quatkit/euler.hpp).
// A convention crosses as its index in quatkit::all_euler_conventions;
// JavaScript builds its name → index table from the names and asks the
// core's parser about any other name, both in surface.cpp.
#include <emscripten/emscripten.h>

#include <array>
#include <cstddef>

#include <quatkit/euler.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

namespace {
qk::euler_convention convention(int index) noexcept { return qk::all_euler_conventions[static_cast<std::size_t>(index)]; }
}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_from_euler(double a, double b, double c, int index) {
  return store_result(qk::try_from_euler(std::array<double, 3>{a, b, c}, convention(index)));
}
/// out: the three angles, then 1 for gimbal lock or 0.
EMSCRIPTEN_KEEPALIVE int qk_to_euler(QUAT(q), int index) {
  const auto r = qk::try_to_euler(Q_(q), convention(index));
  if (!r) return fail(r.error());
  for (int n = 0; n < 3; ++n) store(r->angles[static_cast<std::size_t>(n)], n);
  store(r->gimbal_lock ? 1.0 : 0.0, 3);
  return 0;
}

}  // extern "C"
