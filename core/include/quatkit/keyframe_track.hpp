// quatkit/keyframe_track.hpp — rotations keyed by time: a track of strictly
// increasing times t₀ < t₁ < … < t_{N−1} and key rotations q₀ … q_{N−1},
// evaluated at any time t by slerp within the segment that contains t
// (what scipy's `Slerp(times, rotations)` and three.js's
// `QuaternionKeyframeTrack` with linear interpolation do).
//
// A `keyframe_track` is a view: it points at the caller's arrays and copies
// nothing, so a glTF accessor, a typed array in the wasm heap or a
// std::vector can be sampled in place.  The arrays must outlive the view.
//
// Sampling is O(log N) per time (binary search for the segment) and
// O(N + M) for M sorted times (`keyframes_at`, which walks forward from the
// last segment by galloping search; unsorted times cost O(M log N)).  The
// batch forms compute each segment's slerp constants (normalized keys, the
// arc's half angle: libm's atan2 and square roots) once, when the walk enters
// the segment, and each sample from them with two short polynomials, over
// blocks of samples the compiler vectorizes: several times faster than a loop
// of `slerp`, within a few ulp of it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "algebra.hpp"
#include "detail/slerp_block.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "slerp.hpp"

namespace quatkit {

/// What a time-keyed curve does for a time outside [t₀, t_{N−1}].
enum class out_of_range {
  clamp,        ///< hold the first (last) key: the curve is constant outside (default)
  extrapolate,  ///< continue the first (last) segment's curve beyond its end
};

/// A view of a keyframe track: `count` strictly increasing finite `times`
/// (seconds, or any unit) and `count` unit key rotations `keys` (w, x, y, z),
/// keys[i] at times[i].  Built checked by `try_make_keyframe_track`; when
/// aggregate-initialized directly, its validity is the caller's precondition.
template <class T>
struct keyframe_track {
  const T* times = nullptr;
  const quaternion<T>* keys = nullptr;
  std::size_t count = 0;
};

/// The default tolerance on ‖key‖ − 1 of the checked constructors: √ε
/// (1.5e-8 in double, 3.5e-4 in float) — loose enough for keys rounded to
/// float (glTF) or to 8 decimals, tight enough that an unnormalized key is
/// caught rather than silently renormalized.
/// @code
/// std::cout << keyframe_unit_tolerance<double>() << ' ' << keyframe_unit_tolerance<float>() << '\n';
/// // → 1.49012e-08 0.000345267
/// @endcode
template <class T> T keyframe_unit_tolerance() noexcept { return std::sqrt(std::numeric_limits<T>::epsilon()); }

namespace detail {

/// Validates strictly increasing finite times (position = offending index).
template <class T> result<std::size_t> check_times(const char* const (&messages)[3], const T* times, std::size_t count) noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    if (!std::isfinite(times[i])) return error{errc::non_finite, messages[0], i};
    if (i > 0 && !(times[i - 1] < times[i]))
      return error{errc::invalid_argument, times[i - 1] == times[i] ? messages[1] : messages[2], i};
  }
  return count;
}

/// Validates finite, non-zero, unit (within `tolerance`) keys.
template <class T>
result<std::size_t> check_unit_keys(const char* const (&messages)[3], const quaternion<T>* keys, std::size_t count,
                                    T tolerance) noexcept {
  for (std::size_t i = 0; i < count; ++i) {
    if (!is_finite(keys[i])) return error{errc::non_finite, messages[0], i};
    if (slerp_is_zero(keys[i])) return error{errc::zero_norm, messages[1], i};
    if (!(std::fabs(norm(keys[i]) - T(1)) <= tolerance)) return error{errc::invalid_argument, messages[2], i};
  }
  return count;
}

/// The segment i ∈ [0, count − 2] with times[i] ≤ t < times[i+1] (clamped to
/// the first or last segment outside), found by binary search.  count ≥ 2.
template <class T> std::size_t keyframe_segment_search(const T* times, std::size_t count, T t) noexcept {
  const std::size_t above = static_cast<std::size_t>(std::upper_bound(times, times + count, t) - times);
  if (above == 0) return 0;
  return above - 1 > count - 2 ? count - 2 : above - 1;
}

/// The same segment, searched from a previous answer `hint`: galloping
/// forward (1, 2, 4, … segments) when t is at or after times[hint], so a
/// sorted sequence of M times costs O(N + M) in all; binary search below the
/// hint otherwise.
template <class T> std::size_t keyframe_segment_from(const T* times, std::size_t count, T t, std::size_t hint) noexcept {
  if (!(t >= times[hint])) return keyframe_segment_search(times, hint + 2 < count ? hint + 2 : count, t);
  if (t < times[hint + 1] || hint + 2 == count) return hint;  // still in the same segment (or past the last key)
  std::size_t lo = hint, step = 1;
  while (lo + step < count - 1 && times[lo + step] <= t) {
    lo += step;
    step *= 2;
  }
  const std::size_t hi = lo + step < count ? lo + step : count - 1;  // times[hi] > t, or hi is the last key
  const std::size_t above = static_cast<std::size_t>(std::upper_bound(times + lo, times + hi + 1, t) - times);
  return above - 1 > count - 2 ? count - 2 : above - 1;
}

/// The track at t on segment i (i from the searches above).
template <class T>
quaternion<T> keyframe_on_segment(const keyframe_track<T>& track, std::size_t i, T t, out_of_range outside, arc which) noexcept {
  const std::size_t last = track.count - 1;
  if (outside == out_of_range::clamp) {
    if (t <= track.times[0]) return normalized(track.keys[0]);
    if (t >= track.times[last]) return normalized(track.keys[last]);
  }
  const T u = (t - track.times[i]) / (track.times[i + 1] - track.times[i]);
  // Extrapolated so far that u overflows (a tiny end interval): no position on
  // the circle can be computed; the documented fallback is the nearer end key.
  if (!std::isfinite(u) && std::isfinite(t)) return normalized(track.keys[t < track.times[0] ? 0 : last]);
  return slerp(track.keys[i], track.keys[i + 1], u, which);
}

}  // namespace detail

/// A checked keyframe track over the caller's arrays (no copy).
/// Errors (error::position is the offending index): errc::empty_input for
/// count = 0 or a null array; errc::invalid_argument for a single key (a
/// track needs a segment), for times not strictly increasing (a duplicate or
/// a decrease), and for a key whose norm differs from 1 by more than
/// `unit_tolerance`; errc::non_finite for a NaN/infinite time or key
/// component; errc::zero_norm for a zero key.  O(N).
/// @code
/// const double times[2] = {0, 1};
/// const quatd keys[2] = {quatd::identity(), quatd{2, 0, 0, 0}};  // not unit
/// const auto r = try_make_keyframe_track(times, keys, 2);
/// std::cout << to_string(r.error().code) << " at " << r.error().position << '\n';
/// // → invalid_argument at 1
/// @endcode
template <class T>
result<keyframe_track<T>> try_make_keyframe_track(const T* times, const quaternion<T>* keys, std::size_t count,
                                                  T unit_tolerance = keyframe_unit_tolerance<T>()) noexcept {
  static constexpr const char* time_messages[3] = {
      "keyframe_track: a time in `times` is NaN or infinite",
      "keyframe_track: `times` has a duplicate (times must be strictly increasing)",
      "keyframe_track: `times` is not increasing (times must be strictly increasing)"};
  static constexpr const char* key_messages[3] = {
      "keyframe_track: a key in `keys` has a NaN or infinite component",
      "keyframe_track: a key in `keys` is the zero quaternion",
      "keyframe_track: a key in `keys` is not a unit quaternion (normalize the keys first)"};
  if (count == 0 || times == nullptr || keys == nullptr) return error{errc::empty_input, "keyframe_track: no keys"};
  if (count == 1) return error{errc::invalid_argument, "keyframe_track: one key has no segment (at least two are needed)"};
  const result<std::size_t> t = detail::check_times(time_messages, times, count);
  if (!t) return t.error();
  const result<std::size_t> k = detail::check_unit_keys(key_messages, keys, count, unit_tolerance);
  if (!k) return k.error();
  return keyframe_track<T>{times, keys, count};
}

/// The index i of the segment [times[i], times[i+1]) that contains t,
/// clamped to [0, count − 2] (the first segment before t₀, the last one from
/// t_{N−1} on).  O(log N).  Precondition: a valid track (count ≥ 2);
/// fallback: 0 for count < 2.
/// @code
/// const double times[3] = {0, 1, 3};
/// const quatd keys[3] = {quatd::identity(), quatd::identity(), quatd::identity()};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 3).value();
/// std::cout << keyframe_segment(track, 0.5) << ' ' << keyframe_segment(track, 2.0) << ' ' << keyframe_segment(track, 9.0) << '\n';
/// // → 0 1 1
/// @endcode
template <class T> std::size_t keyframe_segment(const keyframe_track<T>& track, T t) noexcept {
  return track.count < 2 ? 0 : detail::keyframe_segment_search(track.times, track.count, t);
}

/// The rotation of the track at time t:
///   slerp(keys[i], keys[i+1], (t − tᵢ)/(tᵢ₊₁ − tᵢ), which) on the segment i ∋ t,
/// on the shortest arc per segment by default (each segment turns by at most
/// 180°, whatever the keys' signs).  Passes through every key exactly: at
/// t = times[i] the result is normalized(keys[i]) bit for bit (the last key
/// too).  Outside [t₀, t_{N−1}]: `clamp` (default) holds the end key,
/// `extrapolate` continues the end segment's great circle at its speed.
/// The result is unit.  With shortest arcs the quaternion (not the rotation)
/// changes sign at a key whose neighbours have dot < 0; call
/// `make_sign_consistent` (squad.hpp) on the keys first for a continuous
/// quaternion curve.  O(log N).
/// Precondition: a valid track.  Fallbacks: count = 0 gives the identity,
/// count = 1 the key; an extrapolation so far that (t − tᵢ)/hᵢ overflows
/// gives the nearer end key.  A NaN t propagates; `try_keyframe_at` reports it.
/// @code
/// // glTF LINEAR: slerp within the segment that holds t
/// const double times[2] = {0, 2};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0))};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 2).value();
/// std::cout << degrees_from_radians(angle(keyframe_at(track, 0.5))) << ' ' << degrees_from_radians(angle(keyframe_at(track, 5.0))) << '\n';
/// // → 22.5 90
/// @endcode
template <class T>
quaternion<T> keyframe_at(const keyframe_track<T>& track, T t, out_of_range outside = out_of_range::clamp,
                          arc which = arc::shortest) noexcept {
  if (track.count == 0) return quaternion<T>::identity();
  if (track.count == 1) return normalized(track.keys[0]);
  return detail::keyframe_on_segment(track, detail::keyframe_segment_search(track.times, track.count, t), t, outside, which);
}

/// keyframe_at, checked: errc::invalid_argument for a track of fewer than
/// two keys, errc::non_finite for a NaN/infinite t.  (The track's arrays were
/// checked by `try_make_keyframe_track`.)
/// @code
/// const double times[2] = {0, 2};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0)};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 2).value();
/// std::cout << to_string(try_keyframe_at(track, 0.0 / 0.0).error().code) << '\n';
/// // → non_finite
/// @endcode
template <class T>
result<quaternion<T>> try_keyframe_at(const keyframe_track<T>& track, T t, out_of_range outside = out_of_range::clamp,
                                      arc which = arc::shortest) noexcept {
  if (track.count < 2 || track.times == nullptr || track.keys == nullptr)
    return error{errc::invalid_argument, "keyframe_at: the track has fewer than two keys"};
  if (!std::isfinite(t)) return error{errc::non_finite, "keyframe_at: `t` is NaN or infinite"};
  return keyframe_at(track, t, outside, which);
}

namespace detail {

/// What every sample strictly inside one segment shares, on the shortest arc:
/// the slerp of slerp.hpp written about the segment's midpoint,
///   q(u) = cos φ · m + (2u − 1)·(h/‖d‖)·(sin φ/φ) · d,   φ = (2u − 1)·h,
/// with â, b̂ the normalized keys (b̂ the shortest arc's sign), m = (â+b̂)/‖â+b̂‖,
/// d = b̂ − â and h = atan2(‖d‖, ‖â+b̂‖) ∈ [0, π/4] (half the 4-D angle):
/// the square roots and the atan2 are computed once per segment (libm, as
/// slerp does), so a sample costs two short polynomials (detail/slerp_block.hpp's
/// cos and sinc for |φ| ≤ π/4) and one Newton renormalization.  `fast` is
/// false where slerp_blocks would also leave the pair to the scalar slerp
/// (a key whose squared norm is zero, subnormal, huge or not finite).
template <class T> struct keyframe_segment_slerp {
  T m[4], d[4];  // w x y z
  T h, h_over_nd;
  bool fast;
};

template <class T> keyframe_segment_slerp<T> make_keyframe_segment_slerp(const quaternion<T>& ka, const quaternion<T>& kb) noexcept {
  keyframe_segment_slerp<T> c{};
  constexpr T tiny = std::numeric_limits<T>::min(), huge = std::numeric_limits<T>::max();
  const T sa = squared_norm(ka), sb = squared_norm(kb);
  c.fast = sa >= tiny && sa <= huge && sb >= tiny && sb <= huge;
  if (!c.fast) return c;
  const quaternion<T> a = normalized(ka);
  const quaternion<T> b = slerp_choose_arc(a, normalized(kb), arc::shortest);
  const quaternion<T> sum = a + b, diff = b - a;
  const T ns = norm(sum), nd = norm(diff);  // ns ≥ √2 on the shortest arc
  c.h = std::atan2(nd, ns);
  // atan(r)/r → 1 as r = ‖d‖/‖s‖ → 0: below √ε it is 1 to rounding, so no 0/0
  c.h_over_nd = c.h < std::sqrt(std::numeric_limits<T>::epsilon()) ? T(1) / ns : c.h / nd;
  const T k = T(1) / ns;
  const T mw = sum.w * k, mx = sum.x * k, my = sum.y * k, mz = sum.z * k;
  c.m[0] = mw, c.m[1] = mx, c.m[2] = my, c.m[3] = mz;
  c.d[0] = diff.w, c.d[1] = diff.x, c.d[2] = diff.y, c.d[3] = diff.z;
  return c;
}

/// A block of samples in structure-of-arrays form (members of one object, so
/// the compiler sees that they do not overlap and vectorizes the loops), in
/// runs of consecutive samples on one segment: run r is samples
/// [start[r], start[r + 1]) on the segment whose constants are segment[r].
template <class T> struct keyframe_slerp_block {
  static constexpr std::size_t size = 128;
  T tau[size];
  T ow[size], ox[size], oy[size], oz[size];
  std::size_t index[size];
  std::size_t start[size + 1];
  keyframe_segment_slerp<T> segment[size];
};

/// The samples of one run from its segment's constants: polynomials only.
template <class T>
void keyframe_slerp_run(keyframe_slerp_block<T>& s, const keyframe_segment_slerp<T>& c, std::size_t begin, std::size_t end) noexcept {
  const slerp_block_four<T> m{c.m[0], c.m[1], c.m[2], c.m[3]}, d{c.d[0], c.d[1], c.d[2], c.d[3]};
  const T h = c.h, hd = c.h_over_nd;
  for (std::size_t k = begin; k < end; ++k) {
    const T tau = s.tau[k];
    const T phi = tau * h;
    const T phi2 = phi * phi;
    const T km = slerp_block_cos(phi2);
    const T kd = tau * hd * slerp_block_sinc(phi2);  // sin φ/‖d‖
    const slerp_block_four<T> q = slerp_block_combine(km, m, kd, d);
    s.ow[k] = q.w;
    s.ox[k] = q.x;
    s.oy[k] = q.y;
    s.oz[k] = q.z;
  }
}

/// store(j, the track at time_of(j)), j < m: segments by galloping search from
/// the previous one; the samples strictly inside a segment on the shortest arc
/// in blocks from the segment's constants (keyframe_segment_slerp, computed
/// once each time the walk enters a segment); everything else (keys, clamped
/// or extrapolated times, NaN, other arcs, unusable keys) by keyframe_on_segment.
/// count ≥ 2.
template <class T, class TimeOf, class Store>
void keyframes_blocked(const keyframe_track<T>& track, TimeOf time_of, std::size_t m, Store store, out_of_range outside,
                       arc which) noexcept {
  if constexpr (!slerp_block_supported<T>) {
    std::size_t segment = 0;
    for (std::size_t j = 0; j < m; ++j) {
      const T t = time_of(j);
      if (std::isnan(t)) {
        store(j, keyframe_at(track, t, outside, which));
        continue;
      }
      segment = keyframe_segment_from(track.times, track.count, t, segment);
      store(j, keyframe_on_segment(track, segment, t, outside, which));
    }
  } else {
    constexpr std::size_t B = keyframe_slerp_block<T>::size;
    keyframe_slerp_block<T> s;
    std::size_t segment = 0, cached = track.count;  // no segment's constants yet
    keyframe_segment_slerp<T> c{};
    for (std::size_t base = 0; base < m; base += B) {
      const std::size_t n = m - base < B ? m - base : B;
      std::size_t fast = 0, runs = 0, run_segment = track.count;
      for (std::size_t j = 0; j < n; ++j) {
        const T t = time_of(base + j);
        if (std::isnan(t)) {  // propagates, and leaves the search position alone
          store(base + j, keyframe_at(track, t, outside, which));
          continue;
        }
        segment = keyframe_segment_from(track.times, track.count, t, segment);
        const T ui = (t - track.times[segment]) / (track.times[segment + 1] - track.times[segment]);
        if (which == arc::shortest && ui > 0 && ui < 1 && segment != cached) {
          c = make_keyframe_segment_slerp(track.keys[segment], track.keys[segment + 1]);
          cached = segment;
        }
        if (!(which == arc::shortest && ui > 0 && ui < 1 && c.fast)) {
          store(base + j, keyframe_on_segment(track, segment, t, outside, which));
          continue;
        }
        if (segment != run_segment) {  // a new run
          s.start[runs] = fast;
          s.segment[runs++] = c;
          run_segment = segment;
        }
        s.tau[fast] = 2 * ui - 1;
        s.index[fast++] = base + j;
      }
      s.start[runs] = fast;
      for (std::size_t r = 0; r < runs; ++r) keyframe_slerp_run(s, s.segment[r], s.start[r], s.start[r + 1]);
      for (std::size_t k = 0; k < fast; ++k) store(s.index[k], quaternion<T>::from_wxyz(s.ow[k], s.ox[k], s.oy[k], s.oz[k]));
    }
  }
}

}  // namespace detail

/// out[j] ≈ keyframe_at(track, times[j], outside, which) for j < m.  Bit for
/// bit at the keys, outside [t₀, t_{N−1}] and for arcs other than shortest;
/// strictly inside a segment on the shortest arc, slerp's formula from the
/// segment's constants with polynomial cos and sinc (detail::
/// keyframe_segment_slerp): within 8 ulp of keyframe_at, unit to ~1 ulp.
/// O(N + M) when `times` is sorted (non-decreasing), O(M log N) in general.
/// `out` may not alias the track's arrays.  Same fallbacks as keyframe_at.
/// @code
/// const double times[2] = {0, 2};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0)};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 2).value();
/// const double at[3] = {0, 1, 2};
/// quatd out[3];
/// keyframes_at(track, at, 3, out);
/// for (const quatd& q : out) std::cout << angle(q) << ' ';
/// std::cout << '\n';
/// // → 0 0.5 1
/// @endcode
template <class T>
void keyframes_at(const keyframe_track<T>& track, const T* times, std::size_t m, quaternion<T>* out,
                  out_of_range outside = out_of_range::clamp, arc which = arc::shortest) noexcept {
  if (track.count < 2) {
    for (std::size_t j = 0; j < m; ++j) out[j] = keyframe_at(track, times[j], outside, which);
    return;
  }
  detail::keyframes_blocked(track, [times](std::size_t j) noexcept { return times[j]; }, m,
                            [out](std::size_t j, const quaternion<T>& q) noexcept { out[j] = q; }, outside, which);
}

/// keyframes_at, checked: errc::invalid_argument for a track of fewer than
/// two keys, errc::non_finite for a NaN/infinite time (error::position is
/// its index; nothing is written then).  Returns m.
/// @code
/// const double times[2] = {0, 2};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0)};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 2).value();
/// const double at[2] = {0.5, 1.5};
/// quatd out[2];
/// std::cout << try_keyframes_at(track, at, 2, out).value() << ' ' << angle(out[1]) << '\n';
/// // → 2 0.75
/// @endcode
template <class T>
result<std::size_t> try_keyframes_at(const keyframe_track<T>& track, const T* times, std::size_t m, quaternion<T>* out,
                                     out_of_range outside = out_of_range::clamp, arc which = arc::shortest) noexcept {
  if (track.count < 2 || track.times == nullptr || track.keys == nullptr)
    return error{errc::invalid_argument, "keyframes_at: the track has fewer than two keys"};
  if (m > 0 && (times == nullptr || out == nullptr)) return error{errc::invalid_argument, "keyframes_at: `times` or `out` is null"};
  for (std::size_t j = 0; j < m; ++j)
    if (!std::isfinite(times[j])) return error{errc::non_finite, "keyframes_at: a time in `times` is NaN or infinite", j};
  keyframes_at(track, times, m, out, outside, which);
  return m;
}

/// Resamples the track at a uniform rate: out[k] ≈ keyframe_at(track,
/// start + k·step) for k < m (each time computed as start + k·step, not
/// accumulated, so there is no drift), exactly as `keyframes_at` samples
/// those times.  O(N + M) for step ≥ 0.  Same fallbacks as keyframe_at; NaN
/// propagates.
/// @code
/// // bake a two-key track at 4 frames per unit of time
/// const double times[2] = {0, 1};
/// const quatd keys[2] = {quatd::identity(), from_axis_angle(vec3d{0, 0, 1}, 1.0)};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 2).value();
/// quatd out[5];
/// resample_keyframes(track, 0.0, 0.25, 5, out);
/// for (const quatd& q : out) std::cout << angle(q) << ' ';
/// std::cout << '\n';
/// // → 0 0.25 0.5 0.75 1
/// @endcode
template <class T>
void resample_keyframes(const keyframe_track<T>& track, T start, T step, std::size_t m, quaternion<T>* out,
                        out_of_range outside = out_of_range::clamp, arc which = arc::shortest) noexcept {
  const auto time_of = [start, step](std::size_t k) noexcept { return start + static_cast<T>(k) * step; };
  if (track.count < 2) {
    for (std::size_t k = 0; k < m; ++k) out[k] = keyframe_at(track, time_of(k), outside, which);
    return;
  }
  detail::keyframes_blocked(track, time_of, m, [out](std::size_t j, const quaternion<T>& q) noexcept { out[j] = q; }, outside, which);
}

/// resample_keyframes, checked: errc::invalid_argument for a track of fewer
/// than two keys or a null `out` (m > 0); errc::non_finite for a NaN/infinite
/// start or step, or when start + (m − 1)·step overflows.  Returns m.
/// @code
/// const double times[2] = {0, 1};
/// const quatd keys[2] = {quatd::identity(), quatd::identity()};
/// const keyframe_track<double> track = try_make_keyframe_track(times, keys, 2).value();
/// quatd out[2];
/// std::cout << to_string(try_resample_keyframes(track, 0.0, 1.0 / 0.0, 2, out).error().code) << '\n';
/// // → non_finite
/// @endcode
template <class T>
result<std::size_t> try_resample_keyframes(const keyframe_track<T>& track, T start, T step, std::size_t m,
                                           quaternion<T>* out, out_of_range outside = out_of_range::clamp,
                                           arc which = arc::shortest) noexcept {
  if (track.count < 2 || track.times == nullptr || track.keys == nullptr)
    return error{errc::invalid_argument, "resample_keyframes: the track has fewer than two keys"};
  if (m > 0 && out == nullptr) return error{errc::invalid_argument, "resample_keyframes: `out` is null"};
  if (!std::isfinite(start)) return error{errc::non_finite, "resample_keyframes: `start` is NaN or infinite"};
  if (!std::isfinite(step)) return error{errc::non_finite, "resample_keyframes: `step` is NaN or infinite"};
  if (m > 0 && !std::isfinite(start + static_cast<T>(m - 1) * step))
    return error{errc::non_finite, "resample_keyframes: the last time start + (m - 1) * step overflows"};
  resample_keyframes(track, start, step, m, out, outside, which);
  return m;
}

}  // namespace quatkit
