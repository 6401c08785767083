// The reference sheet, line by line, as properties over 10,000 seeded random
// inputs each (float and double).  Each section names the sheet's section.
#include <quatkit/algebra.hpp>
#include <quatkit/angular_distance.hpp>
#include <quatkit/axis_angle.hpp>
#include <quatkit/matrix.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/slerp.hpp>
#include <quatkit/to_matrix.hpp>

#include <cmath>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::max_abs_diff;
using quatkit_test::property_cases;

namespace {
template <class T> T scale(const quaternion<T>& a, const quaternion<T>& b) { return std::fmax(T(1), norm(a) * norm(b)); }
}  // namespace

TEMPLATE_TEST_CASE("§2 quaternions are not commutative but are associative", "[sheet]", float, double) {
  using T = TestType;
  quatkit_test::rng g(201);
  int commuting = 0;
  for (int i = 0; i < property_cases; ++i) {
    const quaternion<T> p = g.any_quaternion<T>(), q = g.any_quaternion<T>(), r = g.any_quaternion<T>();
    if (approx_equal(p * q, q * p, T(1e-3))) ++commuting;
    CHECK(approx_equal(p * (q * r), (p * q) * r, eps<T>(32) * scale(p, q) * norm(r)));
    // the commutator is exactly 2 (v_p × v_q): only the cross product term differs
    const vec3<T> c = (p * q - q * p).vector(), expected = T(2) * cross(p.vector(), q.vector());
    CHECK(norm(c - expected) <= eps<T>(32) * scale(p, q));
  }
  CHECK(commuting == 0);
}

TEMPLATE_TEST_CASE("§3 norm is multiplicative: ‖pq‖ = ‖p‖‖q‖", "[sheet]", float, double) {
  using T = TestType;
  quatkit_test::rng g(202);
  for (int i = 0; i < property_cases; ++i) {
    const quaternion<T> p = g.any_quaternion<T>(), q = g.any_quaternion<T>();
    CHECK(norm(p * q) == Approx(norm(p) * norm(q)).epsilon(eps<T>(16)));
    CHECK(dot(p, q) == Approx(p.w * q.w + dot(p.vector(), q.vector())).margin(eps<T>(8) * scale(p, q)));
  }
}

TEMPLATE_TEST_CASE("§3 identity, inverse: q q⁻¹ = q⁻¹ q = 1, (pq)⁻¹ = q⁻¹ p⁻¹", "[sheet]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng g(203);
  for (int i = 0; i < property_cases; ++i) {
    const Q p = g.any_quaternion<T>(), q = g.any_quaternion<T>();
    CHECK(q * Q::identity() == q);
    CHECK(Q::identity() * q == q);
    // well conditioned away from zero; the random components are in [−2, 2]
    if (norm(q) < T(0.1) || norm(p) < T(0.1)) continue;
    CHECK(approx_equal(q * inverse(q), Q::identity(), eps<T>(16)));
    CHECK(approx_equal(inverse(q) * q, Q::identity(), eps<T>(16)));
    const Q lhs = inverse(p * q), rhs = inverse(q) * inverse(p);
    CHECK(approx_equal(lhs, rhs, eps<T>(64) * norm(rhs)));
    // the sheet's formula (1/‖q‖)² [s, −v]
    const T k = 1 / (norm(q) * norm(q));
    CHECK(approx_equal(inverse(q), Q::from_scalar_vector(k * q.w, -k * q.vector()), eps<T>(16) * k * norm(q)));
    CHECK(is_unit(normalized(q), eps<T>(8)));
  }
}

TEMPLATE_TEST_CASE("§4 −q is the same rotation as q", "[sheet]", float, double) {
  using T = TestType;
  quatkit_test::rng g(204);
  for (int i = 0; i < property_cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const vec3<T> v = g.vector<T>();
    CHECK(norm(rotate(-q, v) - rotate(q, v)) <= eps<T>(8) * norm(v));
    CHECK(to_mat3(-q) == to_mat3(q));
    CHECK(same_rotation(q, -q, T(0)));
    CHECK(canonical(q) == canonical(-q));
    // the sheet's demonstration: Rot[−θ, −axis] = Rot[θ, axis]
    const axis_angle<T> aa = to_axis_angle(q);
    CHECK(same_rotation(from_axis_angle(-aa.axis, -aa.angle), from_axis_angle(aa.axis, aa.angle), eps<T>(4)));
  }
}

TEMPLATE_TEST_CASE("§5 rotation preserves lengths and angles; Rot_q(Rot_p(v)) = Rot_qp(v)", "[sheet]", float, double) {
  using T = TestType;
  quatkit_test::rng g(205);
  for (int i = 0; i < property_cases; ++i) {
    const quaternion<T> p = g.unit_quaternion<T>(), q = g.unit_quaternion<T>();
    const vec3<T> v = g.vector<T>(), w = g.vector<T>();
    const vec3<T> rv = rotate(q, v), rw = rotate(q, w);
    CHECK(norm(rv) == Approx(norm(v)).epsilon(eps<T>(16)));
    CHECK(dot(rv, rw) == Approx(dot(v, w)).margin(eps<T>(64) * norm(v) * norm(w)));
    CHECK(norm(cross(rv, rw) - rotate(q, cross(v, w))) <= eps<T>(128) * norm(v) * norm(w));  // handedness kept
    CHECK(norm(rotate(q, rotate(p, v)) - rotate(q * p, v)) <= eps<T>(64) * norm(v));
    // v' = q v q⁻¹ literally, with the sheet's own operations
    const quaternion<T> sandwich = q * quaternion<T>::pure(v) * inverse(q);
    CHECK(std::fabs(sandwich.w) <= eps<T>(32) * norm(v));
    CHECK(norm(sandwich.vector() - rv) <= eps<T>(64) * norm(v));
  }
}

TEMPLATE_TEST_CASE("§6 M_q: orthogonal with det 1 for unit q, not for non-unit q; M(pq) = M(p)M(q)", "[sheet]", float, double) {
  using T = TestType;
  quatkit_test::rng g(206);
  for (int i = 0; i < property_cases; ++i) {
    const quaternion<T> p = g.unit_quaternion<T>(), q = g.unit_quaternion<T>();
    const mat3<T> m = to_mat3(q);
    CHECK(orthogonality_error(m) <= eps<T>(16));
    CHECK(determinant(m) == Approx(T(1)).epsilon(eps<T>(16)));
    CHECK(max_abs_diff(to_mat3(p * q), to_mat3(p) * to_mat3(q)) <= eps<T>(16));
    // note 8: stretch q; unless it is (nearly) the identity rotation, M_q stops being orthogonal
    const T k = static_cast<T>(g.uniform(1.2, 2.0));
    if (angle(q) > T(0.3)) {
      CHECK(orthogonality_error(to_mat3(k * q)) > T(1e-2));
      CHECK_FALSE(is_rotation(to_mat3(k * q), T(1e-3)));
    }
  }
}

TEMPLATE_TEST_CASE("§7 slerp: endpoints, unit norm, constant angular speed, shortest path", "[sheet]", float, double) {
  using T = TestType;
  quatkit_test::rng g(207);
  for (int i = 0; i < property_cases; ++i) {
    const quaternion<T> a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const T total = angular_distance(a, b);
    CHECK(same_rotation(slerp(a, b, T(0)), a, eps<T>(4)));
    CHECK(same_rotation(slerp(a, b, T(1)), b, eps<T>(8)));
    const T t = static_cast<T>(g.uniform());
    const quaternion<T> s = slerp(a, b, t);
    CHECK(is_unit(s, eps<T>(8)));
    // constant angular speed: the rotation covers t of the way, and the rest is left
    CHECK(angular_distance(a, s) == Approx(t * total).margin(eps<T>(64)));
    CHECK(angular_distance(s, b) == Approx((1 - t) * total).margin(eps<T>(64)));
    // shortest path: the whole arc is at most π of rotation, whatever the signs of a and b
    CHECK(total <= T(3.14159275));
    CHECK(same_rotation(slerp(a, -b, t), s, eps<T>(16)));
  }
}
