// Time-keyed slerp tracks (keyframe_track.hpp), float and double: the checked
// constructor's errors, exact keys, agreement with a long-double slerp written
// from the sheet's formula, the batch and resampling forms against the single
// form, the behaviour outside [t₀, t_N], and scipy 1.10's Slerp
// (tests/core/reference/motion_scipy.txt).
#include <quatkit/keyframe_track.hpp>

#include <quatkit/rotation_vector.hpp>
#include <quatkit/squad.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "catch.hpp"
#include "closeness.hpp"
#include "motion_reference.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::ld;
using quatkit_test::LD;
using quatkit_test::sign_free_distance;
using quatkit_test::type_name;

namespace {

template <class T> struct random_track {
  std::vector<T> times;
  std::vector<quaternion<T>> keys;
};

// Strictly increasing times with gaps in [0.1, 2], keys a random walk
// (steps up to `spread` rad) with random signs.
template <class T> random_track<T> make_random_track(quatkit_test::rng& g, std::size_t n, double spread = 1.5) {
  random_track<T> r;
  double t = g.uniform(-2, 2);
  quaternion<T> q = g.unit_quaternion<T>();
  for (std::size_t i = 0; i < n; ++i) {
    r.times.push_back(static_cast<T>(t));
    r.keys.push_back(g.uniform() < 0.5 ? -q : q);
    t += g.uniform(0.1, 2.0);
    q = normalized(q * from_rotation_vector(static_cast<T>(spread / std::sqrt(3.0)) * g.vector<T>(1.0)));
  }
  return r;
}

// Slerp from a to ±b (the sign giving dot ≥ 0) at u, in long double, from the
// sheet's formula with the angle by atan2 (exact for any u, extrapolation too).
template <class T> quaternion<LD> slerp_ld(const quaternion<T>& a, const quaternion<T>& b, LD u) {
  const quaternion<LD> x = quatkit_test::unit_ld(ld(a));
  quaternion<LD> y = quatkit_test::unit_ld(ld(b));
  if (dot(x, y) < 0) y = -y;
  const LD th = 2 * std::atan2(quatkit_test::norm_ld(x - y), quatkit_test::norm_ld(x + y));
  if (th == 0) return x;
  return (std::sin((1 - u) * th) / std::sin(th)) * x + (std::sin(u * th) / std::sin(th)) * y;
}

}  // namespace

TEMPLATE_TEST_CASE("keyframe track: the checked constructor names each bad input", "[keyframe_track]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T times[3] = {0, 1, 2};
  const Q keys[3] = {Q::identity(), from_rotation_vector(vec3<T>{0, 0, 1}), from_rotation_vector(vec3<T>{1, 0, 0})};
  CHECK(try_make_keyframe_track(times, keys, 3).has_value());
  CHECK(try_make_keyframe_track<T>(nullptr, keys, 3).error().code == errc::empty_input);
  CHECK(try_make_keyframe_track(times, keys, 0).error().code == errc::empty_input);
  CHECK(try_make_keyframe_track(times, keys, 1).error().code == errc::invalid_argument);

  const T duplicate[3] = {0, 1, 1}, decreasing[3] = {0, 2, 1}, nan_time[3] = {0, std::numeric_limits<T>::quiet_NaN(), 2};
  const auto dup = try_make_keyframe_track(duplicate, keys, 3);
  CHECK(dup.error().code == errc::invalid_argument);
  CHECK(dup.error().position == 2);
  CHECK(std::string(dup.error().message).find("duplicate") != std::string::npos);
  const auto dec = try_make_keyframe_track(decreasing, keys, 3);
  CHECK(dec.error().code == errc::invalid_argument);
  CHECK(std::string(dec.error().message).find("not increasing") != std::string::npos);
  const auto nan = try_make_keyframe_track(nan_time, keys, 3);
  CHECK(nan.error().code == errc::non_finite);
  CHECK(nan.error().position == 1);

  Q bad[3] = {keys[0], keys[1], keys[2]};
  bad[1] = Q::from_wxyz(std::numeric_limits<T>::infinity(), 0, 0, 0);
  CHECK(try_make_keyframe_track(times, bad, 3).error().code == errc::non_finite);
  bad[1] = Q::zero();
  CHECK(try_make_keyframe_track(times, bad, 3).error().code == errc::zero_norm);
  bad[1] = Q::from_wxyz(1, 0, 0, T(0.1));  // norm 1.005: not unit at the default tolerance
  const auto non_unit = try_make_keyframe_track(times, bad, 3);
  CHECK(non_unit.error().code == errc::invalid_argument);
  CHECK(non_unit.error().position == 1);
  CHECK(try_make_keyframe_track(times, bad, 3, T(1e-2)).has_value());  // the tolerance is the caller's

  const keyframe_track<T> track = *try_make_keyframe_track(times, keys, 3);
  CHECK(try_keyframe_at(track, std::numeric_limits<T>::quiet_NaN()).error().code == errc::non_finite);
  CHECK(try_keyframe_at(track, std::numeric_limits<T>::infinity()).error().code == errc::non_finite);
  CHECK(try_keyframe_at(keyframe_track<T>{times, keys, 1}, T(0)).error().code == errc::invalid_argument);
  const T queries[2] = {T(0.5), std::numeric_limits<T>::quiet_NaN()};
  Q out[2];
  const auto batch = try_keyframes_at(track, queries, 2, out);
  CHECK(batch.error().code == errc::non_finite);
  CHECK(batch.error().position == 1);
  CHECK(try_resample_keyframes(track, T(0), std::numeric_limits<T>::max(), 3, out).error().code == errc::non_finite);
}

TEMPLATE_TEST_CASE("keyframe track: passes through every key exactly, and is slerp within each segment", "[keyframe_track]", float,
                   double) {
  using T = TestType;
  quatkit_test::rng g(1207);
  LD worst = 0;
  for (int c = 0; c < 300; ++c) {
    const random_track<T> r = make_random_track<T>(g, 2 + static_cast<std::size_t>(c % 9));
    const keyframe_track<T> track = *try_make_keyframe_track(r.times.data(), r.keys.data(), r.times.size());
    for (std::size_t i = 0; i < r.times.size(); ++i) CHECK(keyframe_at(track, r.times[i]) == normalized(r.keys[i]));
    for (int k = 0; k < 20; ++k) {
      const std::size_t i = static_cast<std::size_t>(g.uniform(0, static_cast<double>(r.times.size() - 1)));
      const T t = r.times[i] + static_cast<T>(g.uniform()) * (r.times[i + 1] - r.times[i]);
      if (!(t < r.times[i + 1])) continue;  // rounded onto the next key
      CHECK(keyframe_segment(track, t) == i);
      const LD u = (static_cast<LD>(t) - r.times[i]) / (static_cast<LD>(r.times[i + 1]) - r.times[i]);
      quatkit_test::keep_worst(worst, sign_free_distance(keyframe_at(track, t), slerp_ld(r.keys[i], r.keys[i + 1], u)));
    }
  }
  std::printf("accuracy keyframe_track in-segment slerp vs long double %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
  // the division (t − tᵢ)/hᵢ rounds u by ~1 ulp of T; slerp is a few ulp
  CHECK(worst <= eps<T>(16));
}

TEMPLATE_TEST_CASE("keyframe track: clamps outside by default and extrapolates the end segments on request", "[keyframe_track]",
                   float, double) {
  using T = TestType;
  quatkit_test::rng g(99);
  for (int c = 0; c < 100; ++c) {
    const random_track<T> r = make_random_track<T>(g, 2 + static_cast<std::size_t>(c % 5));
    const std::size_t n = r.times.size();
    const keyframe_track<T> track{r.times.data(), r.keys.data(), n};
    const T before = r.times[0] - static_cast<T>(g.uniform(0.01, 3)), after = r.times[n - 1] + static_cast<T>(g.uniform(0.01, 3));
    CHECK(keyframe_at(track, before) == normalized(r.keys[0]));
    CHECK(keyframe_at(track, after) == normalized(r.keys[n - 1]));
    const LD u0 = (static_cast<LD>(before) - r.times[0]) / (static_cast<LD>(r.times[1]) - r.times[0]);
    const LD u1 = (static_cast<LD>(after) - r.times[n - 2]) / (static_cast<LD>(r.times[n - 1]) - r.times[n - 2]);
    // extrapolation error grows like |u − ½| (slerp's documented accuracy)
    CHECK(sign_free_distance(keyframe_at(track, before, out_of_range::extrapolate), slerp_ld(r.keys[0], r.keys[1], u0)) <=
          eps<T>(16) * (1 + std::fabs(u0)));
    CHECK(sign_free_distance(keyframe_at(track, after, out_of_range::extrapolate), slerp_ld(r.keys[n - 2], r.keys[n - 1], u1)) <=
          eps<T>(16) * (1 + std::fabs(u1)));
  }
}

TEMPLATE_TEST_CASE("keyframe track: batch and resampling equal the single form (within 8 ulp inside segments, bitwise elsewhere), sorted or not",
                   "[keyframe_track]", float, double) {
  using T = TestType;
  quatkit_test::rng g(4242);
  for (int c = 0; c < 50; ++c) {
    const random_track<T> r = make_random_track<T>(g, 2 + static_cast<std::size_t>(g.uniform(0, 60)));
    const std::size_t n = r.times.size();
    const keyframe_track<T> track{r.times.data(), r.keys.data(), n};
    const double lo = r.times[0] - 1.0, hi = r.times[n - 1] + 1.0;
    std::vector<T> sorted, shuffled;
    for (int k = 0; k < 200; ++k) shuffled.push_back(static_cast<T>(g.uniform(lo, hi)));
    for (const T t : r.times) shuffled.push_back(t);  // the keys themselves, and repeats
    sorted = shuffled;
    std::sort(sorted.begin(), sorted.end());
    for (const std::vector<T>* ts : {&sorted, &shuffled})
      for (out_of_range outside : {out_of_range::clamp, out_of_range::extrapolate}) {
        std::vector<quaternion<T>> out(ts->size());
        REQUIRE(try_keyframes_at(track, ts->data(), ts->size(), out.data(), outside).value() == ts->size());
        for (std::size_t j = 0; j < ts->size(); ++j) {
          const T t = (*ts)[j];
          const quaternion<T> single = keyframe_at(track, t, outside);
          const bool at_key = std::find(r.times.begin(), r.times.end(), t) != r.times.end();
          const bool outside_range = t < r.times.front() || t > r.times.back();
          if (at_key || outside_range) REQUIRE(out[j] == single);  // the scalar path, bit for bit
          else REQUIRE(quatkit_test::max_abs_diff(out[j], single) <= eps<T>(8));  // the per-segment polynomial slerp
        }
        // other arcs take the scalar slerp: bit for bit
        REQUIRE(try_keyframes_at(track, ts->data(), ts->size(), out.data(), outside, arc::longest).has_value());
        for (std::size_t j = 0; j < ts->size(); ++j) REQUIRE(out[j] == keyframe_at(track, (*ts)[j], outside, arc::longest));
      }
    const T start = static_cast<T>(lo), step = static_cast<T>((hi - lo) / 97);
    std::vector<quaternion<T>> resampled(98);
    REQUIRE(try_resample_keyframes(track, start, step, resampled.size(), resampled.data()).value() == resampled.size());
    std::vector<T> grid(resampled.size());
    for (std::size_t k = 0; k < grid.size(); ++k) grid[k] = start + static_cast<T>(k) * step;
    std::vector<quaternion<T>> sampled(grid.size());
    keyframes_at(track, grid.data(), grid.size(), sampled.data());
    for (std::size_t k = 0; k < resampled.size(); ++k) REQUIRE(resampled[k] == sampled[k]);
  }
}

TEMPLATE_TEST_CASE("keyframe track: the batch's per-segment slerp at the named angles (0, 1e-12 … 1e-1, 90°, just under 180°, −q, non-unit within tolerance)",
                   "[keyframe_track]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  // Keys q, then q·exp(angle about a fixed axis), alternating sign; each
  // segment sampled at 64 interior times and at its ends.
  const Q q0 = normalized(Q::from_wxyz(T(0.3), T(-0.5), T(0.7), T(0.4)));
  const vec3<T> axis = normalized(vec3<T>{T(0.2), T(0.9), T(-0.4)});
  const double angles[] = {0, 1e-12, 1e-8, 1e-5, 1e-3, 1e-1, 1.0, 3.14159265358979323846 / 2, 3.0, 3.14159265358979323846 - 1e-3,
                           3.14159265358979323846 - 1e-6};
  std::vector<T> times{0};
  std::vector<Q> keys{q0};
  for (const double a : angles) {
    const Q next = normalized(keys.back() * from_rotation_vector(static_cast<T>(a) * axis));
    keys.push_back(times.size() % 2 == 0 ? next : -next);
    times.push_back(times.back() + T(1));
  }
  keys[3] = keys[3] * (T(1) + T(8) * std::numeric_limits<T>::epsilon());  // not unit by a few ulp: normalized first, as slerp does
  const keyframe_track<T> track{times.data(), keys.data(), times.size()};
  std::vector<T> at;
  for (std::size_t i = 0; i + 1 < times.size(); ++i)
    for (int k = 0; k <= 64; ++k) at.push_back(times[i] + static_cast<T>(k) / T(64));
  std::vector<Q> out(at.size());
  keyframes_at(track, at.data(), at.size(), out.data());
  LD worst = 0;
  for (std::size_t j = 0; j < at.size(); ++j) {
    const std::size_t i = std::min(static_cast<std::size_t>(at[j]), times.size() - 2);
    INFO(type_name<T>() << " segment " << i << " (angle " << angles[i] << ") t = " << at[j]);
    const Q single = keyframe_at(track, at[j]);
    if (at[j] == times[i] || at[j] == times[i + 1]) REQUIRE(out[j] == single);
    else REQUIRE(quatkit_test::max_abs_diff(out[j], single) <= eps<T>(8));
    const LD u = static_cast<LD>(at[j]) - static_cast<LD>(times[i]);
    const LD d = sign_free_distance(out[j], slerp_ld(keys[i], keys[i + 1], u));
    CHECK(d <= eps<T>(4));
    CHECK(std::fabs(quatkit_test::norm_ld(ld(out[j])) - 1) <= eps<T>(2));
    quatkit_test::keep_worst(worst, d);
  }
  std::printf("accuracy keyframes_at at the named angles vs long double %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("keyframe track: shortest arcs per segment, and a continuous quaternion after make_sign_consistent",
                   "[keyframe_track]", float, double) {
  using T = TestType;
  quatkit_test::rng g(77);
  for (int c = 0; c < 50; ++c) {
    random_track<T> r = make_random_track<T>(g, 6, 2.5);
    make_sign_consistent(r.keys.data(), r.keys.size());
    const keyframe_track<T> track{r.times.data(), r.keys.data(), r.keys.size()};
    // just before and at each interior key: the same quaternion, not its negative
    for (std::size_t i = 1; i + 1 < r.keys.size(); ++i) {
      const T before = std::nextafter(r.times[i], r.times[i - 1]);
      CHECK(quatkit_test::max_abs_diff(keyframe_at(track, before), keyframe_at(track, r.times[i])) <= eps<T>(64) * 100);
    }
    // arc::longest goes the other way round: at the midpoint of a segment it is the antipode's side
    const T mid = (r.times[0] + r.times[1]) / 2;
    CHECK(dot(keyframe_at(track, mid, out_of_range::clamp, arc::shortest), keyframe_at(track, mid, out_of_range::clamp, arc::longest)) <
          T(0.75));
  }
}

TEST_CASE("keyframe track: agrees with scipy 1.10 Slerp to 1e-12", "[keyframe_track][scipy]") {
  const std::vector<quatkit_test::motion_case> cases = quatkit_test::read_motion_reference();
  REQUIRE(cases.size() >= 5);
  LD worst = 0;
  std::size_t compared = 0;
  for (const auto& c : cases) {
    const std::size_t n = c.times.size();
    std::vector<quatd> keys;
    for (std::size_t i = 0; i < n; ++i) keys.push_back(quatd::from_wxyz(c.keys[4 * i], c.keys[4 * i + 1], c.keys[4 * i + 2], c.keys[4 * i + 3]));
    const auto track = try_make_keyframe_track(c.times.data(), keys.data(), n);
    REQUIRE(track.has_value());
    std::vector<quatd> out(c.query_times.size());
    keyframes_at(*track, c.query_times.data(), out.size(), out.data());
    for (std::size_t j = 0; j < out.size(); ++j) {
      const quatd ref = quatd::from_wxyz(c.slerp[4 * j], c.slerp[4 * j + 1], c.slerp[4 * j + 2], c.slerp[4 * j + 3]);
      INFO(c.name << " t = " << c.query_times[j]);
      CHECK(sign_free_distance(out[j], ref) <= 1e-12L);
      quatkit_test::keep_worst(worst, sign_free_distance(out[j], ref));
      ++compared;
    }
  }
  std::printf("accuracy keyframe_track vs scipy Slerp double: %.3g over %zu times\n", static_cast<double>(worst), compared);
}

TEMPLATE_TEST_CASE("keyframe track: what fuzz_motion found — extrapolating past a tiny end interval gives the end key, not NaN",
                   "[keyframe_track][fuzz]", float, double) {
  using T = TestType;
  const T tiny = std::numeric_limits<T>::min() * 8;
  const T times[2] = {0, tiny};
  const quaternion<T> keys[2] = {from_rotation_vector(vec3<T>{T(0.3), 0, 0}), from_rotation_vector(vec3<T>{0, T(0.4), 0})};
  const keyframe_track<T> track{times, keys, 2};
  const T far = std::numeric_limits<T>::max() / 2;  // (t − t₀)/h overflows
  CHECK(keyframe_at(track, far, out_of_range::extrapolate) == normalized(keys[1]));
  CHECK(keyframe_at(track, -far, out_of_range::extrapolate) == normalized(keys[0]));
  quaternion<T> out[1];
  keyframes_at(track, &far, 1, out, out_of_range::extrapolate);
  CHECK(out[0] == normalized(keys[1]));
}
