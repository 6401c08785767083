// rotate_towards (rotate_towards.hpp), float and double: never overshoots,
// moves by exactly the step along the shortest path, stays at the target,
// and a non-positive step returns `from`.
#include <quatkit/rotate_towards.hpp>

#include <quatkit/angular_distance.hpp>
#include <quatkit/rotation_vector.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::LD;
using quatkit_test::sign_free_distance;
using quatkit_test::type_name;

namespace {
// Rotation distance in [0, π] in long double.
template <class A, class B> LD distance_ld(const quaternion<A>& a, const quaternion<B>& b) {
  const quaternion<LD> r = conjugate(quatkit_test::unit_ld(quatkit_test::ld(a))) * quatkit_test::unit_ld(quatkit_test::ld(b));
  return 2 * std::atan2(std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z), std::fabs(r.w));
}
}  // namespace

TEMPLATE_TEST_CASE("rotate_towards: moves by min(step, distance) on the shortest path, never past the target", "[rotate_towards]",
                   float, double) {
  using T = TestType;
  quatkit_test::rng g(1234);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> from = g.unit_quaternion<T>(), to = g.unit_quaternion<T>();
    const T step = static_cast<T>(g.uniform(0, 3.5));
    const quaternion<T> r = rotate_towards(from, to, step);
    const LD theta = distance_ld(from, to), moved = distance_ld(from, r), left = distance_ld(r, to);
    const LD expected = std::fmin(static_cast<LD>(step), theta);
    quatkit_test::keep_worst(worst, std::fabs(moved - expected));
    // on the geodesic: what is moved plus what is left is the whole distance (no detour, no overshoot)
    CHECK(std::fabs(moved + left - theta) <= eps<T>(64));
    CHECK(left <= theta - expected + eps<T>(64));
    CHECK(std::fabs(quatkit_test::norm_ld(quatkit_test::ld(r)) - 1) <= eps<T>(4));
  }
  std::printf("accuracy rotate_towards step taken %s: %.3g rad\n", type_name<T>(), static_cast<double>(worst));
  CHECK(worst <= eps<T>(64));
}

TEMPLATE_TEST_CASE("rotate_towards: repeated steps reach the target exactly and stay", "[rotate_towards]", float, double) {
  using T = TestType;
  quatkit_test::rng g(99);
  for (int c = 0; c < 200; ++c) {
    const quaternion<T> to = g.unit_quaternion<T>();
    quaternion<T> q = g.unit_quaternion<T>();
    const T step = static_cast<T>(g.uniform(0.05, 0.5));
    int calls = 0;
    while (!(sign_free_distance(q, normalized(to)) == 0) && calls < 200) q = rotate_towards(q, to, step), ++calls;
    CHECK(calls <= static_cast<int>(std::ceil(quatkit_test::pi_ld / step)) + 1);
    CHECK(sign_free_distance(rotate_towards(q, to, step), normalized(to)) == 0);  // arrived: stays
  }
}

TEMPLATE_TEST_CASE("rotate_towards: zero and negative steps return from; edge cases", "[rotate_towards]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const Q from = from_rotation_vector(vec3<T>{T(0.3), T(-0.2), T(0.5)}), to = from_rotation_vector(vec3<T>{-1, 2, T(0.5)});
  CHECK(rotate_towards(from, to, T(0)) == normalized(from));
  CHECK(rotate_towards(from, to, T(-1)) == normalized(from));  // never moves away (unlike Unity's and glam's negative steps)
  CHECK(rotate_towards(from, to, -std::numeric_limits<T>::infinity()) == normalized(from));
  CHECK(sign_free_distance(rotate_towards(from, to, std::numeric_limits<T>::infinity()), to) <= eps<T>(2));
  // −to is the same rotation: the same answer up to sign, the short way
  CHECK(sign_free_distance(rotate_towards(from, -to, T(0.1)), rotate_towards(from, to, T(0.1))) <= eps<T>(4));
  // the same orientation: nothing to do
  CHECK(rotate_towards(from, -from, T(0.5)) == normalized(from));  // the target signed towards from
  // 180° apart: a step of the stated size along a (deterministic) geodesic
  const Q half_turn = from * Q::from_wxyz(0, 0, 0, 1);
  CHECK(std::fabs(distance_ld(from, rotate_towards(from, half_turn, T(1))) - 1) <= eps<T>(16));
  // non-unit inputs are normalized first
  CHECK(sign_free_distance(rotate_towards(T(3) * from, T(0.5) * to, T(0.2)), rotate_towards(from, to, T(0.2))) <= eps<T>(4));
  CHECK(try_rotate_towards(from, to, std::numeric_limits<T>::quiet_NaN()).error().code == errc::non_finite);
  CHECK(try_rotate_towards(Q::zero(), to, T(1)).error().code == errc::zero_norm);
  CHECK(try_rotate_towards(from, Q::from_wxyz(std::numeric_limits<T>::infinity(), 0, 0, 0), T(1)).error().code == errc::non_finite);
  CHECK(try_rotate_towards(from, to, std::numeric_limits<T>::infinity()).has_value());
}
