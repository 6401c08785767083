// Raw exports: Euler angles in the 24 conventions (quatkit/euler.hpp).
// A convention crosses as its index in quatkit::all_euler_conventions;
// JavaScript builds its name → index table from qk_euler_convention_name,
// and asks the core's parser for the message when a name is not in it.
#include <emscripten/emscripten.h>

#include <array>
#include <cstddef>
#include <string_view>

#include <quatkit/euler.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

namespace {
qk::euler_convention convention(int index) noexcept { return qk::all_euler_conventions[static_cast<std::size_t>(index)]; }
}  // namespace

extern "C" {

EMSCRIPTEN_KEEPALIVE int qk_euler_convention_count() { return static_cast<int>(qk::all_euler_conventions.size()); }
EMSCRIPTEN_KEEPALIVE const char* qk_euler_convention_name(int index) { return qk::to_string(convention(index)); }
/// The core's verdict on a convention name (`length` UTF-8 bytes in the
/// heap): its index in all_euler_conventions, or −status with the error in
/// the words of the function the user called (`caller`: 0
/// parse_euler_convention, 1 from_euler, 2 to_euler).
EMSCRIPTEN_KEEPALIVE int qk_parse_euler_convention(const char* text, std::size_t length, int caller) {
  const std::string_view seq(text, length);
  const qk::result<qk::euler_convention> conv = qk::try_parse_euler_convention(seq);
  if (conv) {
    for (std::size_t i = 0; i < qk::all_euler_conventions.size(); ++i)
      if (qk::all_euler_conventions[i] == *conv) return static_cast<int>(i);
  }
  qk::error e = conv.error();
  if (caller == 1) e = qk::try_from_euler(std::array<double, 3>{0, 0, 0}, seq).error();
  if (caller == 2) e = qk::try_to_euler(qk::quatd::identity(), seq).error();
  return -fail(e);
}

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
