// Raw exports: motion over time — squad through timed keys (squad_track.hpp), the C² rotation spline
// (rotation_spline.hpp), glTF rotation samplers (gltf_sampler.hpp), angular
// velocity along samples and Magnus steps (trajectory.hpp), rotate_towards.
//
// Arrays arrive as heap pointers (_f32 and _f64 exports of the glTF sampler
// and the angular velocities; squad and the spline are double only: the
// JavaScript layer widens float data for them and says so with
// `float_data` = 1, so that keys are then unit to float's tolerance),
// quaternions in `order` (0 = w x y z, 1 = x y z w).  The core's tracks read
// w x y z quaternions, so the keys are copied into that layout here (no math:
// a permutation); glTF accessors are read in place, as glTF stores them.
// Enums: outside 0 clamp / 1 extrapolate; path 0 shortest / 1 longest /
// 2 as given (quatkit::arc); method 0 slerp / 1 squad; frame 0 body / 1 world;
// interpolation 0 STEP / 1 LINEAR / 2 CUBICSPLINE.  Sampling tracks by slerp is
// in motion_sample.cpp, built for speed; this file is built for size.
#include <emscripten/emscripten.h>

#include <cstddef>
#include <vector>

#include <quatkit/gltf_sampler.hpp>
#include <quatkit/keyframe_track.hpp>
#include <quatkit/rotate_towards.hpp>
#include <quatkit/rotation_spline.hpp>
#include <quatkit/squad_track.hpp>
#include <quatkit/trajectory.hpp>

#include "motion_inputs.hpp"
#include "scratch.hpp"

using namespace quatkit_wasm;
using namespace quatkit_wasm::motion;
namespace qk = quatkit;

namespace {

template <class T>
int track_squad(const T* times, const T* keys, std::size_t n, int order, const T* at, std::size_t m, T* out, int outside,
                int float_data) {
  const track_input<T> in(times, keys, n, order, float_data);
  if (!in.track) return fail(in.track.error());
  if (const int s = check_times(at, m, "squad_track_at: a time in `at` is NaN or infinite")) return s;
  for (std::size_t j = 0; j < m; ++j) save(qk::squad_track_at(*in.track, at[j], outside_of(outside)), out + 4 * j, order);
  return 0;
}

template <class T>
int track_spline(const T* times, const T* keys, std::size_t n, int order, const T* at, std::size_t m, T* rotations, T* velocities,
                 T* accelerations, int outside, int float_data) {
  const track_input<T> in(times, keys, n, order, float_data);
  if (!in.track) return fail(in.track.error());
  if (const int s = check_times(at, m, "rotation_spline_at: a time in `at` is NaN or infinite")) return s;
  std::vector<qk::vec3<T>> rates(n);
  const auto spline = qk::try_fit_rotation_spline(*in.track, rates.data());
  if (!spline) return fail(spline.error());
  for (std::size_t j = 0; j < m; ++j) {
    const auto checked = qk::try_rotation_spline_at(*spline, at[j], outside_of(outside));
    if (!checked) return fail({checked.error().code, "rotation_spline_at: the extrapolated motion overflows at a time in `at`", j});
    const qk::rotation_motion<T>& s = *checked;
    save(s.rotation, rotations + 4 * j, order);
    const T v[6] = {s.angular_velocity.x, s.angular_velocity.y, s.angular_velocity.z,
                    s.angular_acceleration.x, s.angular_acceleration.y, s.angular_acceleration.z};
    for (int k = 0; k < 3; ++k) velocities[3 * j + static_cast<std::size_t>(k)] = v[k], accelerations[3 * j + static_cast<std::size_t>(k)] = v[3 + k];
  }
  return 0;
}

template <class T>
int track_angular_velocities(const T* times, const T* keys, std::size_t n, int order, int frame, T* out, int float_data) {
  const track_input<T> in(times, keys, n, order, float_data);
  if (!in.track) return fail(in.track.error());
  std::vector<qk::vec3<T>> w(n);
  const auto r = qk::try_sampled_angular_velocities(*in.track, frame_of(frame), w.data());
  if (!r) return fail(r.error());
  for (std::size_t i = 0; i < n; ++i) out[3 * i] = w[i].x, out[3 * i + 1] = w[i].y, out[3 * i + 2] = w[i].z;
  return 0;
}

template <class T>
int gltf_sample(const T* input, std::size_t n, const T* output, std::size_t output_count, int mode, const T* at, std::size_t m,
                T* out, int order, int float_data) {
  const qk::gltf_interpolation modes[3] = {qk::gltf_interpolation::step, qk::gltf_interpolation::linear,
                                           qk::gltf_interpolation::cubic_spline};
  const auto sampler = qk::try_make_gltf_rotation_sampler(input, n, output, output_count, modes[mode >= 0 && mode < 3 ? mode : 1],
                                                           unit_tolerance<T>(float_data));
  if (!sampler) return fail(sampler.error());
  for (std::size_t j = 0; j < m; ++j) {
    const auto q = qk::try_gltf_sample(*sampler, at[j]);
    if (!q) return fail({q.error().code, q.error().message, j});
    save(*q, out + 4 * j, order);
  }
  return 0;
}

}  // namespace

// Float and double: the glTF sampler (accessors are float: read in place,
// no copy in JavaScript) and the angular velocities along samples (IMU data).
#define QUATKIT_MOTION_FLOAT_OPS(T, suffix)                                                                                    \
  EMSCRIPTEN_KEEPALIVE int qk_track_angular_velocities_##suffix(const T* times, const T* keys, std::size_t n, int order,        \
                                                                int frame, T* out, int float_data) {                           \
    return track_angular_velocities(times, keys, n, order, frame, out, float_data);                                            \
  }                                                                                                                            \
  EMSCRIPTEN_KEEPALIVE int qk_gltf_sample_##suffix(const T* input, std::size_t n, const T* output, std::size_t output_count,    \
                                                   int mode, const T* at, std::size_t m, T* out, int order, int float_data) {  \
    return gltf_sample(input, n, output, output_count, mode, at, m, out, order, float_data);                                   \
  }
// Double only: squad and the C² spline (their float instantiations cost
// 2.4 KB gzipped each; JavaScript widens float data for them and rounds the
// results: computed in double, they are the double results of the widened data).
#define QUATKIT_MOTION_OPS(T, suffix)                                                                                          \
  EMSCRIPTEN_KEEPALIVE int qk_track_squad_##suffix(const T* times, const T* keys, std::size_t n, int order, const T* at,        \
                                                   std::size_t m, T* out, int outside, int float_data) {                       \
    return track_squad(times, keys, n, order, at, m, out, outside, float_data);                                                \
  }                                                                                                                            \
  EMSCRIPTEN_KEEPALIVE int qk_track_spline_##suffix(const T* times, const T* keys, std::size_t n, int order, const T* at,       \
                                                    std::size_t m, T* rotations, T* velocities, T* accelerations,              \
                                                    int outside, int float_data) {                                             \
    return track_spline(times, keys, n, order, at, m, rotations, velocities, accelerations, outside, float_data);              \
  }

extern "C" {

QUATKIT_MOTION_FLOAT_OPS(float, f32)
QUATKIT_MOTION_FLOAT_OPS(double, f64)
QUATKIT_MOTION_OPS(double, f64)

EMSCRIPTEN_KEEPALIVE int qk_rotate_towards(QUAT(from), QUAT(to), double max_angle) {
  return store_result(qk::try_rotate_towards(Q_(from), Q_(to), max_angle));
}
/// One fourth-order Magnus step (JavaScript evaluates ω at the nodes).
EMSCRIPTEN_KEEPALIVE int qk_magnus4_step(QUAT(q), VEC(w1), VEC(w2), double h, int frame) {
  if (!qk::is_finite(Q_(q))) return fail({qk::errc::non_finite, "integrate_angular_velocity: `q0` has a NaN or infinite component", 0});
  if (qk::detail::slerp_is_zero(Q_(q))) return fail({qk::errc::zero_norm, "integrate_angular_velocity: `q0` is the zero quaternion", 0});
  return store_finite(qk::magnus4_step(Q_(q), V_(w1), V_(w2), h, frame_of(frame)), "integrate_angular_velocity: the step overflows");
}
/// The two Gauss nodes c₁, c₂ of a Magnus step, in out[0], out[1].
EMSCRIPTEN_KEEPALIVE int qk_magnus4_nodes() {
  store(qk::magnus4_node<double>(0), 0);
  store(qk::magnus4_node<double>(1), 1);
  return 0;
}

}  // extern "C"
