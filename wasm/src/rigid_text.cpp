// Raw exports of quatkit/rigid's module for the pose text (quatkit/pose.hpp's
// format and try_parse_pose), converted by wasm/js/rigid.js as surface.js
// does for the main module: UTF-8 in the heap in, a NUL-terminated string
// this file keeps (valid until the next call) out.
#include <emscripten/emscripten.h>

#include <cstddef>
#include <string>
#include <string_view>

#include <quatkit/pose.hpp>
#include <quatkit/result.hpp>
#include <quatkit/text.hpp>

#include "scratch.hpp"
#include "utf8_text.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

namespace {
std::string text_result;
}  // namespace

extern "C" {

/// The pose (rotation w x y z, translation) as formatPose's text
/// "{q: [s, (x, y, z)], t: (tx, ty, tz)}" (NUL-terminated).
EMSCRIPTEN_KEEPALIVE const char* qk_format_pose(QUAT(q), VEC(t)) {
  text_result = qk::format(qk::posed{Q_(q), V_(t)});
  return text_result.c_str();
}

/// The pose in the `bytes` bytes of UTF-8 at `text` (out: w x y z, tx ty tz),
/// or the parse error, its position in UTF-16 code units; a number that
/// overflows to infinity is errc::non_finite.
EMSCRIPTEN_KEEPALIVE int qk_parse_pose(const char* text, std::size_t bytes) {
  const std::string_view s = view(text, bytes);
  const qk::result<qk::posed> r = qk::try_parse_pose<double>(s);
  if (!r) {
    const int status = fail(r.error());
    last_error_position = utf16_units(s, r.error().position);
    return status;
  }
  if (!finite(r->rotation) || !finite(r->translation)) return fail({qk::errc::non_finite, "parse_pose: the text has a NaN or infinite number", 0});
  store(r->rotation, 0);
  store(r->translation, 4);
  return 0;
}

}  // extern "C"
