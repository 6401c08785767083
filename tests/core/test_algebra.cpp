// Sheet §3 (operations) and §4 (q and −q): every function in algebra.hpp,
// float and double.
#include <quatkit/algebra.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "catch.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

TEMPLATE_TEST_CASE("factories name the component order", "[algebra]", float, double) {
  using Q = quaternion<TestType>;
  const Q a = Q::from_wxyz(1, 2, 3, 4);
  const Q b = Q::from_xyzw(2, 3, 4, 1);
  CHECK(a == b);
  CHECK(a.w == 1);
  CHECK(a.x == 2);
  CHECK(Q::from_wxyz({1, 2, 3, 4}) == a);
  CHECK(Q::from_xyzw({2, 3, 4, 1}) == a);
  CHECK(a.to_xyzw() == std::array<TestType, 4>{2, 3, 4, 1});
  CHECK(a.to_wxyz() == std::array<TestType, 4>{1, 2, 3, 4});
  CHECK(Q::from_scalar_vector(1, {2, 3, 4}) == a);
  CHECK(a.scalar() == 1);
  CHECK(a.vector() == vec3<TestType>{2, 3, 4});
  CHECK(Q::pure({5, 6, 7}) == Q::from_wxyz(0, 5, 6, 7));
  CHECK(Q{} == Q::identity());  // default construction is the identity, never garbage
  CHECK(Q::zero() == Q::from_wxyz(0, 0, 0, 0));
}

TEMPLATE_TEST_CASE("addition, subtraction, negation, scaling, division", "[algebra]", float, double) {
  using Q = quaternion<TestType>;
  const Q a = Q::from_wxyz(1, 2, 3, 4), b = Q::from_wxyz(-5, 6, 0.5, 2);
  CHECK(a + b == Q::from_wxyz(-4, 8, 3.5, 6));
  CHECK(a - b == Q::from_wxyz(6, -4, 2.5, 2));
  CHECK(-a == Q::from_wxyz(-1, -2, -3, -4));
  CHECK(TestType(2) * a == Q::from_wxyz(2, 4, 6, 8));
  CHECK(a * TestType(2) == Q::from_wxyz(2, 4, 6, 8));
  CHECK(a / TestType(2) == Q::from_wxyz(0.5, 1, 1.5, 2));
  Q c = a;
  c += b;
  CHECK(c == a + b);
  c -= b;
  CHECK(c == a);
  c *= TestType(3);
  CHECK(c == TestType(3) * a);
  c /= TestType(3);
  CHECK(approx_equal(c, a, eps<TestType>(4)));
  c = a;
  c *= b;
  CHECK(c == a * b);
}

TEMPLATE_TEST_CASE("Hamilton product: i² = j² = k² = ijk = −1", "[algebra]", float, double) {
  using Q = quaternion<TestType>;
  const Q one = Q::identity(), i = Q::from_wxyz(0, 1, 0, 0), j = Q::from_wxyz(0, 0, 1, 0), k = Q::from_wxyz(0, 0, 0, 1);
  CHECK(i * i == -one);
  CHECK(j * j == -one);
  CHECK(k * k == -one);
  CHECK(i * j * k == -one);
  CHECK(i * j == k);
  CHECK(j * i == -k);  // non-commutative (sheet §2)
  CHECK(j * k == i);
  CHECK(k * i == j);
  // The sheet's formula [s1 s2 − v1·v2, s1 v2 + s2 v1 + v1×v2] on a generic pair.
  const Q a = Q::from_wxyz(1, 2, 3, 4), b = Q::from_wxyz(5, 6, 7, 8);
  const vec3<TestType> v1 = a.vector(), v2 = b.vector();
  const vec3<TestType> vec = a.w * v2 + b.w * v1 + cross(v1, v2);
  CHECK(a * b == Q::from_scalar_vector(a.w * b.w - dot(v1, v2), vec));
  CHECK(a * b == Q::from_wxyz(-60, 12, 30, 24));
  CHECK(compose(a, b) == a * b);
}

TEMPLATE_TEST_CASE("dot, norm and squared norm", "[algebra]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  CHECK(dot(Q::from_wxyz(1, 2, 3, 4), Q::from_wxyz(5, 6, 7, 8)) == 70);
  CHECK(squared_norm(Q::from_wxyz(1, 2, 3, 4)) == 30);
  CHECK(norm(Q::from_wxyz(1, 2, 2, 4)) == 5);
  CHECK(norm(Q::zero()) == 0);
  // No overflow near the top of the range, no underflow near the bottom.
  const T big = std::numeric_limits<T>::max() / 2;
  CHECK(norm(Q::from_wxyz(big, big, 0, 0)) == Approx(big * std::sqrt(T(2))).epsilon(eps<T>(4)));
  const T tiny = std::numeric_limits<T>::denorm_min() * 1024;
  CHECK(norm(Q::from_wxyz(0, 3 * tiny, 4 * tiny, 0)) == Approx(5 * tiny).epsilon(1e-3));
  CHECK(std::isnan(norm(Q::from_wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0))));
  CHECK(norm(Q::from_wxyz(std::numeric_limits<T>::infinity(), 1, 0, 0)) == std::numeric_limits<T>::infinity());
  const vec3<T> v{0, 3, 4};
  CHECK(norm(v) == 5);
  CHECK(norm(vec3<T>{big, big, 0}) == Approx(big * std::sqrt(T(2))).epsilon(eps<T>(4)));
}

TEMPLATE_TEST_CASE("normalization, checked and unchecked", "[algebra][edge]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  const Q q = Q::from_wxyz(1, 2, 2, 4);
  CHECK(approx_equal(normalized(q), Q::from_wxyz(0.2, 0.4, 0.4, 0.8), eps<T>(2)));
  REQUIRE(try_normalized(q).has_value());
  CHECK(approx_equal(*try_normalized(q), normalized(q), eps<T>(1)));
  // zero: the checked form reports, the unchecked form falls back to identity (never NaN)
  const auto z = try_normalized(Q::zero());
  REQUIRE_FALSE(z.has_value());
  CHECK(z.error().code == errc::zero_norm);
  CHECK(std::string(z.error().message).find("zero") != std::string::npos);
  CHECK_THROWS_AS(z.value(), bad_result_access);
  CHECK(z.value_or(Q::identity()) == Q::identity());
  CHECK(normalized(Q::zero()) == Q::identity());
  // huge and tiny inputs normalize to unit norm
  const T big = std::numeric_limits<T>::max() / 4;
  CHECK(is_unit(normalized(Q::from_wxyz(big, big, big, big))));
  const T tiny = std::numeric_limits<T>::denorm_min();
  CHECK(is_unit(normalized(Q::from_wxyz(tiny, 0, 0, 0))));
  CHECK(is_unit(normalized(Q::from_wxyz(0, tiny, tiny, 0))));
  // NaN and infinity: checked form reports, unchecked propagates
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  CHECK(try_normalized(Q::from_wxyz(nan, 0, 0, 0)).error().code == errc::non_finite);
  CHECK(try_normalized(Q::from_wxyz(inf, 0, 0, 0)).error().code == errc::non_finite);
  CHECK(std::isnan(normalized(Q::from_wxyz(nan, 1, 0, 0)).w));
}

TEMPLATE_TEST_CASE("try_normalized agrees with normalized bit for bit wherever it succeeds", "[algebra][edge]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  quatkit_test::rng r(0x7E57A11);
  // Scales from subnormal to near overflow: both the one-multiply path and the rescaling path.
  const T scales[] = {std::numeric_limits<T>::denorm_min() * 3, std::numeric_limits<T>::min(), T(1e-20), T(1), T(1e20),
                      std::numeric_limits<T>::max() / 8};
  std::size_t compared = 0;
  for (const T s : scales)
    for (int i = 0; i < 500; ++i) {
      const Q q = s * r.any_quaternion<T>(1.0);
      const auto checked = try_normalized(q);
      if (!checked.has_value()) continue;
      const Q u = normalized(q);
      ++compared;
      CHECK(std::memcmp(&*checked, &u, sizeof u) == 0);
    }
  CHECK(compared > 2500);
}

TEMPLATE_TEST_CASE("conjugate and inverse", "[algebra][edge]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  const Q q = Q::from_wxyz(1, 2, 3, 4);
  CHECK(conjugate(q) == Q::from_wxyz(1, -2, -3, -4));
  CHECK(approx_equal(inverse(q), Q::from_wxyz(1, -2, -3, -4) / T(30), eps<T>(2)));
  CHECK(approx_equal(q * inverse(q), Q::identity(), eps<T>(4)));
  CHECK(approx_equal(inverse(q) * q, Q::identity(), eps<T>(4)));
  CHECK(approx_equal(*try_inverse(q), inverse(q), eps<T>(2)));
  CHECK(try_inverse(Q::zero()).error().code == errc::zero_norm);
  CHECK(inverse(Q::zero()) == Q::zero());
  CHECK(try_inverse(Q::from_wxyz(std::numeric_limits<T>::infinity(), 0, 0, 0)).error().code == errc::non_finite);
  // A q of subnormal size has an inverse past the largest finite value: reported,
  // not returned as inf (found by tests/wasm/hostile.test.js).
  const T d = std::numeric_limits<T>::denorm_min();
  CHECK(try_inverse(Q::from_wxyz(d, -d, d, 0)).error().code == errc::non_finite);
  CHECK(try_inverse(Q::from_wxyz(0, 0, 0, 2 * d)).error().code == errc::non_finite);
  REQUIRE(try_inverse(Q::from_wxyz(0, 0, 0, std::numeric_limits<T>::min())).has_value());  // 1/min is finite
  // inverse of a huge or tiny quaternion does not overflow through ‖q‖²
  const T big = std::numeric_limits<T>::max() / 4;
  const Q hq = Q::from_wxyz(big, 0, 0, 0);
  CHECK(approx_equal((*try_inverse(hq)) * hq, Q::identity(), eps<T>(4)));
  CHECK(approx_equal(inverse(hq) * hq, Q::identity(), eps<T>(4)));
  const T tiny = T(4) * std::numeric_limits<T>::min();
  const Q tq = Q::from_wxyz(0, tiny, 0, 0);
  CHECK(approx_equal((*try_inverse(tq)) * tq, Q::identity(), eps<T>(4)));
}

TEMPLATE_TEST_CASE("is_unit, approx_equal, same_rotation", "[algebra]", float, double) {
  using Q = quaternion<TestType>;
  using T = TestType;
  CHECK(is_unit(Q::identity()));
  CHECK(is_unit(Q::from_wxyz(0.5, 0.5, 0.5, 0.5)));
  CHECK_FALSE(is_unit(Q::from_wxyz(2, 0, 0, 0)));
  CHECK_FALSE(is_unit(Q::zero()));
  CHECK(is_unit(Q::from_wxyz(1.01, 0, 0, 0), T(0.02)));
  CHECK_FALSE(is_unit(Q::from_wxyz(std::numeric_limits<T>::quiet_NaN(), 0, 0, 0)));
  const Q q = Q::from_wxyz(0.5, -0.5, 0.5, 0.5);
  CHECK(approx_equal(q, q + Q::from_wxyz(1e-4f, 0, 0, 0), T(2e-4)));
  CHECK_FALSE(approx_equal(q, q + Q::from_wxyz(1e-3f, 0, 0, 0), T(2e-4)));
  CHECK_FALSE(approx_equal(q, -q, T(1e-3)));
  CHECK(same_rotation(q, -q, T(0)));  // sheet §4: −q is the same rotation
  CHECK(same_rotation(q, q, T(0)));
  CHECK_FALSE(same_rotation(q, conjugate(q), T(1e-3)));
  CHECK(q != -q);
}

TEMPLATE_TEST_CASE("canonical form: w ≥ 0, ties broken by the first non-zero component", "[algebra][edge]", float, double) {
  using Q = quaternion<TestType>;
  const Q q = Q::from_wxyz(-0.5, 0.5, -0.5, 0.5);
  CHECK(canonical(q) == -q);
  CHECK(canonical(-q) == -q);
  CHECK(canonical(canonical(q)) == canonical(q));
  // 180° rotations (w = 0): the first non-zero of x, y, z decides
  CHECK(canonical(Q::from_wxyz(0, -1, 0, 0)) == Q::from_wxyz(0, 1, 0, 0));
  CHECK(canonical(Q::from_wxyz(0, 0, -1, 1)) == Q::from_wxyz(0, 0, 1, -1));
  CHECK(canonical(Q::from_wxyz(-0.0, 0, 0, -1)) == Q::from_wxyz(0, 0, 0, 1));
  // q and −q give bit-identical canonical forms, signed zeros included
  const Q a = canonical(Q::from_wxyz(0, 0, 1, 0)), b = canonical(Q::from_wxyz(-0.0, -0.0, -1, -0.0));
  CHECK_FALSE(std::signbit(b.w));
  CHECK_FALSE(std::signbit(b.x));
  CHECK(a == b);
  quatkit_test::rng g(7);
  for (int i = 0; i < 1000; ++i) {
    const Q r = g.unit_quaternion<TestType>();
    CHECK(canonical(r) == canonical(-r));
    CHECK(canonical(r).w >= 0);
  }
}

TEST_CASE("value types are constexpr", "[algebra]") {
  constexpr quatd a = quatd::from_wxyz(1, 2, 3, 4);
  constexpr quatd b = quatd::from_xyzw(0, 0, 1, 0);
  static_assert((a * b).w == -4, "Hamilton product is constexpr");
  static_assert(dot(a, a) == 30, "dot is constexpr");
  static_assert(conjugate(a).x == -2, "conjugate is constexpr");
  static_assert(canonical(-a).w == 1, "canonical is constexpr");
  static_assert((a + b).z == 5, "addition is constexpr");
  CHECK(true);
}
