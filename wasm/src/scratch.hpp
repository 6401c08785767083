// What every raw export shares: the output area, the error state, and the
// stores that fill the one from a core result or the other from a core error.
//
// Calling convention (see wasm/js/bridge.js): operands arrive as wasm
// arguments (doubles; ints for enums, indices and pointers), results leave
// through `out`, a static area of doubles that JavaScript reads through one
// Float64Array.  Each export returns a status: 0 for success, otherwise
// 1 + the quatkit::errc value, with the core's code, message and position
// kept for lastError() (runtime.cpp).  Arrays (sets, batches) live in
// heap buffers the JavaScript layer allocates and passes by pointer.
//
// Thin by design: no math here or in the .cpp files, only loads, stores, one
// core call and, for the core's unchecked forms (which have no `try_`), a
// finiteness check of the result so that an overflow is reported instead of
// reaching JavaScript as a silent infinity or NaN.
#pragma once

#include <cstddef>

#include <quatkit/matrix.hpp>
#include <quatkit/quaternion.hpp>
#include <quatkit/result.hpp>
#include <quatkit/vec3.hpp>

namespace quatkit_wasm {

using Q = quatkit::quatd;
using V = quatkit::vec3d;
using M3 = quatkit::mat3d;
using M4 = quatkit::mat4d;

inline constexpr int out_size = 32;
alignas(16) inline double out[out_size];
inline quatkit::errc last_error_code = quatkit::errc::invalid_argument;
inline const char* last_error_message = "";
inline std::size_t last_error_position = 0;

/// Records the error; returns its status, 1 + errc.
inline int fail(const quatkit::error& e) noexcept {
  last_error_code = e.code;
  last_error_message = e.message;
  last_error_position = e.position;
  return 1 + static_cast<int>(e.code);
}

inline Q quat(double w, double x, double y, double z) noexcept { return Q::from_wxyz(w, x, y, z); }
inline V vec(double x, double y, double z) noexcept { return V{x, y, z}; }

// Parameter lists and their use: QUAT(a) declares aw, ax, ay, az and Q_(a)
// makes the quaternion of them; VEC(v) / V_(v) the same for vx, vy, vz.
#define QUAT(p) double p##w, double p##x, double p##y, double p##z
#define Q_(p) ::quatkit_wasm::quat(p##w, p##x, p##y, p##z)
#define VEC(p) double p##x, double p##y, double p##z
#define V_(p) ::quatkit_wasm::vec(p##x, p##y, p##z)

inline void store(const Q& q, int at = 0) noexcept {
  out[at] = q.w;
  out[at + 1] = q.x;
  out[at + 2] = q.y;
  out[at + 3] = q.z;
}
inline void store(const V& v, int at = 0) noexcept {
  out[at] = v.x;
  out[at + 1] = v.y;
  out[at + 2] = v.z;
}
inline void store(double x, int at = 0) noexcept { out[at] = x; }
template <class Mat> void store_matrix(const Mat& m) noexcept {
  for (std::size_t i = 0; i < m.m.size(); ++i) out[i] = m.m[i];
}
inline void store(const M3& m, int = 0) noexcept { store_matrix(m); }
inline void store(const M4& m, int = 0) noexcept { store_matrix(m); }

inline bool finite(const Q& q) noexcept { return quatkit::is_finite(q); }
inline bool finite(const V& v) noexcept { return quatkit::is_finite(v); }
inline bool finite(double x) noexcept { return x - x == 0; }
template <class Mat> bool finite_matrix(const Mat& m) noexcept {
  for (double x : m.m)
    if (!(x - x == 0)) return false;
  return true;
}
inline bool finite(const M3& m) noexcept { return finite_matrix(m); }
inline bool finite(const M4& m) noexcept { return finite_matrix(m); }

/// A checked core result: stored, or its error recorded.
template <class R> int store_result(const quatkit::result<R>& r) noexcept {
  if (!r) return fail(r.error());
  store(*r);
  return 0;
}

/// An unchecked core result (finite input): stored, or errc::non_finite when
/// it overflowed.  `overflow` names the function, as the core's messages do.
template <class R> int store_finite(const R& r, const char* overflow) noexcept {
  if (!finite(r)) return fail({quatkit::errc::non_finite, overflow, 0});
  store(r);
  return 0;
}

}  // namespace quatkit_wasm
