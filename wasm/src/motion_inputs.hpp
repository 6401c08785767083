// What the motion exports share (motion.cpp, motion_sample.cpp): loading and
// storing quaternions in either order, the checked track over the caller's
// keys (copied into the core's w x y z layout), and the enum values.
#pragma once

#include <cstddef>
#include <vector>

#include <quatkit/keyframe_track.hpp>
#include <quatkit/integrate.hpp>

#include "scratch.hpp"

namespace quatkit_wasm::motion {

namespace qk = quatkit;


template <class T> qk::quaternion<T> load(const T* q, int order) noexcept {
  return order == 1 ? qk::quaternion<T>::from_xyzw(q[0], q[1], q[2], q[3]) : qk::quaternion<T>::from_wxyz(q[0], q[1], q[2], q[3]);
}
template <class T> void save(const qk::quaternion<T>& q, T* out, int order) noexcept {
  const auto a = order == 1 ? q.to_xyzw() : q.to_wxyz();
  for (int i = 0; i < 4; ++i) out[i] = a[static_cast<std::size_t>(i)];
}

/// The unit tolerance for keys that were float data (widened to double by
/// the JavaScript layer when `float_data` is 1): float's, not double's.
template <class T> T unit_tolerance(int float_data) noexcept {
  return float_data == 1 ? static_cast<T>(qk::keyframe_unit_tolerance<float>()) : qk::keyframe_unit_tolerance<T>();
}

/// The keys in the core's layout, and the checked track over them.
template <class T> struct track_input {
  std::vector<qk::quaternion<T>> keys;
  qk::result<qk::keyframe_track<T>> track = qk::error{qk::errc::empty_input, "keyframe_track: no keys"};
  track_input(const T* times, const T* keys_in, std::size_t n, int order, int float_data = 0) : keys(n) {
    for (std::size_t i = 0; i < n; ++i) keys[i] = load(keys_in + 4 * i, order);
    track = qk::try_make_keyframe_track(times, keys.data(), n, unit_tolerance<T>(float_data));
  }
};

inline qk::out_of_range outside_of(int v) noexcept { return v == 1 ? qk::out_of_range::extrapolate : qk::out_of_range::clamp; }
inline qk::arc arc_of(int v) noexcept { return v == 1 ? qk::arc::longest : v == 2 ? qk::arc::as_given : qk::arc::shortest; }
inline qk::velocity_frame frame_of(int v) noexcept { return v == 1 ? qk::velocity_frame::world : qk::velocity_frame::body; }

template <class T> int check_times(const T* at, std::size_t m, const char* message) noexcept {
  for (std::size_t j = 0; j < m; ++j)
    if (!(at[j] - at[j] == 0)) return fail({qk::errc::non_finite, message, j});
  return 0;
}

}  // namespace quatkit_wasm::motion
