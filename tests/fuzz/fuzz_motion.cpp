// Fuzz target: motion over time on arbitrary data — keyframe tracks, squad
// through timed keys, the C² spline, glTF samplers, sampled angular velocity,
// Magnus steps and rotate_towards; float and double.  Invariants: each
// checked constructor accepts or gives one of its documented errors; for an
// accepted track every result at a finite time is a finite unit quaternion
// (finite rates), the batch form agrees with the single one, and the
// unchecked forms never give NaN for finite input.
#include <algorithm>
#include <vector>

#include "fuzz_bytes.hpp"

namespace {

using quatkit::errc;

template <class T> bool finite_unit(const quatkit::quaternion<T>& q) {
  return fuzz::unit(q, T(64) * std::numeric_limits<T>::epsilon());
}

template <class T> void check(fuzz::fuzz_reader& in) {
  using Q = quatkit::quaternion<T>;
  const std::size_t n = in.below(9);
  std::vector<T> times(n);
  std::vector<Q> keys(n);
  for (std::size_t i = 0; i < n; ++i) times[i] = in.number<T>(), keys[i] = in.quat<T>();
  // often sorted and unit, so that the interesting paths run
  const unsigned shape = in.byte();
  if (shape & 1) std::sort(times.begin(), times.end());
  if (shape & 2)
    for (Q& q : keys) q = quatkit::is_finite(quatkit::normalized(q)) ? quatkit::normalized(q) : Q::identity();
  std::vector<T> at(4);
  for (T& t : at) t = in.number<T>();
  for (T& t : at) t = std::isfinite(t) ? t : T(0);
  const auto out_of_range = in.byte() & 1 ? quatkit::out_of_range::extrapolate : quatkit::out_of_range::clamp;

  const auto made = quatkit::try_make_keyframe_track(times.data(), keys.data(), n);
  if (!made) {
    const errc c = made.error().code;
    FUZZ_CHECK(c == errc::empty_input || c == errc::invalid_argument || c == errc::non_finite || c == errc::zero_norm);
  } else {
    const quatkit::keyframe_track<T> track = *made;
    std::vector<Q> batch(at.size());
    FUZZ_CHECK(quatkit::try_keyframes_at(track, at.data(), at.size(), batch.data(), out_of_range).has_value());
    for (std::size_t j = 0; j < at.size(); ++j) {
      const Q single = quatkit::keyframe_at(track, at[j], out_of_range);
      FUZZ_CHECK(finite_unit(single));
      FUZZ_CHECK(finite_unit(batch[j]));
      FUZZ_CHECK(quatkit::approx_equal(single, batch[j], T(16) * std::numeric_limits<T>::epsilon()));
      FUZZ_CHECK(finite_unit(quatkit::squad_track_at(track, at[j], out_of_range)));
    }
    const T start = at[0], step = at[1];
    std::vector<Q> grid(5);
    const auto resampled = quatkit::try_resample_keyframes(track, start, step, grid.size(), grid.data(), out_of_range);
    if (resampled)
      for (const Q& q : grid) FUZZ_CHECK(finite_unit(q));
    else
      FUZZ_CHECK(resampled.error().code == errc::non_finite);

    std::vector<quatkit::vec3<T>> rates(n);
    const auto spline = quatkit::try_fit_rotation_spline(track, rates.data());
    if (spline) {
      for (const T t : at) {
        const auto m = quatkit::try_rotation_spline_at(*spline, t, out_of_range);
        if (m) FUZZ_CHECK(finite_unit(m->rotation) && quatkit::is_finite(m->angular_velocity) && quatkit::is_finite(m->angular_acceleration));
        else FUZZ_CHECK(m.error().code == errc::non_finite);
        const quatkit::rotation_motion<T> u = quatkit::rotation_spline_at(*spline, t, out_of_range);  // never NaN
        FUZZ_CHECK(finite_unit(u.rotation) && quatkit::is_finite(u.angular_velocity) && quatkit::is_finite(u.angular_acceleration));
      }
    } else {
      FUZZ_CHECK(spline.error().code == errc::non_finite || spline.error().code == errc::invalid_argument);
    }
    std::vector<quatkit::vec3<T>> w(n);
    const auto rates_along = quatkit::try_sampled_angular_velocities(track, quatkit::velocity_frame::world, w.data());
    if (rates_along)
      for (const auto& v : w) FUZZ_CHECK(quatkit::is_finite(v));
    else
      FUZZ_CHECK(rates_along.error().code == errc::non_finite);

    // the same times as a glTF accessor (x y z w values, tangents from the input)
    const auto mode = static_cast<quatkit::gltf_interpolation>(in.below(3));
    const std::size_t stride = quatkit::gltf_output_stride(mode);
    std::vector<T> output(stride * n);
    for (std::size_t k = 0; k < n; ++k) {
      const Q v = keys[k];
      const std::size_t value = mode == quatkit::gltf_interpolation::cubic_spline ? 4 : 0;
      output[stride * k + value] = v.x, output[stride * k + value + 1] = v.y, output[stride * k + value + 2] = v.z,
                          output[stride * k + value + 3] = v.w;
      if (value == 4)
        for (std::size_t c : {0u, 1u, 2u, 3u, 8u, 9u, 10u, 11u}) {
          const T x = in.number<T>();
          output[stride * k + c] = std::isfinite(x) ? x : T(0);
        }
    }
    const auto sampler = quatkit::try_make_gltf_rotation_sampler(times.data(), n, output.data(), output.size(), mode);
    if (sampler) {
      // STEP, and every mode at a key time, return the stored value as is: unit to the sampler's tolerance
      const T tol = quatkit::keyframe_unit_tolerance<T>() + T(64) * std::numeric_limits<T>::epsilon();
      for (const T t : at) {
        const auto q = quatkit::try_gltf_sample(*sampler, t);
        if (q) FUZZ_CHECK(fuzz::unit(*q, tol));
        else FUZZ_CHECK(q.error().code == errc::zero_norm || q.error().code == errc::non_finite);
        FUZZ_CHECK(fuzz::unit(quatkit::gltf_sample(*sampler, t), tol));
      }
    }
  }

  // rotate_towards and one Magnus step on finite inputs: finite and unit
  const Q a = in.quat<T>(), b = in.quat<T>();
  const T angle = in.number<T>();
  const auto r = quatkit::try_rotate_towards(a, b, angle);
  if (r) {
    FUZZ_CHECK(finite_unit(*r));
    FUZZ_CHECK(*r == quatkit::rotate_towards(a, b, angle));
  }
  const quatkit::vec3<T> w1 = in.vec<T>(), w2 = in.vec<T>();
  const T h = in.number<T>();
  if (quatkit::is_finite(a) && quatkit::is_finite(w1) && quatkit::is_finite(w2) && std::isfinite(h))
    FUZZ_CHECK(finite_unit(quatkit::magnus4_step(a, w1, w2, h, quatkit::velocity_frame::body)));
}

}  // namespace

FUZZ_DOUBLE_THEN_FLOAT(check)
