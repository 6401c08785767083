// The part of the API that crosses the boundary through embind: text
// (format / parse), the enums the JS layer hands over or reads (notation,
// component order), the core's errors by name, the Euler convention names,
// the mean of a whole array of quaternions, and the heap statistics.
//
// Why only these: one embind call costs 100–300 ns (it converts its
// arguments and results in JavaScript), so the single operations a frame
// calls thousands of times — multiply, rotate, normalize, slerp, … — stay
// raw C exports (see scratch.hpp).  Here the work itself (building a
// string, scanning text, an eigen-decomposition over n quaternions) costs
// more than the crossing, and embind gives what the raw convention lacks:
// strings, structured results, names from the core.  Everything crosses by
// value (value_object, std::string, numbers): the JS user never delete()s.
#include <emscripten/bind.h>
#include <emscripten/emscripten.h>
#include <emscripten/emmalloc.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include <quatkit/axis_angle.hpp>
#include <quatkit/batch.hpp>
#include <quatkit/euler.hpp>
#include <quatkit/mean.hpp>
#include <quatkit/result.hpp>
#include <quatkit/text.hpp>

#include "scratch.hpp"

namespace qk = quatkit;
namespace em = emscripten;
using quatkit_wasm::Q;

namespace {

/// A core error as JavaScript sees it: the errc's name ("parse_error"),
/// the message, and the position (parse offset in UTF-16 code units, or an
/// array index).
struct core_error {
  std::string code;
  std::string message;
  double position = 0;
};

core_error from_core(const qk::error& e, std::size_t position) {
  return {qk::to_string(e.code), e.message, static_cast<double>(position)};
}

/// A quaternion (flat: w, x, y, z beside `ok`), or the error that prevented it.
///
/// Why flat, and why no value_object for the quaternion itself: embind keeps
/// each value_object's fields in a plain object keyed by field name, whose
/// values are {read, write} objects.  Built key by key from {}, that object
/// shares V8's hidden-class tree with every `{w, x, y, z}` literal in the
/// program, so its object-valued fields would turn the `w, x, y, z` fields
/// of all the user's quaternions from unboxed doubles into tagged values:
/// each store of a number into them would then allocate (measured: a
/// single-op multiply into an `out` object went from 12 to 38 ns).  The
/// records here start with `ok` or `code`, keys no quaternion or vector has.
/// tests/wasm/engine_shapes.test.js keeps it so.
struct quat_outcome {
  bool ok = false;
  double w = 1, x = 0, y = 0, z = 0;
  core_error error;
};

quat_outcome outcome(const qk::result<Q>& r, std::size_t position) {
  if (r) return {true, r->w, r->x, r->y, r->z, {}};
  return {false, 1, 0, 0, 0, from_core(r.error(), position)};
}

/// A convention's index in quatkit::all_euler_conventions, or the error.
struct euler_outcome {
  bool ok = false;
  int index = -1;
  core_error error;
};

/// The UTF-16 length of the first `bytes` bytes of UTF-8 text (JS strings
/// count UTF-16 code units; the core counts bytes).  A 4-byte sequence is a
/// surrogate pair, every other sequence one unit.
std::size_t utf16_units(const std::string& utf8, std::size_t bytes) noexcept {
  std::size_t units = 0;
  for (std::size_t i = 0; i < bytes && i < utf8.size(); ++i) {
    const auto c = static_cast<unsigned char>(utf8[i]);
    if ((c & 0xC0) != 0x80) units += c >= 0xF0 ? 2 : 1;
  }
  return units;
}

/// digits 0: the shortest exact text; 1…17: significant digits (the JS layer checks the range).
std::string format_quat(double w, double x, double y, double z, qk::notation n, int digits) {
  const Q q = Q::from_wxyz(w, x, y, z);
  return digits > 0 ? qk::format(q, n, digits) : qk::format(q, n);
}

quat_outcome parse_quat(const std::string& text) {
  const qk::result<Q> r = qk::try_parse_quaternion<double>(text);
  return outcome(r, r ? 0 : utf16_units(text, r.error().position));
}

/// The error of the last raw export that failed (its status was 1 + errc).
core_error last_error() {
  return {qk::to_string(quatkit_wasm::last_error_code), quatkit_wasm::last_error_message,
          static_cast<double>(quatkit_wasm::last_error_position)};
}

}  // namespace

extern "C" {
/// Degrees ↔ radians (quatkit/axis_angle.hpp): the JS layer's radiansFromDegrees,
/// degreesFromRadians and every `{ degrees: true }`.  The result is returned, not stored.
EMSCRIPTEN_KEEPALIVE double qk_radians_from_degrees(double degrees) { return qk::radians_from_degrees(degrees); }
EMSCRIPTEN_KEEPALIVE double qk_degrees_from_radians(double radians) { return qk::degrees_from_radians(radians); }
}

namespace {

/// Which build this binary is, "simd" (-msimd128) or "scalar": the JS layer
/// reports it as qk.build, whichever glue loaded it.
std::string build_name() {
#ifdef __wasm_simd128__
  return "simd";
#else
  return "scalar";
#endif
}

/// The 24 names of quatkit::all_euler_conventions in order, space-separated.
std::string euler_convention_names() {
  std::string names;
  for (const qk::euler_convention& c : qk::all_euler_conventions) {
    if (!names.empty()) names += ' ';
    names += qk::to_string(c);
  }
  return names;
}

/// The core's verdict on a name that is not one of the 24, in the words of
/// the function the user called (`caller`: 0 parse_euler_convention,
/// 1 from_euler, 2 to_euler).
euler_outcome parse_euler_convention(const std::string& seq, int caller) {
  const qk::result<qk::euler_convention> conv = qk::try_parse_euler_convention(seq);
  if (conv) {
    for (std::size_t i = 0; i < qk::all_euler_conventions.size(); ++i)
      if (qk::all_euler_conventions[i] == *conv) return {true, static_cast<int>(i), {}};
  }
  qk::error e = conv.error();
  if (caller == 1) e = qk::try_from_euler(std::array<double, 3>{0, 0, 0}, seq).error();
  if (caller == 2) e = qk::try_to_euler(Q::identity(), seq).error();
  return {false, -1, from_core(e, e.position)};
}

/// The weighted mean rotation of n quaternions packed w x y z as doubles
/// at heap address `quats` (weights: n doubles at `weights`, or 0), where the
/// JS layer staged them; the outcome comes back by value.
quat_outcome mean_of(std::uintptr_t quats, std::uintptr_t weights, std::size_t n) {
  static_assert(sizeof(Q) == 4 * sizeof(double), "packed doubles");
  const qk::result<Q> r =
      qk::try_mean(reinterpret_cast<const Q*>(quats), reinterpret_cast<const double*>(weights), n);
  return outcome(r, r ? 0 : r.error().position);
}

/// Bytes allocated by malloc and not yet freed (emmalloc's region headers
/// included): what a leak would make grow, unlike the memory's size, which
/// only ever grows.
double heap_bytes() {
  return static_cast<double>(emmalloc_dynamic_heap_size() - emmalloc_free_dynamic_memory());
}

}  // namespace

EMSCRIPTEN_BINDINGS(quatkit) {
  em::value_object<core_error>("CoreError")
      .field("code", &core_error::code)
      .field("message", &core_error::message)
      .field("position", &core_error::position);
  em::value_object<quat_outcome>("QuatOutcome")
      .field("ok", &quat_outcome::ok)
      .field("w", &quat_outcome::w)
      .field("x", &quat_outcome::x)
      .field("y", &quat_outcome::y)
      .field("z", &quat_outcome::z)
      .field("error", &quat_outcome::error);
  em::value_object<euler_outcome>("EulerOutcome")
      .field("ok", &euler_outcome::ok)
      .field("index", &euler_outcome::index)
      .field("error", &euler_outcome::error);

  // The JS names are the core's enumerator names, so the JS layer maps its
  // option strings straight onto them.
  em::enum_<qk::notation>("Notation")
      .value("sheet", qk::notation::sheet)
      .value("hamilton", qk::notation::hamilton)
      .value("array_wxyz", qk::notation::array_wxyz);
  em::enum_<qk::component_order>("ComponentOrder")
      .value("wxyz", qk::component_order::wxyz)
      .value("xyzw", qk::component_order::xyzw);

  em::function("formatQuat", &format_quat);
  em::function("parseQuat", &parse_quat);
  em::function("lastError", &last_error);
  em::function("eulerConventionNames", &euler_convention_names);
  em::function("parseEulerConvention", &parse_euler_convention);
  em::function("meanOf", &mean_of);
  em::function("heapBytes", &heap_bytes);
  em::function("buildName", &build_name);
}
