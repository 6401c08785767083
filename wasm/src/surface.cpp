// Raw exports of the main module for what is not a number in, numbers out:
// text (format / parse), the Euler convention names and the mean of a whole
// array of quaternions.  (The core's errors by name, the enum values and the
// heap statistics, which every module of the package has, are runtime.cpp.)  wasm/js/surface.js gives them to the JS layer
// under the names it calls (module.formatQuat, module.lastError, …), with the
// strings converted there.
//
// Why not embind, which these used to go through: its JS runtime was most of
// Emscripten's loader (8 of its 10 KB gzipped) and its C++ side a few KB of
// the .wasm, for seven functions whose strings are a few lines of JS to move.
// Text crosses as UTF-8 in the heap: JS hands in (pointer, byte length) of a
// buffer it allocated, and reads back a NUL-terminated string this file keeps
// (a static buffer, valid until the next call).  Structured results use the
// `out` area and the error state of scratch.hpp, like every raw export.
#include <emscripten/emscripten.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <quatkit/batch.hpp>
#include <quatkit/euler.hpp>
#include <quatkit/mean.hpp>
#include <quatkit/result.hpp>
#include <quatkit/text.hpp>

#include "scratch.hpp"
#include "utf8_text.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

namespace {

/// The last text an export returned (format, the convention names).
std::string text_result;

}  // namespace

extern "C" {

/// digits 0: the shortest exact text; 1…17: significant digits (the JS layer
/// checks the range).  Returns the text (NUL-terminated); its byte length in out[0].
EMSCRIPTEN_KEEPALIVE const char* qk_format_quat(QUAT(q), int notation, int digits) {
  const Q value = Q_(q);
  const auto n = static_cast<qk::notation>(notation);
  text_result = digits > 0 ? qk::format(value, n, digits) : qk::format(value, n);
  store(static_cast<double>(text_result.size()));
  return text_result.c_str();
}

/// The quaternion in the `bytes` bytes of UTF-8 at `text` (out: w x y z), or
/// the parse error, its position in UTF-16 code units.
EMSCRIPTEN_KEEPALIVE int qk_parse_quat(const char* text, std::size_t bytes) {
  const std::string_view s = view(text, bytes);
  const qk::result<Q> r = qk::try_parse_quaternion<double>(s);
  if (r) return store_result(r);
  const int status = fail(r.error());
  last_error_position = utf16_units(s, r.error().position);
  return status;
}

/// The 24 names of quatkit::all_euler_conventions in order, space-separated.
EMSCRIPTEN_KEEPALIVE const char* qk_euler_convention_names() {
  text_result.clear();
  for (const qk::euler_convention& c : qk::all_euler_conventions) {
    if (!text_result.empty()) text_result += ' ';
    text_result += qk::to_string(c);
  }
  return text_result.c_str();
}

/// The index of a convention name in all_euler_conventions (out[0]), or the
/// core's verdict on a name that is not one of the 24, in the words of the
/// function the user called (`caller`: 0 parse_euler_convention, 1 from_euler,
/// 2 to_euler).
EMSCRIPTEN_KEEPALIVE int qk_parse_euler_convention(const char* text, std::size_t bytes, int caller) {
  const std::string_view seq = view(text, bytes);
  const qk::result<qk::euler_convention> conv = qk::try_parse_euler_convention(seq);
  if (conv) {
    for (std::size_t i = 0; i < qk::all_euler_conventions.size(); ++i) {
      if (qk::all_euler_conventions[i] == *conv) {
        store(static_cast<double>(i));
        return 0;
      }
    }
  }
  qk::error e = conv.error();
  if (caller == 1) e = qk::try_from_euler(std::array<double, 3>{0, 0, 0}, seq).error();
  if (caller == 2) e = qk::try_to_euler(Q::identity(), seq).error();
  return fail(e);
}

/// The weighted mean rotation of n quaternions packed w x y z as doubles at
/// heap address `quats` (weights: n doubles at `weights`, or 0), where the JS
/// layer staged them (out: w x y z).
EMSCRIPTEN_KEEPALIVE int qk_mean_of(std::uintptr_t quats, std::uintptr_t weights, std::size_t n) {
  static_assert(sizeof(Q) == 4 * sizeof(double), "packed doubles");
  return store_result(qk::try_mean(reinterpret_cast<const Q*>(quats), reinterpret_cast<const double*>(weights), n));
}

}  // extern "C"
