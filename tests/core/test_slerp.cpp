// Sheet §7 done right: slerp, nlerp (slerp.hpp) and squad (squad.hpp), float
// and double.  References: the sheet's formula and angles in long double, the
// exp/log form a·(a⁻¹b)ᵗ, Hamilton products in long double, finite differences.
#include <quatkit/slerp.hpp>
#include <quatkit/squad.hpp>

#include <quatkit/axis_angle.hpp>
#include <quatkit/exp_log.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::dist;
using quatkit_test::eps;
using quatkit_test::has_nan;
using quatkit_test::ld;
using quatkit_test::LD;
using quatkit_test::norm_ld;
using quatkit_test::pi_ld;
using quatkit_test::type_name;
using quatkit_test::unit_ld;

namespace {

// Angle between two quaternions as points of S³, in [0, π] (Kahan's atan2 form), long double.
template <class A, class B> LD qangle(const quaternion<A>& a, const quaternion<B>& b) {
  const quaternion<LD> x = unit_ld(ld(a)), y = unit_ld(ld(b));
  return 2 * std::atan2(norm_ld(x - y), norm_ld(x + y));
}
// Rotation angle of conj(a)·b swept from a to b, in [0, 2π] (not canonical: the sign of w counts).
template <class A, class B> LD swept_angle(const quaternion<A>& a, const quaternion<B>& b) {
  const quaternion<LD> r = conjugate(unit_ld(ld(a))) * unit_ld(ld(b));
  return 2 * std::atan2(std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), r.w);
}
// Rotation distance in [0, π] (q and −q alike).
template <class A, class B> LD rotation_distance(const quaternion<A>& a, const quaternion<B>& b) {
  const quaternion<LD> r = conjugate(unit_ld(ld(a))) * unit_ld(ld(b));
  return 2 * std::atan2(std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), std::fabs(r.w));
}

// The sheet's formula, in long double, for unit a, b (θ from the dot product, as written).
quaternion<LD> sheet_slerp(const quaternion<LD>& a, const quaternion<LD>& b, LD u) {
  const LD th = std::acos(dot(a, b));
  return (std::sin((1 - u) * th) / std::sin(th)) * a + (std::sin(u * th) / std::sin(th)) * b;
}
// The same with θ by the atan2 form: usable as a reference for tiny θ too.
quaternion<LD> sheet_slerp_atan2(const quaternion<LD>& a, const quaternion<LD>& b, LD u) {
  const LD th = 2 * std::atan2(norm_ld(a - b), norm_ld(a + b));
  if (th == 0) return a;
  return (std::sin((1 - u) * th) / std::sin(th)) * a + (std::sin(u * th) / std::sin(th)) * b;
}

// 1 + 1/‖â + b̂‖: how much an ulp of input can move the interpolating circle.
template <class T> LD conditioning(const quaternion<T>& a, const quaternion<T>& b) {
  return 1 + 1 / norm_ld(unit_ld(ld(a)) + unit_ld(ld(b)));
}
template <class T> LD unit_error(const quaternion<T>& q) { return std::fabs(norm_ld(ld(q)) - 1); }

// The chosen end of the arc, per the documented rule.
template <class T> quaternion<T> chosen_end(const quaternion<T>& a, const quaternion<T>& b, arc which) {
  const quaternion<T> na = normalized(a), nb = normalized(b);
  const T d = dot(na, nb);
  if (which == arc::shortest && d < 0) return -nb;
  if (which == arc::longest && d > 0) return -nb;
  return nb;
}

const arc all_arcs[] = {arc::shortest, arc::longest, arc::as_given};

}  // namespace

// ---------------------------------------------------------------- slerp

TEMPLATE_TEST_CASE("slerp endpoints: t = 0 gives a, t = 1 the chosen end, bitwise", "[slerp]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(201);
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q a = g.any_quaternion<T>(2), b = g.any_quaternion<T>(2);
    for (const arc which : all_arcs) {
      CHECK(slerp(a, b, T(0), which) == normalized(a));
      CHECK(slerp(a, b, T(1), which) == chosen_end(a, b, which));
      CHECK(nlerp(a, b, T(0), which) == normalized(a));
      CHECK(nlerp(a, b, T(1), which) == chosen_end(a, b, which));
    }
    CHECK(slerp(a, b, T(1), arc::as_given) == normalized(b));
  }
}

TEMPLATE_TEST_CASE("slerp and nlerp are unit for every t in [-1, 2]", "[slerp]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(202);
  LD worst_s = 0, worst_n = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q a = g.any_quaternion<T>(3), b = g.any_quaternion<T>(3);
    const T t = T(g.uniform(-1, 2));
    for (const arc which : all_arcs) {
      worst_s = std::fmax(worst_s, unit_error(slerp(a, b, t, which)));
      worst_n = std::fmax(worst_n, unit_error(nlerp(a, b, t, which)));
    }
  }
  std::printf("accuracy slerp slerp-unit-norm %s: %.3g\n", type_name<T>(), double(worst_s));
  std::printf("accuracy slerp nlerp-unit-norm %s: %.3g\n", type_name<T>(), double(worst_n));
  CHECK(worst_s <= eps<T>(2));
  CHECK(worst_n <= eps<T>(2));
}

TEMPLATE_TEST_CASE("slerp has constant angular speed on every arc", "[slerp]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(203);
  LD worst = 0, worst_ext = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const T t = T(g.uniform(0, 1));
    for (const arc which : all_arcs) {
      const Q na = normalized(a), nb = chosen_end(a, b, which);
      const LD theta = qangle(na, nb);
      const Q q = slerp(a, b, t, which);
      // on the geodesic: distance from a is tθ, distance to b is (1 − t)θ; in units of
      // the conditioning (an ulp of input moves the circle by ~ε/‖a + b‖ near θ = π)
      const LD c = conditioning(na, nb);
      worst = std::fmax(worst, std::fabs(qangle(na, q) - t * theta) / c);
      worst = std::fmax(worst, std::fabs(qangle(q, nb) - (1 - t) * theta) / c);
    }
    // extrapolation on the shortest arc (θ ≤ π/2): distance |t|θ for t ∈ [−1, 2]
    const T te = T(g.uniform(-1, 2));
    const Q nb = chosen_end(a, b, arc::shortest);
    worst_ext = std::fmax(worst_ext, std::fabs(qangle(normalized(a), slerp(a, b, te)) - std::fabs(te) * qangle(a, nb)));
  }
  std::printf("accuracy slerp constant-speed %s: %.3g\n", type_name<T>(), double(worst));
  std::printf("accuracy slerp constant-speed-extrapolated %s: %.3g\n", type_name<T>(), double(worst_ext));
  CHECK(worst <= eps<T>(8));
  CHECK(worst_ext <= eps<T>(8));
}

TEMPLATE_TEST_CASE("arc::shortest sweeps t times the rotation distance, never more than 180 degrees", "[slerp]", float,
                   double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(204);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const T t = T(g.uniform(0, 1));
    const Q q = slerp(a, b, t);
    // The path stays in a's hemisphere of S³: dot(a, q(t)) ≥ cos(tθ) ≥ cos(π/2) = 0 ...
    CHECK(dot(a, q) >= 0);
    // ... and the rotation a⁻¹q(t) turns by exactly t times the rotation distance D(a, b) ∈ [0, π].
    const LD D = rotation_distance(a, b);
    worst = std::fmax(worst, std::fabs(swept_angle(a, q) - t * D));
    // b and −b are the same rotation and give the same path, bitwise
    CHECK(slerp(a, -b, t) == q);
  }
  std::printf("accuracy slerp shortest-sweep %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(16));
  // A named pair: 350° about z is −10°; the shortest path goes backwards through −5°.
  const Q b = from_axis_angle(vec3<T>{0, 0, 1}, T(350 * pi_ld / 180));
  CHECK(same_rotation(slerp(Q::identity(), b, T(0.5)), from_axis_angle(vec3<T>{0, 0, 1}, T(-5 * pi_ld / 180)),
                      eps<T>(4)));
}

TEMPLATE_TEST_CASE("arc::longest goes the other way round", "[slerp]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(205);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const T t = T(g.uniform(0, 1));
    const Q q = slerp(a, b, t, arc::longest);
    // the rotation swept is t·(2π − D), more than 180° by the end
    const LD D = rotation_distance(a, b);
    const LD c = conditioning(a, chosen_end(a, b, arc::longest));  // as in the constant-speed test
    worst = std::fmax(worst, std::fabs(swept_angle(a, q) - t * (2 * pi_ld - D)) / c);
    CHECK(dot(a, slerp(a, b, T(1), arc::longest)) <= 0);
    CHECK(slerp(a, -b, t, arc::longest) == q);
  }
  std::printf("accuracy slerp longest-sweep %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(16));
  // 10° about z the long way: halfway is 185° about z (−175°)
  const vec3<T> z{0, 0, 1};
  const Q b = from_axis_angle(z, T(10 * pi_ld / 180));
  CHECK(approx_equal(slerp(Q::identity(), b, T(0.5), arc::longest), from_axis_angle(z, T(-175 * pi_ld / 180)),
                     eps<T>(4)));
  CHECK(approx_equal(slerp(Q::identity(), b, T(0.5), arc::shortest), from_axis_angle(z, T(5 * pi_ld / 180)), eps<T>(4)));
}

TEMPLATE_TEST_CASE("arc::as_given equals the sheet's formula where sin theta is well away from 0", "[slerp][long_double_reference]", float,
                   double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(206);
  LD worst = 0;
  int used = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const quaternion<LD> la = unit_ld(ld(normalized(a))), lb = unit_ld(ld(normalized(b)));
    if (std::sqrt(1 - dot(la, lb) * dot(la, lb)) < 0.1L) continue;
    ++used;
    const T t = T(g.uniform(-1, 2));
    worst = std::fmax(worst, dist(slerp(a, b, t, arc::as_given), sheet_slerp(la, lb, t)) / (1 + std::fabs(t - T(0.5))));
  }
  std::printf("accuracy slerp as_given-vs-sheet %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(used > quatkit_test::property_cases / 2);
  CHECK(worst <= eps<T>(8));
}

TEMPLATE_TEST_CASE("slerp agrees with the exp/log form a (a^-1 b)^t, and extrapolates past b", "[slerp]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(207);
  LD worst_pow = 0, worst_ext = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const Q na = normalized(a), nb = chosen_end(a, b, arc::shortest);
    const T t = T(g.uniform(-1, 2));
    // independent path: a · pow(a⁻¹ b̃, t) (log/exp instead of the great-circle form)
    const Q ref = na * pow(conjugate(na) * nb, t);
    worst_pow = std::fmax(worst_pow, dist(slerp(a, b, t), ld(ref)) / (1 + std::fabs(t)));
    // t = 2 continues past b by the same rotation: a (a⁻¹b)² = b (a⁻¹b); t = −1 is a (a⁻¹b)⁻¹
    const quaternion<LD> la = unit_ld(ld(na)), lb = unit_ld(ld(nb)), step = conjugate(la) * lb;
    worst_ext = std::fmax(worst_ext, dist(slerp(a, b, T(2)), lb * step));
    worst_ext = std::fmax(worst_ext, dist(slerp(a, b, T(-1)), la * conjugate(step)));
  }
  std::printf("accuracy slerp vs-a*pow(a^-1*b,t) %s: %.3g\n", type_name<T>(), double(worst_pow));
  std::printf("accuracy slerp extrapolation-t=2,-1 %s: %.3g\n", type_name<T>(), double(worst_ext));
  CHECK(worst_pow <= eps<T>(8));
  CHECK(worst_ext <= eps<T>(8));
}

TEMPLATE_TEST_CASE("slerp of identical and nearly identical rotations (0, 1e-9, 1e-12 rad)", "[slerp][edge]", float,
                   double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(208);
  LD worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const Q a = g.unit_quaternion<T>();
    const vec3<T> u = g.unit_vector<T>();
    const T t = T(g.uniform(-1, 2));
    // θ = 0 exactly: the path stays at a
    for (const arc which : {arc::shortest, arc::as_given}) {
      const Q q = slerp(a, a, t, which);
      CHECK_FALSE(has_nan(q));
      worst = std::fmax(worst, dist(q, unit_ld(ld(normalized(a)))));
      CHECK(approx_equal(slerp(T(3) * a, a, t, which), q, eps<T>(2)));  // nor does the scale of an input
    }
    // rotations 1e-9 and 1e-12 rad apart: the sheet's formula in long double, θ by atan2
    for (const T delta : {T(1e-9), T(1e-12)}) {
      const Q b = a * from_axis_angle(u, delta);
      const Q q = slerp(a, b, t);
      CHECK_FALSE(has_nan(q));
      CHECK(unit_error(q) <= eps<T>(2));
      worst = std::fmax(worst, dist(q, sheet_slerp_atan2(unit_ld(ld(normalized(a))), unit_ld(ld(normalized(b))), t)));
      CHECK(!has_nan(nlerp(a, b, t)));
    }
  }
  std::printf("accuracy slerp nearly-identical %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(4));
}

TEMPLATE_TEST_CASE("slerp of antipodal quaternions goes through the documented perpendicular", "[slerp][edge]", float,
                   double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(209);
  const T s = T(1) / std::sqrt(T(3));
  const Q named[] = {Q::identity(), Q::from_wxyz(0, 1, 0, 0), Q::from_wxyz(0, 0, 1, 0), Q::from_wxyz(0, 0, 0, 1),
                     Q::from_wxyz(0, s, s, s)};
  LD worst = 0;
  for (int i = 0; i < 1005; ++i) {
    const Q a = i < 5 ? named[i] : g.unit_quaternion<T>();
    const Q na = normalized(a);
    const Q p = Q::from_wxyz(-na.x, na.w, -na.z, na.y);  // the documented perpendicular i·â
    CHECK(approx_equal(p, Q::from_wxyz(0, 1, 0, 0) * na, T(0)));
    for (int k = 0; k <= 16; ++k) {
      const T t = T(k) / 16 * 3 - 1;  // −1 .. 2
      // as_given with b = −a and longest with b = a are the exactly antipodal cases
      const Q q1 = slerp(a, -a, t, arc::as_given), q2 = slerp(a, a, t, arc::longest);
      CHECK_FALSE(has_nan(q1));
      CHECK(unit_error(q1) <= eps<T>(2));
      // reference: [cos πt, sin πt · (1, 0, 0)] · â (a full turn about the fixed x axis)
      const LD c = std::cos(pi_ld * t), sn = std::sin(pi_ld * t);
      const quaternion<LD> ref = quaternion<LD>{c, sn, 0, 0} * unit_ld(ld(na));
      worst = std::fmax(worst, dist(q1, ref));
      worst = std::fmax(worst, dist(q2, ref));
    }
    CHECK(approx_equal(slerp(a, -a, T(0.5), arc::as_given), p, eps<T>(2)));
    CHECK(slerp(a, -a, T(1), arc::as_given) == -na);
    CHECK(slerp(a, a, T(1), arc::longest) == -na);
  }
  std::printf("accuracy slerp antipodal %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(8));
}

TEMPLATE_TEST_CASE("slerp of nearly antipodal quaternions (pi - 1e-9) and of 180-degree rotations", "[slerp][edge]",
                   float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(210);
  LD worst_geo = 0, worst_speed = 0;
  for (int i = 0; i < 2000; ++i) {
    const Q a = g.unit_quaternion<T>();
    // b = −a·r with r = [cos ε, sin ε u]: quaternion-space angle π − ε, ε = 1e-9
    const Q b = -(a * Q::from_scalar_vector(std::cos(T(1e-9)), std::sin(T(1e-9)) * g.unit_vector<T>()));
    const LD theta = qangle(a, b), c = conditioning(a, b);
    for (int k = 0; k <= 8; ++k) {
      const T t = T(k) / 8;
      const Q q = slerp(a, b, t, arc::as_given);
      CHECK_FALSE(has_nan(q));
      CHECK(unit_error(q) <= eps<T>(2));
      // on a geodesic from a to b (well conditioned even though the circle is not)
      worst_geo = std::fmax(worst_geo, std::fabs(qangle(a, q) + qangle(q, b) - theta));
      // distance tθ from a: ill-conditioned (~ε/1e-9 in double; in float the pair is
      // antipodal to within an ulp), so measured in units of the conditioning
      worst_speed = std::fmax(worst_speed, std::fabs(qangle(a, q) - t * theta) / c);
      CHECK_FALSE(has_nan(nlerp(a, b, t, arc::as_given)));
      CHECK(unit_error(nlerp(a, b, t, arc::as_given)) <= eps<T>(2));
    }
  }
  std::printf("accuracy slerp nearly-antipodal-geodesic %s: %.3g\n", type_name<T>(), double(worst_geo));
  std::printf("accuracy slerp nearly-antipodal-speed %s: %.3g\n", type_name<T>(), double(worst_speed));
  CHECK(worst_geo <= eps<T>(16));
  CHECK(worst_speed <= eps<T>(8));
  // 180° about x, y, z and an oblique axis from the identity: θ = π/2 in quaternion
  // space, dot = 0 exactly, so shortest and as_given keep b; the sheet's formula applies.
  const T s = T(1) / std::sqrt(T(3));
  for (const vec3<T> axis : {vec3<T>{1, 0, 0}, vec3<T>{0, 1, 0}, vec3<T>{0, 0, 1}, vec3<T>{s, s, s}}) {
    const Q b = Q::pure(axis);
    for (int k = 0; k <= 8; ++k) {
      const T t = T(k) / 8;
      const quaternion<LD> ref = sheet_slerp(quaternion<LD>::identity(), unit_ld(ld(b)), t);
      CHECK(dist(slerp(Q::identity(), b, t), ref) <= eps<T>(4));
      CHECK(slerp(Q::identity(), b, t) == slerp(Q::identity(), b, t, arc::as_given));
    }
  }
}

TEMPLATE_TEST_CASE("slerp normalizes its inputs; zero and NaN through try_slerp", "[slerp][edge]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(211);
  LD worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const Q a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const T t = T(g.uniform(-1, 2));
    worst = std::fmax(worst, dist(slerp(T(3) * a, T(0.125) * b, t), ld(slerp(a, b, t))));
    worst = std::fmax(worst, dist(nlerp(T(1e-20) * a, T(7) * b, t), ld(nlerp(a, b, t))));
  }
  std::printf("accuracy slerp non-unit-inputs %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(8));
  const Q a = from_axis_angle(vec3<T>{1, 2, 3}, T(0.7)), b = from_axis_angle(vec3<T>{-1, 0, 1}, T(2.1));
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  // zero inputs: the checked form names the argument; the unchecked form takes the identity
  const auto za = try_slerp(Q::zero(), b, T(0.5));
  REQUIRE_FALSE(za.has_value());
  CHECK(za.error().code == errc::zero_norm);
  CHECK(std::string(za.error().message).find("`a`") != std::string::npos);
  const auto zb = try_slerp(a, Q::zero(), T(0.5));
  CHECK(zb.error().code == errc::zero_norm);
  CHECK(std::string(zb.error().message).find("`b`") != std::string::npos);
  CHECK(slerp(Q::zero(), b, T(0.3)) == slerp(Q::identity(), b, T(0.3)));
  CHECK(nlerp(a, Q::zero(), T(0.3)) == nlerp(a, Q::identity(), T(0.3)));
  CHECK(try_nlerp(Q::zero(), b, T(0.5)).error().code == errc::zero_norm);
  // NaN / infinity
  CHECK(try_slerp(Q::from_wxyz(nan, 0, 0, 0), b, T(0.5)).error().code == errc::non_finite);
  CHECK(try_slerp(a, Q::from_wxyz(1, inf, 0, 0), T(0.5)).error().code == errc::non_finite);
  CHECK(try_slerp(a, b, nan).error().code == errc::non_finite);
  CHECK(try_nlerp(a, b, inf).error().code == errc::non_finite);
  CHECK(has_nan(slerp(Q::from_wxyz(nan, 0, 0, 0), b, T(0.5))));
  CHECK(has_nan(slerp(a, b, nan)));
  CHECK(has_nan(nlerp(a, Q::from_wxyz(1, nan, 0, 0), T(0.5))));
  // the checked forms agree with the unchecked ones
  for (const arc which : all_arcs) {
    CHECK(*try_slerp(a, b, T(0.3), which) == slerp(a, b, T(0.3), which));
    CHECK(*try_nlerp(a, b, T(0.3), which) == nlerp(a, b, T(0.3), which));
  }
}

// ---------------------------------------------------------------- nlerp

TEMPLATE_TEST_CASE("nlerp: same circle and midpoint as slerp, but not constant speed", "[slerp][nlerp]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(212);
  LD worst_mid = 0, worst_arc = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const T t = T(g.uniform(0, 1));
    worst_mid = std::fmax(worst_mid, dist(nlerp(a, b, T(0.5)), ld(slerp(a, b, T(0.5)))));
    // on the shortest geodesic from a to b
    const Q q = nlerp(a, b, t), nb = chosen_end(a, b, arc::shortest);
    worst_arc = std::fmax(worst_arc, std::fabs(qangle(a, q) + qangle(q, nb) - qangle(a, nb)));
    CHECK(nlerp(a, -b, t) == q);
    CHECK(dot(a, q) >= 0);
  }
  std::printf("accuracy slerp nlerp-midpoint-vs-slerp %s: %.3g\n", type_name<T>(), double(worst_mid));
  std::printf("accuracy slerp nlerp-on-geodesic %s: %.3g\n", type_name<T>(), double(worst_arc));
  CHECK(worst_mid <= eps<T>(4));
  CHECK(worst_arc <= eps<T>(16));
  // Speed for a 120° rotation (θ = π/3 in quaternion space), by central differences
  // of the angle from a: nlerp is 1/cos²(θ/2) = 4/3 times faster at t = ½ than at the
  // ends; slerp's speed is the same everywhere.
  const Q a = Q::identity(), b = from_axis_angle(vec3<T>{1, 1, 0}, T(2 * pi_ld / 3));
  const T h = std::is_same<T, float>::value ? T(1e-2) : T(1e-5);
  const auto speed = [&](bool use_nlerp, T t) {  // central at ½, one-sided (second order) at 0
    const auto f = [&](T s) { return use_nlerp ? qangle(a, nlerp(a, b, s)) : qangle(a, slerp(a, b, s)); };
    if (t == 0) return (-3 * f(0) + 4 * f(h) - f(2 * h)) / (2 * h);
    return (f(t + h) - f(t - h)) / (2 * h);
  };
  const LD n_ratio = speed(true, T(0.5)) / speed(true, T(0));
  const LD s_ratio = speed(false, T(0.5)) / speed(false, T(0));
  std::printf("accuracy slerp nlerp-speed-ratio-120deg(4/3 expected) %s: %.6g\n", type_name<T>(), double(n_ratio));
  std::printf("accuracy slerp slerp-speed-ratio-120deg(1 expected) %s: %.6g\n", type_name<T>(), double(s_ratio));
  CHECK(std::fabs(n_ratio - LD(4) / 3) < 2e-3);
  CHECK(std::fabs(s_ratio - 1) < 2e-3);
  CHECK(n_ratio - s_ratio > 0.3);
  // the angle reached at t = ¼ differs visibly: slerp π/12, nlerp atan2(sin θ/4, ¾ + cos θ/4)
  CHECK(std::fabs(qangle(a, slerp(a, b, T(0.25))) - pi_ld / 12) < eps<T>(8));
  CHECK(std::fabs(qangle(a, nlerp(a, b, T(0.25))) - pi_ld / 12) > 0.01);
}

TEMPLATE_TEST_CASE("nlerp of antipodal quaternions: the two-half fallback through the perpendicular", "[slerp][nlerp][edge]",
                   float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(213);
  for (int i = 0; i < 200; ++i) {
    const Q a = g.unit_quaternion<T>(), na = normalized(a);
    const Q p = Q::from_wxyz(-na.x, na.w, -na.z, na.y);
    CHECK(approx_equal(nlerp(a, -a, T(0.5), arc::as_given), p, eps<T>(1)));
    CHECK(approx_equal(nlerp(a, a, T(0.5), arc::longest), p, eps<T>(1)));
    // continuous and unit along the way; through p, ending at −a
    Q prev = nlerp(a, -a, T(0), arc::as_given);
    for (int k = 1; k <= 64; ++k) {
      const Q q = nlerp(a, -a, T(k) / 64, arc::as_given);
      CHECK(unit_error(q) <= eps<T>(2));
      CHECK(qangle(prev, q) < 0.1L);
      prev = q;
    }
    CHECK(prev == -na);
    // the halves are nlerps a → p and p → −a
    CHECK(approx_equal(nlerp(a, -a, T(0.25), arc::as_given), nlerp(na, p, T(0.5), arc::as_given), eps<T>(2)));
    CHECK(approx_equal(nlerp(a, -a, T(0.75), arc::as_given), nlerp(p, -na, T(0.5), arc::as_given), eps<T>(2)));
  }
}

// ---------------------------------------------------------------- squad

namespace {

// A sign-consistent random walk of key rotations, steps of 0.2 .. 1.5 rad.
template <class T> std::vector<quaternion<T>> random_keys(quatkit_test::rng& g, int n) {
  std::vector<quaternion<T>> keys{g.unit_quaternion<T>()};
  for (int i = 1; i < n; ++i)
    keys.push_back(normalized(keys.back() * from_axis_angle(g.unit_vector<T>(), T(g.uniform(0.2, 1.5)))));
  make_sign_consistent(keys.data(), keys.size());
  return keys;
}

// One-sided second-order derivative estimates of a curve at t = 1 (from the left) and t = 0 (from the right).
template <class F, class T> quaternion<LD> left_derivative(F f, T h) {
  return (LD(3) * ld(f(T(1))) - LD(4) * ld(f(T(1) - h)) + ld(f(T(1) - 2 * h))) / (2 * LD(h));
}
template <class F, class T> quaternion<LD> right_derivative(F f, T h) {
  return (LD(-3) * ld(f(T(0))) + LD(4) * ld(f(h)) - ld(f(2 * h))) / (2 * LD(h));
}

// The O(h²) term of the two estimates cancels: (4 D(h) − D(2h)) / 3.
quaternion<LD> richardson(const quaternion<LD>& d_h, const quaternion<LD>& d_2h) { return (LD(4) * d_h - d_2h) / LD(3); }

}  // namespace

TEMPLATE_TEST_CASE("squad passes through its keys and is C1 at the keys", "[slerp][squad]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(214);
  const T h = std::is_same<T, float>::value ? T(1.0 / 64) : T(1.0 / 8192);
  LD worst_key = 0, worst_c1 = 0, slerp_jump = 0;
  for (int s = 0; s < 500; ++s) {
    const std::vector<Q> keys = random_keys<T>(g, 6);
    const std::size_t n = keys.size();
    for (std::size_t i = 0; i + 1 < n; ++i) {
      worst_key = std::fmax(worst_key, dist(squad_keys(keys.data(), n, i, T(0)), ld(keys[i])));
      worst_key = std::fmax(worst_key, dist(squad_keys(keys.data(), n, i, T(1)), ld(keys[i + 1])));
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {  // interior keys: segments i−1 and i meet
      const auto before = [&](T t) { return squad_keys(keys.data(), n, i - 1, t); };
      const auto after = [&](T t) { return squad_keys(keys.data(), n, i, t); };
      const quaternion<LD> dl = richardson(left_derivative(before, h), left_derivative(before, 2 * h));
      const quaternion<LD> dr = richardson(right_derivative(after, h), right_derivative(after, 2 * h));
      worst_c1 = std::fmax(worst_c1, norm_ld(dl - dr) / norm_ld(dr));
      // a chain of slerps is only C⁰: its derivative jumps (shows the test can fail)
      const auto sb = [&](T t) { return slerp(keys[i - 1], keys[i], t); };
      const auto sa = [&](T t) { return slerp(keys[i], keys[i + 1], t); };
      slerp_jump = std::fmax(slerp_jump, norm_ld(left_derivative(sb, h) - right_derivative(sa, h)));
    }
  }
  std::printf("accuracy slerp squad-through-keys %s: %.3g\n", type_name<T>(), double(worst_key));
  std::printf("accuracy slerp squad-C1-derivative-mismatch %s: %.3g\n", type_name<T>(), double(worst_c1));
  CHECK(worst_key <= eps<T>(8));
  CHECK(worst_c1 <= (std::is_same<T, float>::value ? 1e-2 : 1e-7));  // truncation O(h³) + rounding O(ε/h)
  CHECK(slerp_jump > 0.5);
}

TEMPLATE_TEST_CASE("squad reduces to slerp; control points; end conditions; sign handling", "[slerp][squad]", float,
                   double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(215);
  LD worst_red = 0, worst_even = 0;
  for (int i = 0; i < 2000; ++i) {
    const Q a = g.unit_quaternion<T>();
    Q b = g.unit_quaternion<T>();
    if (dot(a, b) < 0) b = -b;
    const T t = T(g.uniform(0, 1));
    // control points equal to the keys: squad is slerp
    worst_red = std::fmax(worst_red, dist(squad(a, b, a, b, t), ld(slerp(a, b, t, arc::as_given))));
    // keys evenly spaced on one great circle: each control point is its key, the curve is slerp
    const vec3<T> u = g.unit_vector<T>();
    const T step = T(g.uniform(0.1, 1.2));
    Q keys[5];
    for (int k = 0; k < 5; ++k) keys[k] = a * from_axis_angle(u, T(k) * step);
    worst_even = std::fmax(worst_even, dist(squad_control_point(keys[1], keys[2], keys[3]), ld(keys[2])));
    worst_even = std::fmax(worst_even, dist(squad_keys(keys, 5, 1, t), ld(slerp(keys[1], keys[2], t))));
  }
  std::printf("accuracy slerp squad-reduces-to-slerp %s: %.3g\n", type_name<T>(), double(worst_red));
  std::printf("accuracy slerp squad-even-keys %s: %.3g\n", type_name<T>(), double(worst_even));
  CHECK(worst_red <= eps<T>(4));
  CHECK(worst_even <= eps<T>(16));
  // end conditions: the end keys are duplicated
  const std::vector<Q> keys = random_keys<T>(g, 4);
  const T t = T(0.3);
  const Q s0 = squad_control_point(keys[0], keys[0], keys[1]), s1 = squad_control_point(keys[0], keys[1], keys[2]);
  CHECK(approx_equal(squad_keys(keys.data(), 4, 0, t), squad(keys[0], keys[1], s0, s1, t), eps<T>(4)));
  const Q s2 = squad_control_point(keys[1], keys[2], keys[3]), s3 = squad_control_point(keys[2], keys[3], keys[3]);
  CHECK(approx_equal(squad_keys(keys.data(), 4, 2, t), squad(keys[2], keys[3], s2, s3, t), eps<T>(4)));
  // the end control point (q_prev = q): q·exp(−log(q⁻¹ q_next)/4)
  CHECK(approx_equal(s0, keys[0] * exp(T(-0.25) * log(conjugate(keys[0]) * keys[1])), eps<T>(8)));
  // the neighbours are sign-aligned first: ±q_prev, ±q_next give the same control point
  CHECK(approx_equal(squad_control_point(-keys[0], keys[1], -keys[2]), s1, eps<T>(2)));
  // signs of keys do not change the rotations; with consistent signs, not the quaternions either
  std::vector<Q> flipped = keys;
  flipped[1] = -flipped[1];
  flipped[3] = -flipped[3];
  for (std::size_t i = 0; i < 3; ++i)
    for (int k = 0; k <= 4; ++k) {
      const T tk = T(k) / 4;
      CHECK(same_rotation(squad_keys(flipped.data(), 4, i, tk), squad_keys(keys.data(), 4, i, tk), eps<T>(8)));
    }
  make_sign_consistent(flipped.data(), flipped.size());
  for (std::size_t i = 0; i < 4; ++i) CHECK(flipped[i] == keys[i]);
  // fallbacks and the checked form
  CHECK(squad_keys<T>(nullptr, 0, 0, t) == Q::identity());
  CHECK(squad_keys(keys.data(), 1, 0, t) == normalized(keys[0]));
  CHECK(squad_keys(keys.data(), 4, 7, t) == squad_keys(keys.data(), 4, 2, t));  // i clamped to the last segment
  CHECK(try_squad_keys<T>(nullptr, 0, 0, t).error().code == errc::empty_input);
  CHECK(try_squad_keys(keys.data(), 1, 0, t).error().code == errc::invalid_argument);
  CHECK(try_squad_keys(keys.data(), 4, 3, t).error().code == errc::invalid_argument);
  CHECK(try_squad_keys(keys.data(), 4, 1, std::numeric_limits<T>::quiet_NaN()).error().code == errc::non_finite);
  std::vector<Q> bad = keys;
  bad[3] = Q::zero();
  CHECK(try_squad_keys(bad.data(), 4, 1, t).error().code == errc::zero_norm);
  CHECK(try_squad_keys(bad.data(), 4, 0, t).has_value());  // keys[3] is not used by segment 0
  bad[3] = Q::from_wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0);
  CHECK(try_squad_keys(bad.data(), 4, 2, t).error().code == errc::non_finite);
  CHECK(*try_squad_keys(keys.data(), 4, 1, t) == squad_keys(keys.data(), 4, 1, t));
  CHECK(try_squad(keys[0], keys[1], Q::zero(), keys[1], t).error().code == errc::zero_norm);
  CHECK(try_squad(keys[0], keys[1], s0, s1, std::numeric_limits<T>::infinity()).error().code == errc::non_finite);
  CHECK(*try_squad(keys[0], keys[1], s0, s1, t) == squad(keys[0], keys[1], s0, s1, t));
  CHECK(try_squad_control_point(keys[0], Q::zero(), keys[1]).error().code == errc::zero_norm);
  CHECK(*try_squad_control_point(keys[0], keys[1], keys[2]) == s1);
}

TEMPLATE_TEST_CASE("slerp and nlerp with |t| near the largest finite value stay finite and unit", "[slerp][edge]", float, double) {
  // Found by tests/fuzz/fuzz_exp_log: (2t − 1)·θ/2 overflowed to ±inf and
  // sin(inf) gave NaN.  Documented fallback: normalized(a), as at t = 0.
  using T = TestType;
  using Q = quaternion<T>;
  const T big = std::numeric_limits<T>::max();
  const Q a = Q::from_wxyz(2, 0, 0, 0), b = Q::from_wxyz(0, 0, T(0.6), T(0.8));
  // a ⊥ b: θ/2 = π/4, so (2t − 1)·θ/2 overflows for |t| > 2·max/π ≈ 0.64·max;
  // below that sin is of a huge finite angle: some unit point on the circle.
  for (T t : {big, -big, big / 4 * 3, -big / 10 * 9, big / 2, -big / 3}) {
    CAPTURE(t);
    if (std::fabs(t) > big / 3 * 2) {
      CHECK(slerp(a, b, t) == Q::identity());
      CHECK(slerp(a, b, t, arc::longest) == Q::identity());
    }
    CHECK(is_unit(slerp(a, b, t)));
    REQUIRE(try_slerp(a, b, t).has_value());
    CHECK(is_unit(*try_slerp(a, b, t)));
    // nlerp: the sum overflowed; the direction of (1 − t)a + tb is kept.
    CHECK(is_unit(nlerp(a, b, t)));
    CHECK(is_unit(nlerp(a, -b, t, arc::longest)));
  }
  // Equal ends: every t gives that end, however large.
  CHECK(slerp(b, b, big) == b);
  // NaN still propagates (the fallback is for finite t only).
  CHECK(has_nan(slerp(a, b, std::numeric_limits<T>::quiet_NaN())));
  CHECK(has_nan(slerp(a, Q::from_wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0), big)));
}

TEMPLATE_TEST_CASE("slerp of ends whose sum has a subnormal norm", "[slerp][edge]", float, double) {
  // Found by tests/fuzz/fuzz_exp_log: 1/‖a + b‖ overflowed for ‖a + b‖ = 1e-317.
  using T = TestType;
  using Q = quaternion<T>;
  const T tiny = std::numeric_limits<T>::denorm_min() * 4096;
  const Q a = Q::from_wxyz(1, tiny, 0, 0), b = Q::from_wxyz(-1, 0, 0, 0);
  for (T t : {T(1e-30), T(0.25), T(0.5), T(0.75)}) {
    CAPTURE(t);
    const Q s = slerp(a, b, t, arc::as_given);
    CHECK(is_unit(s));
    // Nearly antipodal: the path is the great circle through a's own
    // direction of departure, i.e. through ±i at t = ½.
    if (t == T(0.5)) CHECK(std::fabs(std::fabs(s.x) - 1) <= eps<T>(4));
  }
}

TEMPLATE_TEST_CASE("nlerp extrapolated far: no cancellation between the weights 1 − t and t", "[slerp][edge][long_double_reference]", float, double) {
  // Found by tests/fuzz/fuzz_exp_log: for a = b and t near the largest finite
  // value, (1 − t)·a + t·b came out exactly 0 (the perpendicular was returned
  // instead of a), and with arc::longest (ends antipodal) 2t − 1 overflowed to
  // inf and gave NaN.
  using T = TestType;
  using Q = quaternion<T>;
  const T big = std::numeric_limits<T>::max();
  const Q a = normalized(Q::from_wxyz(1, 1, 1, 1));
  for (T t : {big, -big, big / 3, T(1e20), T(-7e6), T(3)}) {
    CAPTURE(t);
    CHECK(nlerp(a, a, t) == a);  // equal ends: every t gives that end
    CHECK(is_unit(nlerp(a, a, t, arc::longest)));
    CHECK(is_unit(nlerp(a, -a, t, arc::as_given)));
  }
  // b close to a, far extrapolation: the direction of a + t(b − a), in long double.
  const Q b = normalized(Q::from_wxyz(1, 1, 1, T(1.001)));
  for (T t : {T(1e3), T(-1e6), big / 8}) {
    CAPTURE(t);
    const long double tl = t;
    const quaternion<long double> exact = normalized(quaternion<long double>::from_wxyz(
        a.w + tl * ((long double)b.w - a.w), a.x + tl * ((long double)b.x - a.x), a.y + tl * ((long double)b.y - a.y),
        a.z + tl * ((long double)b.z - a.z)));
    const Q n = nlerp(a, b, t);
    CHECK(std::fabs(n.w - (T)exact.w) + std::fabs(n.z - (T)exact.z) <= eps<T>(64));
  }
}

TEMPLATE_TEST_CASE("squad with |t| so large that 2t(1 − t) overflows stays unit", "[slerp][squad][edge]", float, double) {
  // Found by tests/wasm/hostile.test.js: the outer slerp got the parameter
  // −inf and returned NaN (try_squad_keys too: t itself is finite).
  using T = TestType;
  using Q = quaternion<T>;
  const T big = std::numeric_limits<T>::max();
  const Q keys[3] = {Q::identity(), normalized(Q::from_wxyz(1, 1, 0, 0)), normalized(Q::from_wxyz(1, 1, 1, 0))};
  for (T t : {big, -big, std::sqrt(big), T(-1e30)}) {
    CAPTURE(t);
    const auto r = try_squad_keys(keys, 3, 1, t);
    REQUIRE(r.has_value());
    CHECK(is_unit(*r));
    CHECK(is_unit(squad(keys[0], keys[1], keys[1], keys[2], t)));
  }
}

TEMPLATE_TEST_CASE("an arc value outside the enum: try_slerp and try_nlerp report it, the unchecked forms take the arc as given",
                   "[slerp][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const Q a = Q::identity(), b = Q::from_wxyz(-1, 0, 0, T(0.5));
  const arc bad = static_cast<arc>(7);
  const result<Q> s = try_slerp(a, b, T(0.25), bad), n = try_nlerp(a, b, T(0.25), bad);
  REQUIRE_FALSE(s.has_value());
  REQUIRE_FALSE(n.has_value());
  CHECK(s.error().code == errc::invalid_argument);
  CHECK(std::string(s.error().message).rfind("slerp: `which`", 0) == 0);
  CHECK(std::string(n.error().message).rfind("nlerp: `which`", 0) == 0);
  CHECK(slerp(a, b, T(0.25), bad) == slerp(a, b, T(0.25), arc::as_given));
  CHECK(nlerp(a, b, T(0.25), bad) == nlerp(a, b, T(0.25), arc::as_given));
}
