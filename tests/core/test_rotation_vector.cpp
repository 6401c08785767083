// Rotation vectors r = θ n̂ ↔ unit quaternions: exact at 0, at tiny angles,
// at and near π, and for huge ‖r‖; checked against long double references.
#include <quatkit/rotation_vector.hpp>

#include <quatkit/axis_angle.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::ld;
using quatkit_test::LD;
using quatkit_test::norm_ld;
using quatkit_test::oblique_axis;
using quatkit_test::pi_ld;
using quatkit_test::sign_free_distance;
using quatkit_test::type_name;

namespace {

// Reference exp map in long double: [cos(θ/2), sin(θ/2) r/θ].  For huge r
// pass the angle `theta` explicitly: the documented result is the rotation by
// the rounded fl(‖r‖), and one ulp of a huge θ is many turns.
template <class T> quaternion<LD> ref_from_rotvec(const vec3<T>& r, LD theta = -1) {
  const vec3<LD> a = ld(r);
  if (theta < 0) theta = norm_ld(a);
  if (theta == 0) return {1, 0, 0, 0};
  const LD k = std::sin(theta / 2) / theta;
  return {std::cos(theta / 2), k * a.x, k * a.y, k * a.z};
}

// Reference log map in long double, w ≥ 0 representative.
template <class T> vec3<LD> ref_to_rotvec(const quaternion<T>& q) {
  LD w = q.w, x = q.x, y = q.y, z = q.z;
  const LD n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n, x /= n, y /= n, z /= n;
  if (w < 0) w = -w, x = -x, y = -y, z = -z;
  const LD s = std::sqrt(x * x + y * y + z * z);
  if (s == 0) return {0, 0, 0};
  const LD f = 2 * std::atan2(s, w) / s;
  return {f * x, f * y, f * z};
}

// Error of a computed rotation vector against the reference rotation vector
// `ref` (any length): the reference is first wrapped into ‖·‖ ≤ π; at
// θ ≈ π both representatives θn̂ and (θ − 2π)n̂ are accepted (they are the
// same rotation and rounding decides between them).  Relative to max(‖ref‖, tiny).
template <class T> LD rotvec_error(const vec3<T>& got, vec3<LD> ref) {
  LD theta = norm_ld(ref);
  const vec3<LD> g = ld(got);
  auto dist = [&](const vec3<LD>& a) { return norm_ld(g - a); };
  if (theta == 0) return norm_ld(g);
  const vec3<LD> unit = ref / theta;
  theta = std::fmod(theta, 2 * pi_ld);
  const LD t1 = theta > pi_ld ? theta - 2 * pi_ld : theta;  // the representative with |t| ≤ π
  const LD t2 = t1 > 0 ? t1 - 2 * pi_ld : t1 + 2 * pi_ld;   // the other one, |t2| ≥ π
  const LD e1 = dist({t1 * unit.x, t1 * unit.y, t1 * unit.z});
  LD e = e1;
  if (std::fabs(std::fabs(t1) - pi_ld) < 1e-3L) e = std::min(e1, dist({t2 * unit.x, t2 * unit.y, t2 * unit.z}));
  return e / std::max(std::fabs(t1), LD(1e-300L));
}

// The basis axes x, y, z (i = 0, 1, 2) and the oblique axis (i = 3).
template <class T> vec3<T> axis_vec(int i) {
  if (i == 0) return {1, 0, 0};
  if (i == 1) return {0, 1, 0};
  if (i == 2) return {0, 0, 1};
  return oblique_axis<T>();
}

}  // namespace

TEMPLATE_TEST_CASE("from_rotation_vector: zero and tiny vectors are exact", "[rotation_vector][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  CHECK(from_rotation_vector(vec3<T>{0, 0, 0}) == Q::identity());
  const Q mz = from_rotation_vector(vec3<T>{-0.0f, 0, -0.0f});
  CHECK(mz == Q::identity());
  CHECK(std::signbit(mz.x));  // ½·(−0) = −0: the sign of a zero component is kept

  // θ = 1e-9, 1e-20, 1e-300 (double), the smallest normal and the smallest
  // subnormal: w = 1 and v = r/2 to full relative precision.
  T tinies[] = {T(1e-9), T(1e-20), std::numeric_limits<T>::min(), std::numeric_limits<T>::denorm_min(),
                std::is_same<T, double>::value ? T(1e-300) : T(1e-38)};
  for (T t : tinies) {
    for (int i = 0; i < 4; ++i) {
      const vec3<T> r = t * axis_vec<T>(i);
      const Q q = from_rotation_vector(r);
      INFO("θ = " << t << ", axis " << i);
      CHECK(q.w == 1);
      // the vector part is r/2 (up to the second-order term, far below ulp here)
      const T tol = t < std::numeric_limits<T>::min() ? T(0) : eps<T>(1);  // subnormal halving is exact
      CHECK(std::fabs(q.x - r.x / 2) <= tol * std::fabs(r.x / 2));
      CHECK(std::fabs(q.y - r.y / 2) <= tol * std::fabs(r.y / 2));
      CHECK(std::fabs(q.z - r.z / 2) <= tol * std::fabs(r.z / 2));
      // and back: the log map recovers r with full relative precision
      const vec3<T> back = to_rotation_vector(q);
      // subnormals carry fewer digits: allow the halving's rounding, one subnormal ulp per component
      const T tol_back = t < std::numeric_limits<T>::min() ? 4 * std::numeric_limits<T>::denorm_min() : eps<T>(4) * norm(r);
      CHECK(norm(back - r) <= tol_back);
    }
  }
  // 1e-9 rad about x, as in the brief: [1, (5e-10, 0, 0)]
  const Q q9 = from_rotation_vector(vec3<T>{T(1e-9), 0, 0});
  CHECK(q9.w == 1);
  CHECK(q9.x == Approx(T(5e-10)).epsilon(eps<T>(2)));
}

TEMPLATE_TEST_CASE("to_rotation_vector: identity, −q, non-unit q", "[rotation_vector][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  CHECK(to_rotation_vector(Q::identity()) == vec3<T>{0, 0, 0});
  CHECK(to_rotation_vector(-Q::identity()) == vec3<T>{0, 0, 0});
  CHECK(to_rotation_vector(Q::from_wxyz(7, 0, 0, 0)) == vec3<T>{0, 0, 0});
  quatkit_test::rng g(11);
  for (int i = 0; i < 1000; ++i) {
    const Q q = g.unit_quaternion<T>();
    const vec3<T> r = to_rotation_vector(q);
    CHECK(to_rotation_vector(-q) == r);  // bit-identical: the same canonical representative
    CHECK(norm(r) <= T(3.14159265358979323846L) * (1 + eps<T>(2)));
    const T k = static_cast<T>(g.uniform(1e-3, 1e3));
    CHECK(norm(to_rotation_vector(k * q) - r) <= eps<T>(8) * std::max(norm(r), T(1)));  // norm does not matter
  }
}

TEMPLATE_TEST_CASE("rotation vectors at 180°: each axis and an oblique one", "[rotation_vector][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T pi = static_cast<T>(pi_ld);
  for (int i = 0; i < 4; ++i) {
    INFO("axis " << i);
    const vec3<T> n = axis_vec<T>(i);
    // exact 180° quaternions [0, n]: r = π n, and [0, −n] gives the same r (canonical sign)
    const Q half_turn = Q::from_scalar_vector(0, n);
    const vec3<T> r = to_rotation_vector(half_turn);
    CHECK(norm(r - pi * n) <= eps<T>(4) * pi);
    const vec3<T> r_neg = to_rotation_vector(-half_turn);
    CHECK(r_neg == r);
    // from π n: the quaternion of the half turn (w = cos(π/2) in T, ≈ 0)
    const Q q = from_rotation_vector(pi * n);
    CHECK(std::fabs(q.w) <= eps<T>(1));
    CHECK(same_rotation(q, half_turn, eps<T>(2)));
    CHECK(rotvec_error(to_rotation_vector(q), ref_to_rotvec(q)) <= eps<T>(4));
  }
  // π − 1e-9 (double) / the largest T below π (float): well conditioned through atan2
  for (int i = 0; i < 4; ++i) {
    const T theta = std::is_same<T, double>::value ? T(pi_ld - 1e-9L) : std::nextafter(pi, T(0));
    REQUIRE(static_cast<LD>(theta) < pi_ld);
    const vec3<T> n = axis_vec<T>(i);
    const vec3<T> r = theta * n;
    const vec3<T> back = to_rotation_vector(from_rotation_vector(r));
    INFO("axis " << i << ", θ = " << theta);
    CHECK(norm(back - r) <= eps<T>(8) * pi);
    CHECK(std::fabs(norm(back) - theta) <= eps<T>(8) * pi);
  }
  // beyond π the log returns the shorter equivalent: 3π/2 n̂ → −π/2 n̂
  const vec3<T> n = axis_vec<T>(3);
  const vec3<T> back = to_rotation_vector(from_rotation_vector((3 * pi / 2) * n));
  CHECK(norm(back + (pi / 2) * n) <= eps<T>(8) * pi);
}

TEMPLATE_TEST_CASE("from_rotation_vector: huge angles, any size", "[rotation_vector][edge]", float, double) {
  using T = TestType;
  const T big[] = {T(1e3), T(1e6), T(1e15), T(1e30), std::numeric_limits<T>::max() / 2};
  for (T t : big) {
    for (int i = 0; i < 4; ++i) {
      const vec3<T> r = t * axis_vec<T>(i);
      const quaternion<T> q = from_rotation_vector(r);
      INFO("‖r‖ = " << t << ", axis " << i);
      CHECK(is_finite(q));
      CHECK(is_unit(q, eps<T>(4)));
      CHECK(sign_free_distance(q, ref_from_rotvec(r, static_cast<LD>(norm(r)))) <= eps<T>(4));
    }
  }
}

TEMPLATE_TEST_CASE("from_rotation_vector agrees with axis-angle and the long double reference", "[rotation_vector]", float,
                   double) {
  using T = TestType;
  quatkit_test::rng g(2024);
  LD worst = 0, worst_scaled = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const vec3<T> n = g.unit_vector<T>();
    // ‖r‖ ≤ π: the range of to_rotation_vector
    const vec3<T> r = static_cast<T>(g.uniform(0, 3.141592653589793)) * n;
    const quaternion<T> q = from_rotation_vector(r);
    worst = std::max(worst, sign_free_distance(q, ref_from_rotvec(r)));
    CHECK(is_unit(q, eps<T>(4)));
    CHECK(same_rotation(q, from_axis_angle(r, norm(r)), eps<T>(4)));  // the sheet's Rot_[θ, n]
    // up to 20 rad: the rounding of ‖r‖ (≈ 1 ulp of θ) grows with θ, so the
    // error is measured relative to 1 + θ
    const vec3<T> rb = static_cast<T>(g.uniform(0, 20)) * n;
    const quaternion<T> qb = from_rotation_vector(rb);
    worst_scaled = std::max(worst_scaled, sign_free_distance(qb, ref_from_rotvec(rb)) / (1 + norm_ld(ld(rb))));
    CHECK(same_rotation(qb, from_axis_angle(rb, norm(rb)), eps<T>(8)));
  }
  CHECK(worst <= eps<T>(4));
  CHECK(worst_scaled <= eps<T>(2));
  std::printf("accuracy rotation_vector exp_vs_longdouble %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
  std::printf("accuracy rotation_vector exp_vs_longdouble_per_1plus_theta %s: %.3g\n", type_name<T>(),
              static_cast<double>(worst_scaled));
}

TEMPLATE_TEST_CASE("to_rotation_vector agrees with the long double reference", "[rotation_vector]", float, double) {
  using T = TestType;
  quatkit_test::rng g(99);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q = g.any_quaternion<T>();
    if (norm(q) < T(1e-3)) continue;
    worst = std::max(worst, rotvec_error(to_rotation_vector(q), ref_to_rotvec(q)));
  }
  CHECK(worst <= eps<T>(4));
  std::printf("accuracy rotation_vector log_vs_longdouble %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("round trips r → q → r: near 0, random, near π", "[rotation_vector]", float, double) {
  using T = TestType;
  quatkit_test::rng g(5);
  LD worst_0 = 0, worst_rand = 0, worst_pi = 0, worst_q = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const vec3<T> n = g.unit_vector<T>();
    // near 0: θ log-uniform in [1e-12, 1e-2]
    const vec3<T> r0 = static_cast<T>(std::pow(10.0, g.uniform(-12, -2))) * n;
    worst_0 = std::max(worst_0, rotvec_error(to_rotation_vector(from_rotation_vector(r0)), ld(r0)));
    // random: uniform in the ball of radius π
    const vec3<T> rr = static_cast<T>(3.141592653589793 * std::cbrt(g.uniform())) * n;
    worst_rand = std::max(worst_rand, rotvec_error(to_rotation_vector(from_rotation_vector(rr)), ld(rr)));
    // near π: θ = π − δ, δ log-uniform in [1e-12, 1e-2] (in float, δ below ulp rounds to π ± ulp)
    const vec3<T> rp = static_cast<T>(pi_ld - std::pow(10.0L, static_cast<LD>(g.uniform(-12, -2)))) * n;
    worst_pi = std::max(worst_pi, rotvec_error(to_rotation_vector(from_rotation_vector(rp)), ld(rp)));
    // q → r → q, up to sign
    const quaternion<T> q = g.unit_quaternion<T>();
    const quaternion<T> back = from_rotation_vector(to_rotation_vector(q));
    worst_q = std::max(worst_q, sign_free_distance(back, q));
  }
  CHECK(worst_0 <= eps<T>(4));
  CHECK(worst_rand <= eps<T>(4));
  CHECK(worst_pi <= eps<T>(4));
  CHECK(worst_q <= eps<T>(4));
  std::printf("accuracy rotation_vector roundtrip_near0 %s: %.3g\n", type_name<T>(), static_cast<double>(worst_0));
  std::printf("accuracy rotation_vector roundtrip_random %s: %.3g\n", type_name<T>(), static_cast<double>(worst_rand));
  std::printf("accuracy rotation_vector roundtrip_nearpi %s: %.3g\n", type_name<T>(), static_cast<double>(worst_pi));
  std::printf("accuracy rotation_vector roundtrip_q %s: %.3g\n", type_name<T>(), static_cast<double>(worst_q));
}

TEMPLATE_TEST_CASE("rotation vectors: checked forms and non-finite input", "[rotation_vector][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  // unchecked: NaN/inf propagate
  CHECK(std::isnan(from_rotation_vector(vec3<T>{nan, 0, 0}).w));
  CHECK(std::isnan(from_rotation_vector(vec3<T>{0, inf, 0}).w));
  CHECK(std::isnan(to_rotation_vector(Q::from_wxyz(nan, 0, 0, 0)).x));
  CHECK(std::isnan(to_rotation_vector(Q::from_wxyz(1, inf, 0, 0)).x));
  // unchecked zero quaternion: documented fallback r = 0
  CHECK(to_rotation_vector(Q::zero()) == vec3<T>{0, 0, 0});
  // checked
  const auto e1 = try_from_rotation_vector(vec3<T>{0, 0, nan});
  REQUIRE_FALSE(e1.has_value());
  CHECK(e1.error().code == errc::non_finite);
  CHECK(std::string(e1.error().message).find("from_rotation_vector") != std::string::npos);
  CHECK(try_from_rotation_vector(vec3<T>{-inf, 0, 0}).error().code == errc::non_finite);
  const vec3<T> r{T(0.1), T(-0.2), T(0.3)};
  REQUIRE(try_from_rotation_vector(r).has_value());
  CHECK(*try_from_rotation_vector(r) == from_rotation_vector(r));
  const auto e2 = try_to_rotation_vector(Q::zero());
  REQUIRE_FALSE(e2.has_value());
  CHECK(e2.error().code == errc::zero_norm);
  CHECK(std::string(e2.error().message).find("`q`") != std::string::npos);
  CHECK(try_to_rotation_vector(Q::from_wxyz(0, 0, nan, 0)).error().code == errc::non_finite);
  CHECK(try_to_rotation_vector(Q::from_wxyz(inf, 0, 0, 0)).error().code == errc::non_finite);
  const Q q = from_rotation_vector(r);
  REQUIRE(try_to_rotation_vector(q).has_value());
  CHECK(*try_to_rotation_vector(q) == to_rotation_vector(q));
  // a tiny but non-zero quaternion is a valid rotation
  const T tiny = std::numeric_limits<T>::denorm_min();
  REQUIRE(try_to_rotation_vector(Q::from_wxyz(0, tiny, 0, 0)).has_value());
  CHECK(norm(*try_to_rotation_vector(Q::from_wxyz(0, tiny, 0, 0)) - vec3<T>{static_cast<T>(pi_ld), 0, 0}) <= eps<T>(4));
}

TEMPLATE_TEST_CASE("from_rotation_vector: a vector whose length overflows", "[rotation_vector][edge]", float, double) {
  // Found by tests/fuzz/fuzz_exp_log: (max, 0, max) has ‖r‖ = √2·max = inf,
  // and r/inf, sin(inf) gave NaN.  The half angle ‖r/2‖ is finite: use it.
  using T = TestType;
  const T big = std::numeric_limits<T>::max();
  for (const vec3<T>& r : {vec3<T>{big, 0, big}, vec3<T>{big, -big, big}, vec3<T>{-big, big / 2, 0}}) {
    CAPTURE(r.x, r.y, r.z);
    const quaternion<T> q = from_rotation_vector(r);
    CHECK(is_unit(q));
    // About the axis r/‖r‖ (the angle, ‖r‖ mod 4π, is whatever the rounded ‖r‖/2 dictates).
    const vec3<T> axis = normalized(vec3<T>{r.x / 4, r.y / 4, r.z / 4});
    const vec3<T> v = q.vector();
    const T s = norm(v);
    REQUIRE(s > 0);
    CHECK(norm(cross(v / s, axis)) <= eps<T>(8));
  }
}
