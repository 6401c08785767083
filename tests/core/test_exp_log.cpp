// exp, log and pow of general quaternions (exp_log.hpp), float and double.
// References: the power series Σ qⁿ/n! and the closed forms in long double.
#include <quatkit/exp_log.hpp>

#include <quatkit/axis_angle.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <type_traits>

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
using quatkit_test::pi_ld;
using quatkit_test::type_name;

namespace {

// exp by its defining power series, in long double (‖q‖ ≤ 4: 60 terms are plenty).
quaternion<LD> exp_series(const quaternion<LD>& q) {
  quaternion<LD> sum = quaternion<LD>::identity(), term = sum;
  for (int n = 1; n < 60; ++n) {
    term = (term * q) / LD(n);
    sum += term;
  }
  return sum;
}

// The closed-form logarithm in long double (reference precision), v ≠ 0.
quaternion<LD> log_ld(const quaternion<LD>& q) {
  const LD th = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
  const LD n = std::sqrt(q.w * q.w + th * th);
  const LD k = std::atan2(th, q.w) / th;
  return {std::log(n), k * q.x, k * q.y, k * q.z};
}

// A unit oblique axis (1, 2, 3)/√14 (reference.hpp's oblique_axis is (1, −2, 3)/√14).
template <class T> vec3<T> axis_123() {
  const T n = std::sqrt(T(14));
  return {T(1) / n, T(2) / n, T(3) / n};
}

}  // namespace

TEMPLATE_TEST_CASE("exp matches the power series sum of q^n/n! for general quaternions", "[exp_log][long_double_reference]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(101);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q q = g.any_quaternion<T>(1.5);
    const quaternion<LD> ref = exp_series(ld(q));
    const LD err = dist(exp(q), ref) / std::sqrt(squared_norm(ref));
    worst = std::fmax(worst, err);
  }
  std::printf("accuracy exp_log exp-vs-series %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(4));
}

TEMPLATE_TEST_CASE("exp: named values", "[exp_log]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  const T pi = T(pi_ld);
  CHECK(exp(Q::zero()) == Q::identity());  // exactly: the series branch at θ = 0
  CHECK(exp(Q::from_wxyz(T(0.75), 0, 0, 0)) == Q::from_wxyz(std::exp(T(0.75)), 0, 0, 0));
  CHECK(approx_equal(exp(Q::pure({pi / 2, 0, 0})), Q::from_wxyz(0, 1, 0, 0), eps<T>(2)));
  CHECK(approx_equal(exp(Q::pure({0, 0, pi})), Q::from_wxyz(-1, 0, 0, 0), eps<T>(2)));
  // exp of a pure quaternion (α/2) u is the rotation by α about u (sheet §5)
  quatkit_test::rng g(102);
  for (int i = 0; i < 1000; ++i) {
    const vec3<T> u = g.unit_vector<T>();
    const T alpha = T(g.uniform(-6, 6));
    CHECK(approx_equal(exp(Q::pure((alpha / 2) * u)), from_axis_angle(u, alpha), eps<T>(4)));
  }
  // e^[w, v] = e^w e^[0, v]: the scalar part only scales
  const Q p = Q::from_wxyz(T(-1.25), T(0.3), T(-0.2), T(0.9));
  CHECK(approx_equal(exp(p), std::exp(p.w) * exp(Q::pure(p.vector())), eps<T>(4)));
}

TEMPLATE_TEST_CASE("exp and log invert each other", "[exp_log]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(103);
  LD worst_el = 0, worst_le = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    // exp(log q) = q for any non-zero q, across scales
    const T scale = T(std::pow(10.0, g.uniform(-8, 8)));
    const Q q = scale * g.any_quaternion<T>(2);
    const Q r = exp(log(q));
    // ln‖q‖ is rounded to ~1 ulp of itself, so exp(log q) can be no closer than
    // ~ε·|ln‖q‖| relative: measure in units of (1 + |ln‖q‖|).
    const LD nq = std::sqrt(squared_norm(ld(q)));
    worst_el = std::fmax(worst_el, dist(r, ld(q)) / nq / (1 + std::fabs(std::log(nq))));
    // log(exp p) = p for ‖v‖ < π (the principal branch); 0.9π keeps log well conditioned
    const vec3<T> v = T(g.uniform(0, 0.9 * 3.14159265358979)) * g.unit_vector<T>();
    const Q p = Q::from_scalar_vector(T(g.uniform(-3, 3)), v);
    const Q back = log(exp(p));
    worst_le = std::fmax(worst_le, dist(back, ld(p)) / std::fmax(LD(1), std::sqrt(squared_norm(ld(p)))));
  }
  std::printf("accuracy exp_log exp(log(q))-q %s: %.3g\n", type_name<T>(), double(worst_el));
  std::printf("accuracy exp_log log(exp(p))-p %s: %.3g\n", type_name<T>(), double(worst_le));
  CHECK(worst_el <= eps<T>(8));
  CHECK(worst_le <= eps<T>(8));
}

TEMPLATE_TEST_CASE("log matches the closed form in long double", "[exp_log]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(104);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q q = g.any_quaternion<T>(3);
    if (q.x == 0 && q.y == 0 && q.z == 0) continue;
    const quaternion<LD> ref = log_ld(ld(q));
    worst = std::fmax(worst, dist(log(q), ref) / std::fmax(LD(1), std::sqrt(squared_norm(ref))));
  }
  std::printf("accuracy exp_log log-vs-closed-form %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(4));
  // log of a unit quaternion is the half rotation vector [0, (α/2) u]
  for (int i = 0; i < 1000; ++i) {
    const vec3<T> u = g.unit_vector<T>();
    const T alpha = T(g.uniform(0.01, 6.2));
    const Q l = log(from_axis_angle(u, alpha));
    CHECK(std::fabs(l.w) <= eps<T>(2));
    CHECK(norm(l.vector() - (alpha / 2) * u) <= eps<T>(16));
  }
}

TEMPLATE_TEST_CASE("exp and log at small angles: 1e-9 rad and far below", "[exp_log][edge]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(105);
  // A sweep of ‖v‖ over 1e-300 (float: 1e-37) .. 1, across the series cutoff:
  // every component relative to its long double reference.
  const double lo = std::is_same<T, float>::value ? -37 : -300;
  LD worst_exp = 0, worst_log = 0;
  for (int i = 0; i < 4000; ++i) {
    const T th = T(std::pow(10.0, g.uniform(lo, 0)));
    const vec3<T> u = g.unit_vector<T>();
    const Q p = Q::pure(th * u);
    const LD tl = std::sqrt(LD(p.x) * p.x + LD(p.y) * p.y + LD(p.z) * p.z);
    const LD k = std::sin(tl) / tl;
    const Q e = exp(p);
    worst_exp = std::fmax(worst_exp, std::fabs(e.w - std::cos(tl)));
    worst_exp = std::fmax(worst_exp, std::fabs(e.x - k * p.x) / std::fabs(tl));
    worst_exp = std::fmax(worst_exp, std::fabs(e.z - k * p.z) / std::fabs(tl));
    // log of [1, v] (w = 1, tiny v): vector part atan(θ)/θ · v, relative
    const Q q = Q::from_scalar_vector(1, th * u);
    const quaternion<LD> lr = log_ld(ld(q));
    const Q l = log(q);
    worst_log = std::fmax(worst_log, std::fabs(l.x - lr.x) / std::fabs(tl));
    worst_log = std::fmax(worst_log, std::fabs(l.y - lr.y) / std::fabs(tl));
    worst_log = std::fmax(worst_log, std::fabs(l.w - lr.w));
  }
  std::printf("accuracy exp_log small-angle-exp %s: %.3g\n", type_name<T>(), double(worst_exp));
  std::printf("accuracy exp_log small-angle-log %s: %.3g\n", type_name<T>(), double(worst_log));
  CHECK(worst_exp <= eps<T>(2));
  CHECK(worst_log <= eps<T>(2));
  // Named: 1e-9 rad and 1e-300 rad (float: 1e-30) about an oblique axis
  const vec3<T> u = axis_123<T>();
  for (const T th : {T(1e-9), std::is_same<T, float>::value ? T(1e-30) : T(1e-300)}) {
    const Q e = exp(Q::pure(th * u));
    CHECK(e.w == 1);
    CHECK(e.x == Approx(th * u.x).epsilon(eps<T>(2)));
    CHECK(e.y == Approx(th * u.y).epsilon(eps<T>(2)));
    const Q l = log(e);
    CHECK(l.w == 0);
    CHECK(l.x == Approx(th * u.x).epsilon(eps<T>(2)));
    CHECK(l.z == Approx(th * u.z).epsilon(eps<T>(2)));
    CHECK_FALSE(has_nan(log(Q::from_wxyz(-1, th, 0, 0))));
  }
  // Denormal vector parts, and a tiny w (the series divides by w, never by ~0)
  const T dn = std::numeric_limits<T>::denorm_min();
  CHECK(exp(Q::pure({dn, 0, 0})) == Q::from_wxyz(1, dn, 0, 0));
  CHECK(log(Q::from_wxyz(1, dn, 0, 0)) == Q::from_wxyz(0, dn, 0, 0));
  const Q tiny_w = log(Q::from_wxyz(dn, 0, 0, 0));
  CHECK(tiny_w.x == 0);
  CHECK(tiny_w.w == Approx(std::log(LD(dn))).epsilon(eps<T>(2)));
}

TEMPLATE_TEST_CASE("log of negative reals, zero, NaN; try_log", "[exp_log][edge]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  const T pi = T(pi_ld);
  // Negative real: the documented axis i
  CHECK(log(Q::from_wxyz(-1, 0, 0, 0)) == Q::from_wxyz(0, pi, 0, 0));
  const Q l2 = log(Q::from_wxyz(-2, 0, 0, 0));
  CHECK(l2.w == Approx(std::log(T(2))).epsilon(eps<T>(1)));
  CHECK(l2.x == pi);
  CHECK(l2.y == 0);
  CHECK(approx_equal(exp(l2), Q::from_wxyz(-2, 0, 0, 0), eps<T>(4)));
  CHECK(approx_equal(exp(log(Q::from_wxyz(-3, 0, -0.0, 0))), Q::from_wxyz(-3, 0, 0, 0), eps<T>(8)));
  // Just off the negative real axis the logarithm follows v's own direction
  const Q off = log(Q::from_wxyz(-1, 0, T(1e-6), 0));
  CHECK(off.y == Approx(std::atan2(T(1e-6), T(-1))).epsilon(eps<T>(4)));
  CHECK(off.x == 0);
  // Positive reals: log is real
  CHECK(log(Q::from_wxyz(1, 0, 0, 0)) == Q::zero());
  CHECK(log(Q::from_wxyz(T(2.5), 0, 0, 0)) == Q::from_wxyz(std::log(T(2.5)), 0, 0, 0));
  // Zero: checked form reports, unchecked form returns the finite fallback
  const auto z = try_log(Q::zero());
  REQUIRE_FALSE(z.has_value());
  CHECK(z.error().code == errc::zero_norm);
  CHECK(std::string(z.error().message).find("log") != std::string::npos);
  CHECK(log(Q::zero()) == Q::from_wxyz(std::numeric_limits<T>::lowest(), 0, 0, 0));
  CHECK(is_finite(log(Q::zero())));
  CHECK(exp(log(Q::zero())) == Q::zero());
  // NaN / infinity
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  CHECK(try_log(Q::from_wxyz(nan, 0, 0, 0)).error().code == errc::non_finite);
  CHECK(try_log(Q::from_wxyz(1, inf, 0, 0)).error().code == errc::non_finite);
  CHECK(has_nan(log(Q::from_wxyz(1, nan, 0, 0))));
  CHECK(has_nan(log(Q::from_wxyz(nan, 0, 0, 0))));
  // The checked form agrees with the unchecked one on valid input
  const Q q = Q::from_wxyz(T(0.3), T(-1.2), T(0.4), T(2.0));
  REQUIRE(try_log(q).has_value());
  CHECK(*try_log(q) == log(q));
}

TEMPLATE_TEST_CASE("exp overflow gives infinities, never NaN; try_exp", "[exp_log][edge]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const T huge_w = std::is_same<T, float>::value ? T(200) : T(1000);
  CHECK(exp(Q::from_wxyz(huge_w, 0, 0, 0)) == Q::from_wxyz(inf, 0, 0, 0));
  const Q e1 = exp(Q::from_wxyz(huge_w, T(1), 0, T(-2)));
  CHECK_FALSE(has_nan(e1));
  CHECK(e1.w == -inf);  // cos √5 < 0
  CHECK(e1.x == inf);
  CHECK(e1.y == 0);
  CHECK(e1.z == -inf);
  CHECK(exp(Q::from_wxyz(inf, 0, 0, 0)) == Q::from_wxyz(inf, 0, 0, 0));
  CHECK(exp(Q::from_wxyz(-huge_w, 1, 2, 3)) == Q::zero());
  // Just past the overflow of e^w, components that fit stay finite and right
  const T w = std::log(std::numeric_limits<T>::max()) + T(0.5);
  const T theta = T(pi_ld / 2) - T(0.01);  // cos θ ≈ 0.01: e^w cos θ is representable
  const Q e2 = exp(Q::from_wxyz(w, theta, 0, 0));
  CHECK(std::isfinite(e2.w));
  CHECK(e2.x == inf);
  CHECK(e2.y == 0);
  if (std::numeric_limits<LD>::max_exponent > std::numeric_limits<T>::max_exponent) {
    const LD ref = std::exp(LD(w)) * std::cos(LD(theta));
    CHECK(std::fabs(e2.w - ref) <= 8 * std::numeric_limits<T>::epsilon() * ref);
  }
  // The checked form promises a finite result
  CHECK(try_exp(Q::from_wxyz(huge_w, 0, 0, 0)).error().code == errc::non_finite);
  CHECK(try_exp(Q::from_wxyz(w, theta, 0, 0)).error().code == errc::non_finite);
  CHECK(try_exp(Q::from_wxyz(nan, 0, 0, 0)).error().code == errc::non_finite);
  CHECK(try_exp(Q::from_wxyz(0, inf, 0, 0)).error().code == errc::non_finite);
  const T big = std::numeric_limits<T>::max();
  CHECK(try_exp(Q::from_wxyz(0, big, big, 0)).error().code == errc::invalid_argument);
  CHECK(exp(Q::from_wxyz(0, big, big, 0)) == Q::identity());  // documented fallback for ‖v‖ overflow
  CHECK(has_nan(exp(Q::from_wxyz(nan, 1, 0, 0))));
  const Q ok = Q::from_wxyz(T(0.5), T(1), T(-1), T(0.25));
  REQUIRE(try_exp(ok).has_value());
  CHECK(*try_exp(ok) == exp(ok));
}

TEMPLATE_TEST_CASE("pow: exponent identities and rotation by t times the angle", "[exp_log]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng g(106);
  LD worst_rot = 0, worst_add = 0, worst_half = 0, worst_int = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q q = g.any_quaternion<T>(2);
    CHECK(pow(q, T(0)) == Q::identity());
    CHECK(pow(q, T(1)) == q);
    // pow(q, ½)² = q and integer powers are repeated products (any non-zero q)
    const Q h = pow(q, T(0.5));
    const LD nq = std::sqrt(squared_norm(ld(q)));
    worst_half = std::fmax(worst_half, dist(h * h, ld(q)) / nq);
    worst_int = std::fmax(worst_int, dist(pow(q, T(3)), ld(q) * ld(q) * ld(q)) / (nq * nq * nq));
    worst_int = std::fmax(worst_int, dist(pow(q, T(-1)), ld(inverse(q))) * nq);
    // Unit q = [cos(α/2), sin(α/2) u], α ∈ [0, 1.9π]: qᵗ is the rotation by tα about u
    const vec3<T> u = g.unit_vector<T>();
    const T alpha = T(g.uniform(0, 1.9 * 3.14159265358979));
    const Q r = from_axis_angle(u, alpha);
    const T t = T(g.uniform(-3, 3));
    const LD half = LD(t) * LD(alpha) / 2;
    const quaternion<LD> ref{std::cos(half), std::sin(half) * u.x, std::sin(half) * u.y, std::sin(half) * u.z};
    worst_rot = std::fmax(worst_rot, dist(pow(r, t), ref) / (1 + std::fabs(t)));
    // pow(q, a)·pow(q, b) = pow(q, a + b) for unit q
    const T a = T(g.uniform(-2, 2)), b = T(g.uniform(-2, 2));
    worst_add = std::fmax(worst_add, dist(pow(r, a) * pow(r, b), ld(pow(r, a + b))));
  }
  std::printf("accuracy exp_log pow-rotation %s: %.3g\n", type_name<T>(), double(worst_rot));
  std::printf("accuracy exp_log pow(a)pow(b)-pow(a+b) %s: %.3g\n", type_name<T>(), double(worst_add));
  std::printf("accuracy exp_log pow(q,0.5)^2-q %s: %.3g\n", type_name<T>(), double(worst_half));
  std::printf("accuracy exp_log pow-integer %s: %.3g\n", type_name<T>(), double(worst_int));
  CHECK(worst_rot <= eps<T>(8));
  CHECK(worst_add <= eps<T>(16));
  CHECK(worst_half <= eps<T>(8));
  CHECK(worst_int <= eps<T>(16));
}

TEMPLATE_TEST_CASE("pow: zero, negative reals, overflow; try_pow", "[exp_log][edge]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  // Zero follows log's fallback: 0⁰ = 1, 0ᵗ = 0 for t > 0, overflow for t < 0, never NaN
  CHECK(pow(Q::zero(), T(0)) == Q::identity());
  CHECK(pow(Q::zero(), T(0.5)) == Q::zero());
  CHECK(pow(Q::zero(), T(3)) == Q::zero());
  CHECK(pow(Q::zero(), T(-1)) == Q::from_wxyz(inf, 0, 0, 0));
  // −1 = [cos π, sin π · i]: the square root is i (log's documented axis)
  CHECK(approx_equal(pow(Q::from_wxyz(-1, 0, 0, 0), T(0.5)), Q::from_wxyz(0, 1, 0, 0), eps<T>(2)));
  // A 180° rotation about z to the power ½ is 90° about z
  CHECK(approx_equal(pow(Q::from_wxyz(0, 0, 0, 1), T(0.5)), from_axis_angle(vec3<T>{0, 0, 1}, T(pi_ld / 2)), eps<T>(2)));
  // |t|·angle overflowing drops the rotation part (documented fallback): finite, no NaN
  const Q r = from_axis_angle(vec3<T>{0, 1, 0}, T(6));  // log r = [0, (0, 3, 0)]: 3·max overflows
  const Q big_t = pow(r, std::numeric_limits<T>::max());
  CHECK_FALSE(has_nan(big_t));
  CHECK(big_t.x == 0);
  CHECK(big_t.y == 0);
  CHECK(try_pow(r, std::numeric_limits<T>::max()).error().code == errc::invalid_argument);
  // Checked form
  CHECK(try_pow(Q::zero(), T(0.5)).error().code == errc::zero_norm);
  CHECK(try_pow(Q::zero(), T(0)).error().code == errc::zero_norm);
  CHECK(try_pow(r, nan).error().code == errc::non_finite);
  CHECK(try_pow(Q::from_wxyz(nan, 0, 0, 0), T(2)).error().code == errc::non_finite);
  CHECK(try_pow(Q::from_wxyz(4, 0, 0, 0), T(1000)).error().code == errc::non_finite);  // overflow
  CHECK(pow(Q::from_wxyz(4, 0, 0, 0), T(1000)) == Q::from_wxyz(inf, 0, 0, 0));
  CHECK(*try_pow(r, T(0.3)) == pow(r, T(0.3)));
  CHECK(*try_pow(r, T(1)) == r);
  CHECK(*try_pow(r, T(0)) == Q::identity());
  CHECK(has_nan(pow(r, nan)));
}

TEMPLATE_TEST_CASE("log of a quaternion with a subnormal vector part: the axis keeps full precision", "[exp_log][edge]",
                   float, double) {
  // Found by tests/fuzz/fuzz_exp_log: v/θ with a subnormal θ (only a few
  // significant bits) gave an axis off unit length, |log q| beyond π.
  using T = TestType;
  using Q = quaternion<T>;
  const T d = std::numeric_limits<T>::denorm_min();
  for (const Q& q : {Q::from_wxyz(-2, 0, 4 * d, 6815744 * d), Q::from_wxyz(-1, 3 * d, 5 * d, 7 * d),
                     Q::from_wxyz(0, d, d, 0), Q::from_wxyz(T(0.5), 0, 0, 1024 * d)}) {
    CAPTURE(q.w, q.x, q.y, q.z);
    const Q l = log(q);
    const T angle = norm(l.vector());
    CHECK(angle <= quatkit_test::pi<T> * (1 + eps<T>(2)));
    CHECK(std::fabs(angle - std::atan2(norm(q.vector()), q.w)) <= eps<T>(4));
    const Q back = exp(l);
    CHECK(std::fabs(back.w - q.w) <= eps<T>(8) * norm(q));
  }
}

TEMPLATE_TEST_CASE("log of a quaternion whose norm overflows", "[exp_log][edge]", float, double) {
  // Found by tests/fuzz/fuzz_exp_log: (2.25, 0, −0.97·max, −max) has ‖q‖ ≈
  // 1.39·max = inf, which gave ln ‖q‖ = inf and the vector part v/inf = 0.
  using T = TestType;
  using Q = quaternion<T>;
  const T big = std::numeric_limits<T>::max();
  const T ln_big = std::log(big);
  for (const Q& q : {Q::from_wxyz(T(2.25), 0, -big / 32 * 31, -big), Q::from_wxyz(big, big, big, big),
                     Q::from_wxyz(-big, 0, big, 0), Q::from_wxyz(0, big, 0, big)}) {
    CAPTURE(q.w, q.x, q.y, q.z);
    const Q l = log(q);
    REQUIRE(is_finite(l));
    // ‖q‖ / max ∈ (1, 2]: ln ‖q‖ − ln max ∈ (0, ln 2].
    CHECK(l.w > ln_big);
    CHECK(l.w <= ln_big + T(0.6932));
    // The angle of q to the real axis, along the direction of v.
    const T scale = std::ldexp(T(1), -std::ilogb(big));
    const vec3<T> v{q.x * scale, q.y * scale, q.z * scale};
    const T phi = std::atan2(norm(v), q.w * scale);
    CHECK(std::fabs(norm(l.vector()) - phi) <= eps<T>(4));
    CHECK(norm(cross(l.vector() / norm(l.vector()), v / norm(v))) <= eps<T>(4));
    REQUIRE(try_log(q).has_value());
    CHECK(*try_log(q) == l);
  }
}
