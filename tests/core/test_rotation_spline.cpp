// The C² rotation spline (rotation_spline.hpp), float and double: scipy 1.10's
// RotationSpline (tests/core/reference/motion_scipy.txt), exact keys,
// continuity of the rotation, angular velocity and angular acceleration at the
// keys, the stated body frame against finite differences of the rotation,
// and the two-key case against slerp.
#include <quatkit/rotation_spline.hpp>

#include <quatkit/keyframe_track.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/rotation_vector.hpp>
#include <quatkit/squad.hpp>
#include <quatkit/squad_track.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>
#include <vector>

#include "catch.hpp"
#include "closeness.hpp"
#include "motion_reference.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::LD;
using quatkit_test::sign_free_distance;
using quatkit_test::type_name;

namespace {

template <class T> struct spline_fixture {
  std::vector<T> times;
  std::vector<quaternion<T>> keys;
  std::vector<vec3<T>> rates;
  rotation_spline<T> spline;
};

// Times with gaps in [0.2, 2], keys a random walk of steps up to `spread` rad, random signs.
template <class T> void make_spline(quatkit_test::rng& g, std::size_t n, double spread, spline_fixture<T>& f) {
  double t = g.uniform(-1, 1);
  quaternion<T> q = g.unit_quaternion<T>();
  f.times.clear();
  f.keys.clear();
  for (std::size_t i = 0; i < n; ++i) {
    f.times.push_back(static_cast<T>(t));
    f.keys.push_back(g.uniform() < 0.5 ? -q : q);
    t += g.uniform(0.2, 2.0);
    q = normalized(q * from_rotation_vector(static_cast<T>(spread / std::sqrt(3.0)) * g.vector<T>(1.0)));
  }
  f.rates.assign(n, vec3<T>{});
  const auto track = try_make_keyframe_track(f.times.data(), f.keys.data(), n);
  REQUIRE(track.has_value());
  const auto s = try_fit_rotation_spline(*track, f.rates.data());
  REQUIRE(s.has_value());
  f.spline = *s;
}

template <class T> LD vdiff(const vec3<T>& a, const vec3<T>& b) {
  return std::fmax(std::fabs(LD(a.x) - b.x), std::fmax(std::fabs(LD(a.y) - b.y), std::fabs(LD(a.z) - b.z)));
}
template <class T> LD vsize(const vec3<T>& a) { return std::fmax(std::fabs(LD(a.x)), std::fmax(std::fabs(LD(a.y)), std::fabs(LD(a.z)))); }

}  // namespace

TEST_CASE("rotation spline: agrees with scipy 1.10 RotationSpline to 1e-12 (rotation, body rate, body acceleration)",
          "[rotation_spline][scipy]") {
  const std::vector<quatkit_test::motion_case> cases = quatkit_test::read_motion_reference();
  REQUIRE(cases.size() >= 5);
  LD worst_q = 0, worst_w = 0, worst_a = 0;
  for (const auto& c : cases) {
    const std::size_t n = c.times.size();
    std::vector<quatd> keys;
    for (std::size_t i = 0; i < n; ++i) keys.push_back(quatd::from_wxyz(c.keys[4 * i], c.keys[4 * i + 1], c.keys[4 * i + 2], c.keys[4 * i + 3]));
    std::vector<vec3d> rates(n);
    const auto spline = try_fit_rotation_spline(*try_make_keyframe_track(c.times.data(), keys.data(), n), rates.data());
    REQUIRE(spline.has_value());
    // relative to the case's largest rate (acceleration): scipy's values are absolute numbers
    LD scale_w = 1, scale_a = 1;
    for (std::size_t j = 0; j < c.query_times.size(); ++j)
      for (int k = 0; k < 3; ++k) {
        scale_w = std::fmax(scale_w, std::fabs(LD(c.spline_velocity[3 * j + k])));
        scale_a = std::fmax(scale_a, std::fabs(LD(c.spline_acceleration[3 * j + k])));
      }
    for (std::size_t j = 0; j < c.query_times.size(); ++j) {
      const rotation_motion<double> m = rotation_spline_at(*spline, c.query_times[j]);
      const quatd q = quatd::from_wxyz(c.spline_rotation[4 * j], c.spline_rotation[4 * j + 1], c.spline_rotation[4 * j + 2],
                                       c.spline_rotation[4 * j + 3]);
      const vec3d w{c.spline_velocity[3 * j], c.spline_velocity[3 * j + 1], c.spline_velocity[3 * j + 2]};
      const vec3d a{c.spline_acceleration[3 * j], c.spline_acceleration[3 * j + 1], c.spline_acceleration[3 * j + 2]};
      INFO(c.name << " t = " << c.query_times[j]);
      CHECK(sign_free_distance(m.rotation, q) <= 1e-12L);
      CHECK(vdiff(m.angular_velocity, w) <= 1e-12L * scale_w);
      CHECK(vdiff(m.angular_acceleration, a) <= 1e-12L * scale_a);
      quatkit_test::keep_worst(worst_q, sign_free_distance(m.rotation, q));
      quatkit_test::keep_worst(worst_w, vdiff(m.angular_velocity, w) / scale_w);
      quatkit_test::keep_worst(worst_a, vdiff(m.angular_acceleration, a) / scale_a);
    }
  }
  std::printf("accuracy rotation_spline vs scipy RotationSpline double: rotation %.3g, rate %.3g, acceleration %.3g (relative)\n",
              static_cast<double>(worst_q), static_cast<double>(worst_w), static_cast<double>(worst_a));
}

TEMPLATE_TEST_CASE("rotation spline: through every key exactly, C² at every interior key", "[rotation_spline]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1912);
  spline_fixture<T> f;
  LD worst_q = 0, worst_w = 0, worst_a = 0;
  for (int c = 0; c < 200; ++c) {
    make_spline(g, 3 + static_cast<std::size_t>(c % 10), 1.5, f);
    for (std::size_t i = 0; i < f.times.size(); ++i) {
      const rotation_motion<T> at = rotation_spline_at(f.spline, f.times[i]);
      CHECK(at.rotation == normalized(f.keys[i]));
      CHECK(at.angular_velocity == f.rates[i]);
      if (i == 0 || i + 1 == f.times.size()) continue;
      // one-sided values at key i: the end of segment i − 1 and the start of segment i
      const rotation_motion<T> left = detail::spline_on_segment(f.spline, i - 1, f.times[i]);
      const rotation_motion<T> right = detail::spline_on_segment(f.spline, i, f.times[i]);
      const LD scale_w = std::fmax(LD(1), vsize(right.angular_velocity)), scale_a = std::fmax(LD(1), vsize(right.angular_acceleration));
      quatkit_test::keep_worst(worst_q, sign_free_distance(left.rotation, right.rotation));
      quatkit_test::keep_worst(worst_w, vdiff(left.angular_velocity, right.angular_velocity) / scale_w);
      quatkit_test::keep_worst(worst_a, vdiff(left.angular_acceleration, right.angular_acceleration) / scale_a);
    }
  }
  std::printf("accuracy rotation_spline jumps at keys %s: rotation %.3g, rate %.3g, acceleration %.3g (relative)\n", type_name<T>(),
              static_cast<double>(worst_q), static_cast<double>(worst_w), static_cast<double>(worst_a));
  const LD tol = std::is_same<T, double>::value ? 1e-12L : 1e-4L;
  CHECK(worst_q <= tol);
  CHECK(worst_w <= tol);
  CHECK(worst_a <= tol);
}

TEST_CASE("rotation spline: the velocity and acceleration are the body frame's (finite differences of the rotation)",
          "[rotation_spline]") {
  quatkit_test::rng g(5);
  spline_fixture<double> f;
  for (int c = 0; c < 20; ++c) {
    make_spline(g, 5, 1.2, f);
    for (int k = 0; k < 20; ++k) {
      const double t = g.uniform(f.times.front(), f.times.back());
      const double d = 1e-5;
      const rotation_motion<double> m = rotation_spline_at(f.spline, t);
      const quatd before = rotation_spline_at(f.spline, t - d).rotation, after = rotation_spline_at(f.spline, t + d).rotation;
      if (detail::keyframe_segment_search(f.times.data(), f.times.size(), t - d) !=
          detail::keyframe_segment_search(f.times.data(), f.times.size(), t + d))
        continue;  // the difference must not straddle a key (the third derivative jumps there)
      // body: R(t)⁻¹ R(t ± d) ≈ exp(±ω d + ½ α d²)
      const vec3d fwd = to_rotation_vector(conjugate(m.rotation) * after), bwd = to_rotation_vector(conjugate(m.rotation) * before);
      const vec3d w = (fwd - bwd) / (2 * d);
      CHECK(vdiff(w, m.angular_velocity) <= 1e-8L * (1 + vsize(m.angular_velocity)));
      const vec3d wa = rotation_spline_at(f.spline, t + d).angular_velocity, wb = rotation_spline_at(f.spline, t - d).angular_velocity;
      CHECK(vdiff((wa - wb) / (2 * d), m.angular_acceleration) <= 1e-7L * (1 + vsize(m.angular_acceleration)));
      // and not the world frame's (which would be R ω): the two differ for a generic R
      CHECK(vdiff(rotate(m.rotation, m.angular_velocity), m.angular_velocity) > 1e-6L);
    }
  }
}

TEMPLATE_TEST_CASE("rotation spline: two keys give the slerp at constant rate; clamp holds the ends at rest", "[rotation_spline]", float,
                   double) {
  using T = TestType;
  quatkit_test::rng g(8);
  spline_fixture<T> f;
  for (int c = 0; c < 50; ++c) {
    make_spline(g, 2, 2.0, f);
    const keyframe_track<T> track{f.times.data(), f.keys.data(), 2};
    const T h = f.times[1] - f.times[0];
    const vec3<T> r = to_rotation_vector(conjugate(normalized(f.keys[0])) * normalized(f.keys[1]));
    for (int k = 0; k <= 10; ++k) {
      const T t = k == 10 ? f.times[1] : f.times[0] + h * static_cast<T>(k) / 10;  // never rounded past the end
      const rotation_motion<T> m = rotation_spline_at(f.spline, t);
      CHECK(sign_free_distance(m.rotation, keyframe_at(track, t)) <= eps<T>(32));
      CHECK(vdiff(m.angular_velocity, r / h) <= eps<T>(32) * (1 + vsize(r / h)));
      CHECK(vsize(m.angular_acceleration) <= eps<T>(64) * (1 + vsize(r / h) * vsize(r / h)));
    }
    const rotation_motion<T> before = rotation_spline_at(f.spline, f.times[0] - 1);
    CHECK(before.rotation == normalized(f.keys[0]));
    CHECK(before.angular_velocity == vec3<T>{});
    const rotation_motion<T> beyond = rotation_spline_at(f.spline, f.times[1] + 1, out_of_range::extrapolate);
    CHECK(sign_free_distance(beyond.rotation, keyframe_at(track, f.times[1] + 1, out_of_range::extrapolate)) <= eps<T>(64));
  }
}

TEMPLATE_TEST_CASE("rotation spline: checked forms", "[rotation_spline]", float, double) {
  using T = TestType;
  const T times[3] = {0, 1, 2};
  const quaternion<T> keys[3] = {quaternion<T>::identity(), from_rotation_vector(vec3<T>{0, 0, 1}), from_rotation_vector(vec3<T>{1, 0, 0})};
  vec3<T> rates[3];
  const keyframe_track<T> track = *try_make_keyframe_track(times, keys, 3);
  CHECK(try_fit_rotation_spline(track, static_cast<vec3<T>*>(nullptr)).error().code == errc::invalid_argument);
  CHECK(try_fit_rotation_spline(keyframe_track<T>{times, keys, 1}, rates).error().code == errc::invalid_argument);
  const rotation_spline<T> s = *try_fit_rotation_spline(track, rates);
  CHECK(try_rotation_spline_at(s, std::numeric_limits<T>::quiet_NaN()).error().code == errc::non_finite);
  CHECK(try_rotation_spline_at(rotation_spline<T>{}, T(0)).error().code == errc::invalid_argument);
  CHECK(try_rotation_spline_at(s, T(0.5)).has_value());
}

// ---- squad through timed keys (squad_track.hpp): the C¹ alternative ----

namespace {
// One-sided body angular velocities at t from the left and the right: (1/d)·log of the rotation over ±d.
template <class F> std::pair<vec3d, vec3d> one_sided_rates(F curve, double t, double d) {
  const quatd at = curve(t);
  const vec3d left = to_rotation_vector(conjugate(curve(t - d)) * at) / d;
  const vec3d right = to_rotation_vector(conjugate(at) * curve(t + d)) / d;
  return {left, right};
}
}  // namespace

TEMPLATE_TEST_CASE("squad track: equal intervals give squad_keys; keys exact", "[squad_track]", float, double) {
  using T = TestType;
  quatkit_test::rng g(31);
  for (int c = 0; c < 100; ++c) {
    const std::size_t n = 2 + static_cast<std::size_t>(c % 7);
    std::vector<T> times;
    std::vector<quaternion<T>> keys;
    for (std::size_t i = 0; i < n; ++i) {
      times.push_back(static_cast<T>(i) * T(0.5) + T(1));
      keys.push_back(g.unit_quaternion<T>());
    }
    make_sign_consistent(keys.data(), n);
    const keyframe_track<T> track{times.data(), keys.data(), n};
    for (std::size_t i = 0; i < n; ++i) CHECK(squad_track_at(track, times[i]) == normalized(keys[i]));
    for (std::size_t i = 0; i + 1 < n; ++i)
      for (const T u : {T(0.125), T(0.5), T(0.875)}) {
        const T t = times[i] + u * T(0.5);
        CHECK(sign_free_distance(squad_track_at(track, t), squad_keys(keys.data(), n, i, u)) <= eps<T>(64));
      }
  }
}

TEST_CASE("squad track: C¹ in time for unequal intervals, where squad_keys' angular velocity jumps at the keys", "[squad_track]") {
  quatkit_test::rng g(41);
  const double d = 1e-6;
  LD worst_timed = 0, least_uniform = 1e9;
  for (int c = 0; c < 50; ++c) {
    std::vector<double> times{0};
    std::vector<quatd> keys{g.unit_quaternion<double>()};
    for (int i = 1; i < 6; ++i) {
      times.push_back(times.back() + (i % 2 == 1 ? 0.3 : 1.7));  // intervals alternating 0.3 / 1.7
      keys.push_back(normalized(keys.back() * from_rotation_vector(0.8 * g.unit_vector<double>())));
    }
    const keyframe_track<double> track{times.data(), keys.data(), times.size()};
    const auto timed = [&](double t) { return squad_track_at(track, t); };
    const auto per_segment_u = [&](double t) {
      const std::size_t i = keyframe_segment(track, t);
      return squad_keys(keys.data(), keys.size(), i, (t - times[i]) / (times[i + 1] - times[i]));
    };
    for (std::size_t i = 1; i + 1 < times.size(); ++i) {
      const auto a = one_sided_rates(timed, times[i], d);
      const auto b = one_sided_rates(per_segment_u, times[i], d);
      quatkit_test::keep_worst(worst_timed, vdiff(a.first, a.second));
      least_uniform = std::fmin(least_uniform, vdiff(b.first, b.second));
    }
  }
  std::printf("squad_track angular velocity jump at keys: %.3g (squad_keys with the same times: at least %.3g)\n",
              static_cast<double>(worst_timed), static_cast<double>(least_uniform));
  CHECK(worst_timed <= 1e-4L);    // one-sided differences are O(d · acceleration)
  CHECK(least_uniform >= 1e-2L);  // the uniform parameter's jump is O(1)
}

TEMPLATE_TEST_CASE("rotation spline: an extrapolation that overflows falls back to the end key at rest; the checked form says so",
                   "[rotation_spline]", float, double) {
  using T = TestType;
  const T times[3] = {0, 1, 2};
  const quaternion<T> keys[3] = {quaternion<T>::identity(), from_rotation_vector(vec3<T>{0, 0, 1}), from_rotation_vector(vec3<T>{1, 0.5, 0})};
  vec3<T> rates[3];
  const rotation_spline<T> s = *try_fit_rotation_spline(keyframe_track<T>{times, keys, 3}, rates);
  const T far = std::numeric_limits<T>::max() / 4;
  const rotation_motion<T> m = rotation_spline_at(s, far, out_of_range::extrapolate);
  CHECK(m.rotation == normalized(keys[2]));
  CHECK(m.angular_velocity == vec3<T>{});
  CHECK(rotation_spline_at(s, -far, out_of_range::extrapolate).rotation == normalized(keys[0]));
  CHECK(try_rotation_spline_at(s, far, out_of_range::extrapolate).error().code == errc::non_finite);
  CHECK(try_rotation_spline_at(s, far).has_value());  // clamped: the end key
  CHECK(try_rotation_spline_at(s, T(2.5), out_of_range::extrapolate).has_value());
}

TEMPLATE_TEST_CASE("squad track: what fuzz_motion found — interval ratios beyond the floating-point range stay finite",
                   "[squad_track][fuzz]", float, double) {
  using T = TestType;
  const T big = std::numeric_limits<T>::max() / 8, small = std::numeric_limits<T>::min() * 4;
  const T times[4] = {0, small, 2 * small, big};  // ratios ~1e300+ (beyond range)
  const quaternion<T> keys[4] = {quaternion<T>::identity(), from_rotation_vector(vec3<T>{0, 0, 1}),
                                 from_rotation_vector(vec3<T>{1, 0, 0}), from_rotation_vector(vec3<T>{0, 1, 0})};
  const keyframe_track<T> track{times, keys, 4};
  for (const T t : {small / 2, T(1.5) * small, big / 3, big / 2, big * 2})
    for (out_of_range outside : {out_of_range::clamp, out_of_range::extrapolate}) {
      const quaternion<T> q = squad_track_at(track, t, outside);
      CHECK(is_finite(q));
      CHECK(std::fabs(norm(q) - 1) <= eps<T>(8));
    }
}
