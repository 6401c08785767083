// Sheet §5: Rot_[θ,(x,y,z)] = [cos θ/2, sin θ/2 (x,y,z)], v' = q v q⁻¹, and
// composition Rot_q(Rot_p(v)) = Rot_qp(v).
#include <quatkit/axis_angle.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/to_matrix.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::ld;
using quatkit_test::pi;
using quatkit_test::type_name;

namespace {
template <class T> bool near(const vec3<T>& a, const vec3<T>& b, T tol) {
  return std::fabs(a.x - b.x) <= tol && std::fabs(a.y - b.y) <= tol && std::fabs(a.z - b.z) <= tol;
}
// v' = q v q⁻¹ with the sheet's own operations, in long double, as the reference.
template <class T> vec3<long double> sandwich_reference(const quaternion<T>& q, const vec3<T>& v) {
  const quaternion<long double> ql = ld(q);
  const quaternion<long double> r = ql * quaternion<long double>::pure(ld(v)) * inverse(ql);
  return r.vector();
}
}  // namespace

TEMPLATE_TEST_CASE("from_axis_angle is the sheet's formula", "[axis_angle]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T h = pi<T> / 3;  // θ = 2π/3
  const Q q = from_axis_angle(vec3<T>{1, 1, 1}, 2 * h);
  const T s = std::sin(h) / std::sqrt(T(3));
  CHECK(approx_equal(q, Q::from_wxyz(std::cos(h), s, s, s), eps<T>(4)));
  CHECK(*try_from_axis_angle(vec3<T>{0, 0, 5}, pi<T>) == from_axis_angle(vec3<T>{0, 0, 1}, pi<T>));  // axis length is irrelevant
  CHECK(from_axis_angle(vec3<T>{0, 0, 1}, T(0)) == Q::identity());
  CHECK(is_unit(from_axis_angle(vec3<T>{3, -4, 12}, T(1.234))));
  // sheet §8: from an axis and an angle, the scalar part is always in [−1, 1]
  quatkit_test::rng g(11);
  for (int i = 0; i < 1000; ++i) {
    const Q r = from_axis_angle(g.vector<T>(), static_cast<T>(g.uniform(-20, 20)));
    CHECK(std::fabs(r.w) <= 1);
  }
}

TEMPLATE_TEST_CASE("axis–angle degenerate input", "[axis_angle][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  CHECK(try_from_axis_angle(vec3<T>{0, 0, 0}, T(1)).error().code == errc::zero_norm);
  CHECK(from_axis_angle(vec3<T>{0, 0, 0}, T(1)) == Q::identity());
  CHECK(try_from_axis_angle(vec3<T>{nan, 0, 0}, T(1)).error().code == errc::non_finite);
  CHECK(try_from_axis_angle(vec3<T>{1, 0, 0}, inf).error().code == errc::non_finite);
  CHECK(std::isnan(from_axis_angle(vec3<T>{1, 0, 0}, nan).w));  // unchecked: NaN propagates
  // a denormal axis still has a direction
  const T tiny = std::numeric_limits<T>::denorm_min();
  CHECK(approx_equal(from_axis_angle(vec3<T>{0, tiny, 0}, pi<T>), Q::from_wxyz(std::cos(pi<T> / 2), 0, 1, 0), eps<T>(2)));
  // to_axis_angle of the identity and of zero: angle 0 about the conventional x axis
  const axis_angle<T> id = to_axis_angle(Q::identity());
  CHECK(id.angle == 0);
  CHECK(id.axis == vec3<T>{1, 0, 0});
  CHECK(to_axis_angle(Q::zero()).angle == 0);
}

TEMPLATE_TEST_CASE("to_axis_angle inverts from_axis_angle, atan2-accurate at the edges", "[axis_angle]", float, double) {
  using T = TestType;
  quatkit_test::rng g(12);
  double worst_angle = 0, worst_axis = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const vec3<T> axis = g.unit_vector<T>();
    const T theta = static_cast<T>(g.uniform(1e-6, 3.14159));
    const axis_angle<T> aa = to_axis_angle(from_axis_angle(axis, theta));
    worst_angle = std::fmax(worst_angle, std::fabs(double(aa.angle) - double(theta)) / double(theta));
    worst_axis = std::fmax(worst_axis, double(norm(aa.axis - axis)));
  }
  std::printf("accuracy axis_angle round-trip angle(rel)/axis %s: %.3g / %.3g\n", type_name<T>(),
              worst_angle, worst_axis);
  CHECK(worst_angle <= 8 * eps<T>());
  CHECK(worst_axis <= 64 * eps<T>());
  // 1e-9 rad: acos(w) would return 0 (w rounds to 1); atan2 keeps full precision
  const T tiny = T(1e-9);
  CHECK(to_axis_angle(from_axis_angle(vec3<T>{0, 1, 0}, tiny)).angle == Approx(tiny).epsilon(eps<T>(4)));
  CHECK(angle(from_axis_angle(vec3<T>{0, 1, 0}, tiny)) == Approx(tiny).epsilon(eps<T>(4)));
  // 180° about each axis and an oblique one
  const vec3<T> axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {T(0.48), T(-0.6), T(0.64)}};
  for (const vec3<T>& a : axes) {
    const axis_angle<T> aa = to_axis_angle(from_axis_angle(a, pi<T>));
    CHECK(aa.angle == Approx(pi<T>).epsilon(eps<T>(2)));
    // π(T) rounds to either side of π, so the axis may come back as −a: the same rotation
    CHECK((near(aa.axis, a, eps<T>(4)) || near(aa.axis, -a, eps<T>(4))));
    CHECK(same_rotation(from_axis_angle(aa.axis, aa.angle), from_axis_angle(a, pi<T>), eps<T>(4)));
  }
  // q and −q: same angle and axis; a non-unit q: the norm cancels
  const quaternion<T> q = from_axis_angle(vec3<T>{1, 2, 3}, T(2.5));
  const axis_angle<T> a1 = to_axis_angle(q), a2 = to_axis_angle(-q), a3 = to_axis_angle(T(7) * q);
  CHECK(a1.angle == Approx(a2.angle).epsilon(eps<T>(2)));
  CHECK(near(a1.axis, a2.axis, eps<T>(2)));
  CHECK(a1.angle == Approx(a3.angle).epsilon(eps<T>(4)));
  CHECK(near(a1.axis, a3.axis, eps<T>(4)));
  CHECK(a1.angle <= pi<T>);
  // angles beyond π come back as 2π − θ about the opposite axis
  const axis_angle<T> a4 = to_axis_angle(from_axis_angle(vec3<T>{0, 0, 1}, T(1.5) * pi<T>));
  CHECK(a4.angle == Approx(pi<T> / 2).epsilon(eps<T>(8)));
  CHECK(near(a4.axis, vec3<T>{0, 0, -1}, eps<T>(4)));
  CHECK(radians_from_degrees(T(180)) == Approx(pi<T>));
  CHECK(degrees_from_radians(pi<T> / 2) == Approx(T(90)));
}

TEMPLATE_TEST_CASE("rotate: v' = q v q⁻¹, right-handed and active", "[rotate]", float, double) {
  using T = TestType;
  using V = vec3<T>;
  const quaternion<T> qz = from_axis_angle(V{0, 0, 1}, pi<T> / 2);
  CHECK(near(rotate(qz, V{1, 0, 0}), V{0, 1, 0}, eps<T>(2)));  // +x → +y about +z
  CHECK(near(rotate(from_axis_angle(V{1, 0, 0}, pi<T> / 2), V{0, 1, 0}), V{0, 0, 1}, eps<T>(2)));
  CHECK(near(rotate(from_axis_angle(V{0, 1, 0}, pi<T> / 2), V{0, 0, 1}), V{1, 0, 0}, eps<T>(2)));
  CHECK(near(rotate_inverse(qz, V{0, 1, 0}), V{1, 0, 0}, eps<T>(2)));
  CHECK(rotate(quaternion<T>::identity(), V{1, 2, 3}) == V{1, 2, 3});
  quatkit_test::rng g(13);
  double worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const V v = g.vector<T>(), w = g.vector<T>();
    const vec3<long double> ref = sandwich_reference(q, v);
    const V r = rotate(q, v);
    const long double err = std::sqrt((r.x - ref.x) * (r.x - ref.x) + (r.y - ref.y) * (r.y - ref.y) + (r.z - ref.z) * (r.z - ref.z));
    worst = std::fmax(worst, double(err / std::sqrt(ref.x * ref.x + ref.y * ref.y + ref.z * ref.z)));
    // lengths and angles are preserved; the matrix does the same thing
    CHECK(norm(r) == Approx(norm(v)).epsilon(eps<T>(16)));
    CHECK(dot(r, rotate(q, w)) == Approx(dot(v, w)).epsilon(eps<T>(64)).margin(eps<T>(64) * norm(v) * norm(w)));
    CHECK(near(to_mat3(q) * v, r, eps<T>(32) * norm(v)));
    CHECK(near(rotate_sandwich(q, v), r, eps<T>(32) * norm(v)));
    CHECK(near(rotate(-q, v), r, eps<T>(8) * norm(v)));  // sheet §4: −q rotates alike
  }
  std::printf("accuracy rotate relative-error %s: %.3g\n", type_name<T>(), worst);
  CHECK(worst <= 8 * eps<T>());
}

TEMPLATE_TEST_CASE("non-unit q: the fast form scales, the sandwich rotates (sheet note 8)", "[rotate][edge]", float, double) {
  using T = TestType;
  using V = vec3<T>;
  const quaternion<T> q = T(2) * from_axis_angle(V{0, 0, 1}, pi<T> / 2);  // ‖q‖ = 2
  const V v{1, 0, 0};
  CHECK(norm(rotate(q, v)) > T(1.5));  // not an isometry
  CHECK(near(rotate_sandwich(q, v), V{0, 1, 0}, eps<T>(4)));  // q v q⁻¹ is a rotation for any q ≠ 0
  CHECK(rotate_sandwich(quaternion<T>::zero(), v) == v);  // documented fallback
  const T big = std::numeric_limits<T>::max() / 8;
  CHECK(near(rotate_sandwich(big * from_axis_angle(V{0, 0, 1}, pi<T> / 2), v), V{0, 1, 0}, eps<T>(4)));
  const T nan = std::numeric_limits<T>::quiet_NaN();
  CHECK(std::isnan(rotate_sandwich(quaternion<T>::from_wxyz(nan, 0, 0, 0), v).x));
}

TEMPLATE_TEST_CASE("composition: Rot_q(Rot_p(v)) = Rot_qp(v)", "[rotate]", float, double) {
  using T = TestType;
  quatkit_test::rng g(14);
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> p = g.unit_quaternion<T>(), q = g.unit_quaternion<T>();
    const vec3<T> v = g.vector<T>();
    CHECK(near(rotate(q, rotate(p, v)), rotate(q * p, v), eps<T>(64) * norm(v)));
    CHECK(near(rotate(compose(q, p), v), rotate(q * p, v), T(0)));
  }
  // order matters: 90° about x then 90° about z differs from the reverse
  const quaternion<T> qx = from_axis_angle(vec3<T>{1, 0, 0}, pi<T> / 2), qz = from_axis_angle(vec3<T>{0, 0, 1}, pi<T> / 2);
  CHECK(near(rotate(qz * qx, vec3<T>{0, 1, 0}), vec3<T>{0, 0, 1}, eps<T>(4)));  // x first: y → z; then z: z stays
  CHECK(near(rotate(qx * qz, vec3<T>{0, 1, 0}), vec3<T>{-1, 0, 0}, eps<T>(4)));  // z first: y → −x; then x: −x stays
}

TEMPLATE_TEST_CASE("to_axis_angle and angle of a quaternion with a subnormal vector part", "[axis_angle][edge]", float, double) {
  // Found by tests/wasm/hostile.test.js: (d, −d, d, 0) with d the smallest
  // subnormal gave the axis (1/‖v‖)·v = inf·v, NaN.
  using T = TestType;
  using Q = quaternion<T>;
  const T d = std::numeric_limits<T>::denorm_min();
  const T third = T(1) / std::sqrt(T(3));
  struct subnormal_case {
    Q q;
    vec3<T> axis;
    T angle;
  };
  const subnormal_case cases[] = {
      {Q::from_wxyz(d, -d, d, 0), {-std::sqrt(T(0.5)), std::sqrt(T(0.5)), 0}, 2 * std::atan(std::sqrt(T(2)))},
      {Q::from_wxyz(0, 3 * d, 3 * d, 3 * d), {third, third, third}, pi<T>},
      {Q::from_wxyz(-4 * d, 0, 0, 4 * d), {0, 0, -1}, pi<T> / 2},
      // |s| ≫ ‖v‖: the angle is tiny, 2·8d/2^−30 (for double 2^−30 scaled up overflows: the ratio branch).
      {Q::from_wxyz(std::ldexp(T(1), -30), 0, 8 * d, 0), {0, 1, 0}, std::ldexp(T(16) * d, 30)},
  };
  for (const subnormal_case& c : cases) {
    CAPTURE(c.q.w, c.q.x, c.q.y, c.q.z);
    const axis_angle<T> aa = to_axis_angle(c.q);
    CHECK(std::fabs(aa.axis.x - c.axis.x) + std::fabs(aa.axis.y - c.axis.y) + std::fabs(aa.axis.z - c.axis.z) <= eps<T>(4));
    CHECK(std::fabs(aa.angle - c.angle) <= eps<T>(4) * c.angle + d);
    CHECK(angle(c.q) == aa.angle);
  }
}
