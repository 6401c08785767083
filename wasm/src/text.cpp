// Raw exports: quaternions as text (quatkit/text.hpp).  format writes into a
// static string that JavaScript decodes; parse reads `length` UTF-8 bytes
// from a heap buffer JavaScript filled.  No embind: see wasm/CMakeLists.txt.
#include <emscripten/emscripten.h>

#include <cstddef>
#include <string>
#include <string_view>

#include <quatkit/text.hpp>

#include "scratch.hpp"

using namespace quatkit_wasm;
namespace qk = quatkit;

namespace {
std::string text;  // the last formatted quaternion
}  // namespace

extern "C" {

/// notation: 0 sheet, 1 hamilton, 2 array_wxyz (quatkit::notation);
/// digits 0: the shortest round trip, else significant digits.
/// Returns the length of the text at qk_text().
EMSCRIPTEN_KEEPALIVE int qk_format(QUAT(q), int notation, int digits) {
  const auto n = static_cast<qk::notation>(notation);
  text = digits > 0 ? qk::format(Q_(q), n, digits) : qk::format(Q_(q), n);
  return static_cast<int>(text.size());
}
EMSCRIPTEN_KEEPALIVE const char* qk_text() { return text.c_str(); }

EMSCRIPTEN_KEEPALIVE int qk_parse(const char* bytes, std::size_t length) {
  return store_result(qk::try_parse_quaternion<double>(std::string_view(bytes, length)));
}

}  // extern "C"
