// Geometric constructions: angular distance, the minimal rotation between two
// vectors, look rotation, swing–twist decomposition.  Checked against long
// double references and independent constructions.
#include <quatkit/angular_distance.hpp>
#include <quatkit/from_two_vectors.hpp>
#include <quatkit/look_rotation.hpp>
#include <quatkit/swing_twist.hpp>

#include <quatkit/axis_angle.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/to_matrix.hpp>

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
using quatkit_test::unit_ld;

namespace {

// The rotation angle of a⁻¹b in long double (sign-free): 2·atan2(‖v‖, |w|) of a* b.
template <class T> LD ref_angular_distance(const quaternion<T>& a, const quaternion<T>& b) {
  const quaternion<LD> p = ld(a), r = ld(b);
  const quaternion<LD> d = conjugate(p) * r;
  return 2 * std::atan2(norm_ld(d.vector()), std::fabs(d.w));
}

// The angle between two vectors in long double.
template <class T> LD ref_vector_angle(const vec3<T>& a, const vec3<T>& b) {
  const vec3<LD> x = ld(a), y = ld(b);
  return std::atan2(norm_ld(cross(x, y)), dot(x, y));
}

}  // namespace

// ---------------------------------------------------------------------------
// angular_distance
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("angular_distance: named cases", "[geometry][angular_distance][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T pi = static_cast<T>(pi_ld);
  const Q id = Q::identity();
  CHECK(angular_distance(id, id) == 0);
  CHECK(angular_distance(id, -id) == 0);  // q ~ −q
  // 180° about x, y, z and an oblique axis: exactly π (‖p − r‖ = ‖p + r‖)
  CHECK(angular_distance(id, Q::from_wxyz(0, 1, 0, 0)) == Approx(pi).epsilon(eps<T>(2)));
  CHECK(angular_distance(id, Q::from_wxyz(0, 0, 1, 0)) == Approx(pi).epsilon(eps<T>(2)));
  CHECK(angular_distance(id, Q::from_wxyz(0, 0, 0, -1)) == Approx(pi).epsilon(eps<T>(2)));
  CHECK(angular_distance(id, Q::pure(oblique_axis<T>())) == Approx(pi).epsilon(eps<T>(2)));
  CHECK(angular_distance(Q::from_wxyz(0, 1, 0, 0), Q::from_wxyz(0, 0, 1, 0)) == Approx(pi).epsilon(eps<T>(2)));
  // 90° and 120°
  CHECK(angular_distance(id, from_axis_angle(vec3<T>{0, 0, 1}, pi / 2)) == Approx(pi / 2).epsilon(eps<T>(4)));
  CHECK(angular_distance(Q::from_wxyz(0.5, 0.5, 0.5, 0.5), id) == Approx(2 * pi / 3).epsilon(eps<T>(4)));
  // 1e-9 rad from exactly known inputs: full relative precision (no acos)
  const Q tiny = Q::from_wxyz(1, T(5e-10), 0, 0);
  CHECK(angular_distance(id, tiny) == Approx(T(1e-9)).epsilon(eps<T>(4)));
  CHECK(angular_distance(tiny, id) == Approx(T(1e-9)).epsilon(eps<T>(4)));
  CHECK(angular_distance(-tiny, id) == Approx(T(1e-9)).epsilon(eps<T>(4)));
  const Q tiny_oblique = from_axis_angle(oblique_axis<T>(), T(1e-9));
  CHECK(angular_distance(id, tiny_oblique) == Approx(T(1e-9)).epsilon(eps<T>(4)));
  // π − 1e-9 (double) / the largest T below π (float)
  const T near_pi = std::is_same<T, double>::value ? T(pi_ld - 1e-9L) : std::nextafter(pi, T(0));
  const Q far = from_axis_angle(oblique_axis<T>(), near_pi);
  CHECK(static_cast<LD>(angular_distance(id, far)) == Approx(ref_angular_distance(id, far)).margin(eps<T>(4)));
  // any non-zero norms
  CHECK(angular_distance(T(7) * id, T(0.001) * Q::from_wxyz(0, 0, 1, 0)) == Approx(pi).epsilon(eps<T>(2)));
}

TEMPLATE_TEST_CASE("angular_distance agrees with the long double reference", "[geometry][angular_distance]", float, double) {
  using T = TestType;
  quatkit_test::rng g(808);
  LD worst = 0, worst_small = 0, worst_pi = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>();
    const T d = angular_distance(a, b);
    worst = std::max(worst, std::fabs(d - ref_angular_distance(a, b)));
    CHECK(d >= 0);
    CHECK(d <= static_cast<T>(pi_ld) * (1 + eps<T>(1)));
    CHECK(angular_distance(b, a) == d);   // symmetric
    CHECK(angular_distance(-a, b) == d);  // sign-invariant
    CHECK(angular_distance(a, -b) == d);
    CHECK(std::fabs(angular_distance(T(3) * a, T(0.25) * b) - d) <= eps<T>(8));  // norms do not matter
    // triangle inequality on SO(3)
    const quaternion<T> c = g.unit_quaternion<T>();
    CHECK(angular_distance(a, c) <= angular_distance(a, b) + angular_distance(b, c) + eps<T>(16));
    // small and near-π separations
    const vec3<T> n = g.unit_vector<T>();
    const quaternion<T> bs = a * from_axis_angle(n, static_cast<T>(std::pow(10.0, g.uniform(-9, -2))));
    worst_small = std::max(worst_small, std::fabs(angular_distance(a, bs) - ref_angular_distance(a, bs)));
    const quaternion<T> bp = a * from_axis_angle(n, static_cast<T>(pi_ld - std::pow(10.0L, static_cast<LD>(g.uniform(-9, -2)))));
    worst_pi = std::max(worst_pi, std::fabs(angular_distance(a, bp) - ref_angular_distance(a, bp)));
  }
  CHECK(worst <= eps<T>(8));
  CHECK(worst_small <= eps<T>(8));
  CHECK(worst_pi <= eps<T>(8));
  std::printf("accuracy geometry angular_distance_random %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
  std::printf("accuracy geometry angular_distance_small %s: %.3g\n", type_name<T>(), static_cast<double>(worst_small));
  std::printf("accuracy geometry angular_distance_nearpi %s: %.3g\n", type_name<T>(), static_cast<double>(worst_pi));
}

TEMPLATE_TEST_CASE("angular_distance: fallbacks and checked form", "[geometry][angular_distance][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Q q = from_axis_angle(vec3<T>{1, 0, 0}, T(0.5));
  CHECK(angular_distance(Q::zero(), q) == Approx(T(0.5)).epsilon(eps<T>(4)));  // zero counts as identity
  CHECK(std::isnan(angular_distance(Q::from_wxyz(nan, 0, 0, 0), q)));
  CHECK(std::isnan(angular_distance(q, Q::from_wxyz(1, inf, 0, 0))));
  CHECK(try_angular_distance(q, q).value() == angular_distance(q, q));
  const auto za = try_angular_distance(Q::zero(), q);
  CHECK(za.error().code == errc::zero_norm);
  CHECK(std::string(za.error().message).find("`a`") != std::string::npos);
  const auto zb = try_angular_distance(q, Q::zero());
  CHECK(zb.error().code == errc::zero_norm);
  CHECK(std::string(zb.error().message).find("`b`") != std::string::npos);
  CHECK(try_angular_distance(Q::from_wxyz(nan, 0, 0, 0), q).error().code == errc::non_finite);
  CHECK(try_angular_distance(q, Q::from_wxyz(0, 0, -inf, 0)).error().code == errc::non_finite);
}

// ---------------------------------------------------------------------------
// from_two_vectors
// ---------------------------------------------------------------------------

namespace {
// Checks q is the minimal rotation from `from` to `to`; returns the residual
// ‖q û − v̂‖ (long double) and accumulates the angle error.
template <class T> LD check_minimal_rotation(const quaternion<T>& q, const vec3<T>& from, const vec3<T>& to, LD& angle_err) {
  const vec3<LD> u = unit_ld(ld(from)), v = unit_ld(ld(to));
  const quaternion<LD> ql = ld(q);
  const vec3<LD> moved = rotate_sandwich(ql, u);
  CHECK(is_unit(q, eps<T>(4)));
  CHECK(q.w >= 0);  // angle ≤ π
  // the axis is perpendicular to both vectors (minimal rotation)
  CHECK(std::fabs(dot(ql.vector(), u)) <= eps<T>(8));
  CHECK(std::fabs(dot(ql.vector(), v)) <= eps<T>(8));
  const LD theta = 2 * std::atan2(norm_ld(ql.vector()), std::fabs(ql.w));
  angle_err = std::max(angle_err, std::fabs(theta - ref_vector_angle(from, to)));
  return norm_ld(moved - v);
}
}  // namespace

TEMPLATE_TEST_CASE("from_two_vectors: random pairs, any lengths", "[geometry][from_two_vectors]", float, double) {
  using T = TestType;
  quatkit_test::rng g(77);
  LD worst = 0, worst_angle = 0, worst_near_anti = 0, worst_near_par = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const vec3<T> a = g.vector<T>(), b = g.vector<T>();
    if (norm(a) < T(1e-3) || norm(b) < T(1e-3)) continue;
    const quaternion<T> q = from_two_vectors(a, b);
    worst = std::max(worst, check_minimal_rotation(q, a, b, worst_angle));
    // the rotation is the sheet's Rot_[θ, n] with n = a × b, θ = ∠(a, b), in long double.
    // Forward error: the axis has condition number ~1/(2cos(θ/2)) — a relative
    // ε in the inputs tilts it by ε/sin θ — so the bound grows towards
    // anti-parallel (the residual above stays at a few ulp regardless).
    const LD theta = ref_vector_angle(a, b);
    CHECK(sign_free_distance(q, from_axis_angle(cross(ld(a), ld(b)), theta)) <= eps<T>(4) * (1 + 1 / std::cos(theta / 2)));
    // δ ∈ [1e-9, 1e-3] rad from anti-parallel and from parallel
    const vec3<T> n = g.unit_vector<T>();
    const vec3<LD> nl = ld(n);
    const vec3<LD> m = unit_ld(cross(nl, ld(g.unit_vector<T>())));  // ⊥ n
    const LD delta = std::pow(10.0L, static_cast<LD>(g.uniform(-9, -3)));
    const vec3<LD> anti = -std::cos(delta) * nl + std::sin(delta) * m, par = std::cos(delta) * nl + std::sin(delta) * m;
    const vec3<T> to_anti{static_cast<T>(anti.x), static_cast<T>(anti.y), static_cast<T>(anti.z)};
    const vec3<T> to_par{static_cast<T>(par.x), static_cast<T>(par.y), static_cast<T>(par.z)};
    LD unused = 0;
    worst_near_anti = std::max(worst_near_anti, check_minimal_rotation(from_two_vectors(n, to_anti), n, to_anti, worst_angle));
    worst_near_par = std::max(worst_near_par, check_minimal_rotation(from_two_vectors(T(3) * n, to_par), n, to_par, unused));
  }
  CHECK(worst <= eps<T>(4));
  CHECK(worst_near_anti <= eps<T>(4));
  CHECK(worst_near_par <= eps<T>(4));
  CHECK(worst_angle <= eps<T>(4));
  std::printf("accuracy geometry from_two_vectors_residual %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
  std::printf("accuracy geometry from_two_vectors_residual_near_antiparallel %s: %.3g\n", type_name<T>(),
              static_cast<double>(worst_near_anti));
  std::printf("accuracy geometry from_two_vectors_residual_near_parallel %s: %.3g\n", type_name<T>(),
              static_cast<double>(worst_near_par));
  std::printf("accuracy geometry from_two_vectors_angle %s: %.3g\n", type_name<T>(), static_cast<double>(worst_angle));
}

TEMPLATE_TEST_CASE("from_two_vectors: parallel, anti-parallel, 1e-9 from either", "[geometry][from_two_vectors][edge]", float,
                   double) {
  using T = TestType;
  using Q = quaternion<T>;
  // parallel → identity, exactly
  CHECK(from_two_vectors(vec3<T>{1, 2, 3}, vec3<T>{2, 4, 6}) == Q::identity());
  CHECK(from_two_vectors(vec3<T>{0, 0, 5}, vec3<T>{0, 0, 1}) == Q::identity());
  // exactly anti-parallel → [0, axis]: e_k of the smallest |from_k|, made ⊥ from
  CHECK(from_two_vectors(vec3<T>{1, 0, 0}, vec3<T>{-3, 0, 0}) == Q::from_wxyz(0, 0, 1, 0));
  CHECK(from_two_vectors(vec3<T>{-2, 0, 0}, vec3<T>{1, 0, 0}) == Q::from_wxyz(0, 0, 1, 0));
  CHECK(from_two_vectors(vec3<T>{0, 1, 0}, vec3<T>{0, -1, 0}) == Q::from_wxyz(0, 1, 0, 0));
  CHECK(from_two_vectors(vec3<T>{0, 0, 2}, vec3<T>{0, 0, -1}) == Q::from_wxyz(0, 1, 0, 0));
  {
    const vec3<T> f{1, 2, 3};
    const Q q = from_two_vectors(f, T(-2) * f);
    // independent: x is the least-aligned axis; e_x − u_x u normalized, in long double
    const vec3<LD> u = unit_ld(ld(f));
    const vec3<LD> axis = unit_ld(vec3<LD>{1, 0, 0} - u.x * u);
    CHECK(q.w == 0);
    CHECK(sign_free_distance(q, quaternion<LD>::pure(axis)) <= eps<T>(4));
    CHECK(norm_ld(rotate_sandwich(ld(q), u) + u) <= eps<T>(4));
  }
  // 1e-9 rad from anti-parallel, exact inputs: [cos, sin] of (π − 1e-9)/2 about +z, to full precision
  // (the textbook [1 + u·v, u × v] gives w = 0 here: a 1e-9 rad error)
  const T tiny = T(1e-9);
  const Q qa = from_two_vectors(vec3<T>{1, 0, 0}, vec3<T>{-1, tiny, 0});
  CHECK(qa.w == Approx(tiny / 2).epsilon(eps<T>(4)));
  CHECK(qa.x == 0);
  CHECK(qa.y == 0);
  CHECK(qa.z == Approx(1).epsilon(eps<T>(2)));
  // … and with the perpendicular part along an oblique direction
  const Q qo = from_two_vectors(vec3<T>{0, 0, 2}, vec3<T>{tiny, -2 * tiny, -1});
  LD angle_err = 0;
  CHECK(check_minimal_rotation(qo, vec3<T>{0, 0, 2}, vec3<T>{tiny, -2 * tiny, -1}, angle_err) <= eps<T>(4));
  CHECK(angle_err <= eps<T>(4));
  // 1e-9 rad from parallel: [1, (0, 0, 5e-10)] with full relative precision in z
  const Q qp = from_two_vectors(vec3<T>{1, 0, 0}, vec3<T>{1, tiny, 0});
  CHECK(qp.w == 1);
  CHECK(qp.z == Approx(tiny / 2).epsilon(eps<T>(4)));
  // 90° exactly
  CHECK(sign_free_distance(from_two_vectors(vec3<T>{1, 0, 0}, vec3<T>{0, 1, 0}),
              from_axis_angle(vec3<T>{0, 0, 1}, static_cast<T>(pi_ld / 2))) <= eps<T>(2));
  // huge and subnormal lengths give the same rotation as unit ones
  const T big = std::numeric_limits<T>::max() / 4, sub = std::numeric_limits<T>::denorm_min() * 64;
  const Q ref = from_two_vectors(vec3<T>{1, 2, 0}, vec3<T>{0, -1, 3});
  CHECK(sign_free_distance(from_two_vectors(vec3<T>{big, 2 * big, 0}, vec3<T>{0, -sub, 3 * sub}), ref) <= eps<T>(4));
}

TEMPLATE_TEST_CASE("from_two_vectors: fallbacks and checked form", "[geometry][from_two_vectors][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const vec3<T> z{0, 0, 0}, a{1, 2, 3};
  CHECK(from_two_vectors(z, a) == Q::identity());
  CHECK(from_two_vectors(a, z) == Q::identity());
  CHECK(std::isnan(from_two_vectors(vec3<T>{nan, 0, 1}, a).w));
  CHECK(std::isnan(from_two_vectors(a, vec3<T>{inf, 0, 0}).w));
  const auto ef = try_from_two_vectors(z, a);
  REQUIRE_FALSE(ef.has_value());
  CHECK(ef.error().code == errc::zero_norm);
  CHECK(std::string(ef.error().message) == "from_two_vectors: `from` is the zero vector");
  const auto et = try_from_two_vectors(a, z);
  CHECK(et.error().code == errc::zero_norm);
  CHECK(std::string(et.error().message).find("`to`") != std::string::npos);
  CHECK(try_from_two_vectors(vec3<T>{nan, 0, 0}, a).error().code == errc::non_finite);
  CHECK(std::string(try_from_two_vectors(a, vec3<T>{0, -inf, 0}).error().message).find("`to`") != std::string::npos);
  CHECK(try_from_two_vectors(a, -a).value() == from_two_vectors(a, -a));  // anti-parallel is not an error
}

// ---------------------------------------------------------------------------
// look_rotation
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("look_rotation: −Z to forward, +Y to up's orthogonal part (GLM quatLookAtRH)", "[geometry][look_rotation]",
                   float, double) {
  using T = TestType;
  quatkit_test::rng g(4096);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const vec3<T> f = g.vector<T>(), up = g.vector<T>();
    if (norm(f) < T(0.1) || norm(cross(f, up)) < T(0.1) * norm(f) * norm(up)) continue;  // keep up away from forward
    // independent frame in long double, GLM's construction: right = f × up, up' = right × f
    const vec3<LD> fl = unit_ld(ld(f)), right = unit_ld(cross(fl, ld(up))), up_ortho = cross(right, fl);
    const quaternion<T> q = look_rotation(f, up);
    CHECK(is_unit(q, eps<T>(4)));
    CHECK(q.w >= 0);
    const mat3<T> m = to_mat3(q);  // columns = images of the local axes
    const vec3<LD> cx{m.at(0, 0), m.at(1, 0), m.at(2, 0)}, cy{m.at(0, 1), m.at(1, 1), m.at(2, 1)},
        cz{m.at(0, 2), m.at(1, 2), m.at(2, 2)};
    worst = std::max({worst, norm_ld(cx - right), norm_ld(cy - up_ortho), norm_ld(cz + fl)});
    // +Z forward variant: +Z → f, +Y → up', +X → up × f
    const quaternion<T> p = look_rotation(f, up, look_forward::positive_z);
    worst = std::max({worst, norm_ld(rotate_sandwich(ld(p), vec3<LD>{0, 0, 1}) - fl),
                      norm_ld(rotate_sandwich(ld(p), vec3<LD>{0, 1, 0}) - up_ortho),
                      norm_ld(rotate_sandwich(ld(p), vec3<LD>{1, 0, 0}) + right)});
    // the two conventions differ by a half turn about local Y
    CHECK(sign_free_distance(p, q * quaternion<T>::from_wxyz(0, 0, 1, 0)) <= eps<T>(8));
  }
  CHECK(worst <= eps<T>(8));
  std::printf("accuracy geometry look_rotation_axes %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("look_rotation: named cases and degenerate input", "[geometry][look_rotation][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T pi = static_cast<T>(pi_ld);
  const vec3<T> X{1, 0, 0}, Y{0, 1, 0}, Z{0, 0, 1};
  CHECK(sign_free_distance(look_rotation(-Z, Y), Q::identity()) <= eps<T>(1));  // the default camera
  CHECK(sign_free_distance(look_rotation(Z, Y, look_forward::positive_z), Q::identity()) <= eps<T>(1));
  CHECK(sign_free_distance(look_rotation(X, Y), from_axis_angle(Y, -pi / 2)) <= eps<T>(2));  // turn right
  CHECK(sign_free_distance(look_rotation(Z, Y), from_axis_angle(Y, pi)) <= eps<T>(2));       // turn around
  CHECK(sign_free_distance(look_rotation(T(5) * (-Z), T(0.1) * (Y + Z)), Q::identity()) <= eps<T>(2));  // lengths, non-⊥ up
  // degenerate: up parallel to forward, or zero → the least-aligned basis axis as up
  const Q down = look_rotation(-Y, Y);
  CHECK(sign_free_distance(down, look_rotation(-Y, X)) <= eps<T>(2));  // looking along ±Y: up becomes +X
  CHECK(norm(rotate(down, -Z) + Y) <= eps<T>(4));
  CHECK(norm(rotate(down, Y) - X) <= eps<T>(4));
  CHECK(sign_free_distance(look_rotation(X, -X), look_rotation(X, Y)) <= eps<T>(2));   // along ±X: +Y
  CHECK(sign_free_distance(look_rotation(Z, Z), look_rotation(Z, X)) <= eps<T>(2));    // along ±Z: +X
  CHECK(sign_free_distance(look_rotation(X, vec3<T>{0, 0, 0}), look_rotation(X, Y)) <= eps<T>(2));
  const vec3<T> f{1, 2, 3};
  CHECK(is_unit(look_rotation(f, T(-2) * f), eps<T>(4)));
  CHECK(look_rotation(vec3<T>{0, 0, 0}, Y) == Q::identity());
  // nearly but not exactly parallel is fine (1e-3 rad)
  const vec3<T> up_close{T(1e-3), 1, 0};
  REQUIRE(try_look_rotation(Y, up_close).has_value());
  CHECK(norm(rotate(*try_look_rotation(Y, up_close), -Z) - Y) <= eps<T>(4));
  // checked form
  CHECK(try_look_rotation(-Y, Y).error().code == errc::parallel_vectors);
  CHECK(std::string(try_look_rotation(-Y, Y).error().message) == "look_rotation: `up` is parallel to `forward`");
  CHECK(try_look_rotation(f, T(3) * f).error().code == errc::parallel_vectors);
  CHECK(try_look_rotation(vec3<T>{0, 0, 0}, Y).error().code == errc::zero_norm);
  CHECK(std::string(try_look_rotation(vec3<T>{0, 0, 0}, Y).error().message).find("`forward`") != std::string::npos);
  CHECK(try_look_rotation(X, vec3<T>{0, 0, 0}).error().code == errc::zero_norm);
  const T nan = std::numeric_limits<T>::quiet_NaN();
  CHECK(try_look_rotation(vec3<T>{nan, 0, 0}, Y).error().code == errc::non_finite);
  CHECK(try_look_rotation(X, vec3<T>{0, nan, 0}).error().code == errc::non_finite);
  CHECK(std::isnan(look_rotation(vec3<T>{nan, 0, 1}, Y).w));
  CHECK(std::isnan(look_rotation(X, vec3<T>{0, nan, 0}).w));  // a NaN `up` propagates too, not hidden by the fallback
  CHECK(try_look_rotation(X, Y, look_forward::positive_z).value() == look_rotation(X, Y, look_forward::positive_z));
}

// ---------------------------------------------------------------------------
// swing–twist
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("swing–twist: q = swing · twist, twist about the axis, swing ⊥ it", "[geometry][swing_twist]", float,
                   double) {
  using T = TestType;
  quatkit_test::rng g(1234);
  LD worst_recompose = 0, worst_twist_axis = 0, worst_swing_perp = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const vec3<T> axis = static_cast<T>(g.uniform(0.01, 100)) * g.unit_vector<T>();
    const swing_twist<T> st = decompose_swing_twist(q, axis);
    const vec3<LD> a = unit_ld(ld(axis));
    // recomposition: the same quaternion, sign included
    const quaternion<LD> back = ld(st.swing) * ld(st.twist);
    worst_recompose = std::max(worst_recompose, std::max({std::fabs(back.w - q.w), std::fabs(back.x - q.x),
                                                          std::fabs(back.y - q.y), std::fabs(back.z - q.z)}));
    // twist: vector part ∥ axis; swing: vector part ⊥ axis, w ≥ 0
    const vec3<LD> tv = ld(st.twist.vector());
    worst_twist_axis = std::max(worst_twist_axis, norm_ld(cross(tv, a)));
    worst_swing_perp = std::max(worst_swing_perp, std::fabs(dot(ld(st.swing.vector()), a)));
    CHECK(st.swing.w >= 0);
    CHECK(is_unit(st.swing, eps<T>(4)));
    CHECK(is_unit(st.twist, eps<T>(4)));
    // independent: the swing is the minimal rotation taking the axis to q(axis)
    CHECK(sign_free_distance(st.swing, from_two_vectors(axis, rotate(q, axis))) <= eps<T>(64));
    // sign: −q has the same swing and the negated twist
    const swing_twist<T> neg = decompose_swing_twist(-q, axis);
    CHECK(neg.swing == st.swing);
    CHECK(neg.twist == -st.twist);
  }
  CHECK(worst_recompose <= eps<T>(4));
  CHECK(worst_twist_axis <= eps<T>(4));
  CHECK(worst_swing_perp <= eps<T>(4));
  std::printf("accuracy geometry swing_twist_recompose %s: %.3g\n", type_name<T>(), static_cast<double>(worst_recompose));
  std::printf("accuracy geometry swing_twist_twist_axis %s: %.3g\n", type_name<T>(), static_cast<double>(worst_twist_axis));
  std::printf("accuracy geometry swing_twist_swing_perpendicular %s: %.3g\n", type_name<T>(),
              static_cast<double>(worst_swing_perp));
}

TEMPLATE_TEST_CASE("swing–twist: pure twists, pure swings, the 180° swing, edge cases", "[geometry][swing_twist][edge]", float,
                   double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T pi = static_cast<T>(pi_ld);
  quatkit_test::rng g(55);
  for (int i = 0; i < 1000; ++i) {
    const vec3<T> axis = g.unit_vector<T>();
    // q about the axis: swing = identity, twist = q
    const Q about = from_axis_angle(axis, static_cast<T>(g.uniform(-3.1, 3.1)));
    const swing_twist<T> s1 = decompose_swing_twist(about, T(2) * axis);
    CHECK(sign_free_distance(s1.swing, Q::identity()) <= eps<T>(4));
    CHECK(sign_free_distance(s1.twist, about) <= eps<T>(4));
    // q about a perpendicular axis: twist = identity, swing = q (angles up to and including π)
    const vec3<T> perp = normalized(cross(axis, g.unit_vector<T>()));
    const T beta = i % 10 == 0 ? pi : static_cast<T>(g.uniform(-3.1, 3.1));
    const Q across = from_axis_angle(perp, beta);
    const swing_twist<T> s2 = decompose_swing_twist(across, axis);
    if (beta == pi) {  // the degenerate case, whatever rounding left in the projection
      CHECK(s2.twist == Q::identity());
      CHECK(s2.swing == across);
    } else {
      // perp ⊥ axis only to rounding (~ulp); the twist amplifies that by
      // 1/|w| as the swing approaches 180° (ill-conditioned there)
      const T tol = eps<T>(4) / std::fabs(across.w);
      CHECK(sign_free_distance(s2.twist, Q::identity()) <= tol);
      CHECK(sign_free_distance(s2.swing, across) <= tol);
    }
  }
  // the degenerate 180° swing: twist = identity, swing = q, exactly
  const Q half = Q::from_wxyz(0, 1, 0, 0);
  const swing_twist<T> d = decompose_swing_twist(half, vec3<T>{0, 0, 1});
  CHECK(d.twist == Q::identity());
  CHECK(d.swing == half);
  const Q half_oblique = Q::pure(normalized(vec3<T>{1, -1, 0}));
  CHECK(decompose_swing_twist(half_oblique, vec3<T>{1, 1, 5}).twist == Q::identity());
  // a 180° swing composed with a twist cannot be told apart from other twists: still twist = identity
  const Q mixed = half * from_axis_angle(vec3<T>{0, 0, 1}, T(0.7));
  CHECK(decompose_swing_twist(mixed, vec3<T>{0, 0, 1}).twist == Q::identity());
  // identity
  const swing_twist<T> idd = decompose_swing_twist(Q::identity(), vec3<T>{0, 1, 0});
  CHECK(idd.swing == Q::identity());
  CHECK(idd.twist == Q::identity());
  // non-unit q: the twist is unit, the swing carries the norm, recomposition holds
  const Q q = from_axis_angle(vec3<T>{1, 2, 3}, T(1.1)) * from_axis_angle(vec3<T>{0, 0, 1}, T(0.4));
  const swing_twist<T> u = decompose_swing_twist(q, vec3<T>{0, 0, 1});
  const swing_twist<T> s = decompose_swing_twist(T(3) * q, vec3<T>{0, 0, 1});
  CHECK(approx_equal(s.twist, u.twist, eps<T>(4)));
  CHECK(approx_equal(s.swing, T(3) * u.swing, eps<T>(16)));
  CHECK(approx_equal(s.swing * s.twist, T(3) * q, eps<T>(16)));
  // fallbacks and checked form
  const swing_twist<T> z = decompose_swing_twist(q, vec3<T>{0, 0, 0});
  CHECK(z.swing == q);
  CHECK(z.twist == Q::identity());
  const T nan = std::numeric_limits<T>::quiet_NaN();
  CHECK(std::isnan(decompose_swing_twist(Q::from_wxyz(nan, 0, 0, 0), vec3<T>{0, 0, 1}).twist.w));
  const auto ea = try_decompose_swing_twist(q, vec3<T>{0, 0, 0});
  CHECK(ea.error().code == errc::zero_norm);
  CHECK(std::string(ea.error().message).find("`axis`") != std::string::npos);
  CHECK(try_decompose_swing_twist(Q::zero(), vec3<T>{0, 0, 1}).error().code == errc::zero_norm);
  CHECK(try_decompose_swing_twist(Q::from_wxyz(nan, 0, 0, 0), vec3<T>{0, 0, 1}).error().code == errc::non_finite);
  CHECK(try_decompose_swing_twist(q, vec3<T>{0, nan, 0}).error().code == errc::non_finite);
  const auto ok = try_decompose_swing_twist(q, vec3<T>{0, 0, 1});
  REQUIRE(ok.has_value());
  CHECK(ok->swing == u.swing);
  CHECK(ok->twist == u.twist);
}

TEMPLATE_TEST_CASE("a look_forward value outside the enum is reported by try_look_rotation", "[geometry][edge]", float, double) {
  using T = TestType;
  const look_forward bad = static_cast<look_forward>(5);
  const vec3<T> forward{1, 0, 0}, up{0, 1, 0};
  const auto r = try_look_rotation(forward, up, bad);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().code == errc::invalid_argument);
  CHECK(std::string(r.error().message).rfind("look_rotation: `convention`", 0) == 0);
  CHECK(look_rotation(forward, up, bad) == look_rotation(forward, up, look_forward::positive_z));  // the unchecked form's reading
}
