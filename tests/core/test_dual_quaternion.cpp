// Dual quaternions (dual_quaternion.hpp).  Specification: σ = q + ε ½ t q
// acts as its pose; the product follows pose composition; the conjugates,
// norm, normalization (both constraints), inverse, exp, log and powers obey
// their algebraic identities; the flat orders are gl-matrix quat2's and
// scipy's; checked forms report zero and non-finite input.
#include <quatkit/dual_quaternion.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::LD;

namespace {

template <class T> pose<T> random_pose(quatkit_test::rng& g) {
  return pose<T>::from_rotation_translation(g.unit_quaternion<T>(), g.vector<T>(5));
}
template <class T> dual_quaternion<T> random_dq(quatkit_test::rng& g) {
  return {g.any_quaternion<T>(1), g.any_quaternion<T>(1)};
}
template <class T> T dq_diff(const dual_quaternion<T>& a, const dual_quaternion<T>& b) {
  return static_cast<T>(std::fmax(quatkit_test::max_abs_diff(a.real, b.real), quatkit_test::max_abs_diff(a.dual, b.dual)));
}
template <class T> T vec_diff(const vec3<T>& a, const vec3<T>& b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

}  // namespace

TEMPLATE_TEST_CASE("pose -> dual quaternion -> pose round trip, and the point sandwich", "[dual_quaternion]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1401);
  for (int i = 0; i < 2000; ++i) {
    const pose<T> p = random_pose<T>(g);
    const dual_quaternion<T> s = from_pose(p);
    CHECK(is_unit(s));
    CHECK(approx_equal(to_pose(s), p, eps<T>(32)));
    // σ (1 + ε x) σ̄ = 1 + ε (R x + t): the textbook action, written out here.
    const vec3<T> x = g.vector<T>(5);
    const dual_quaternion<T> point{quaternion<T>::identity(), quaternion<T>::pure(x)};
    const dual_quaternion<T> moved = s * point * combined_conjugate(s);
    CHECK(vec_diff(moved.dual.vector(), transform_point(p, x)) <= eps<T>(128));
    CHECK(vec_diff(transform_point(s, x), transform_point(p, x)) <= eps<T>(64));
  }
}

TEMPLATE_TEST_CASE("the product composes like poses: from_pose(a * b) = from_pose(a) from_pose(b)", "[dual_quaternion]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1402);
  for (int i = 0; i < 2000; ++i) {
    const pose<T> a = random_pose<T>(g), b = random_pose<T>(g);
    CHECK(dq_diff(from_pose(a * b), from_pose(a) * from_pose(b)) <= eps<T>(64));
    CHECK(dq_diff(from_pose(inverse(a)), quaternion_conjugate(from_pose(a))) <= eps<T>(32));
  }
}

TEMPLATE_TEST_CASE("the three conjugates and the dual norm", "[dual_quaternion]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1403);
  for (int i = 0; i < 1000; ++i) {
    const dual_quaternion<T> a = random_dq<T>(g), b = random_dq<T>(g);
    // (ab)* = b* a* for the quaternion conjugate and the combined one; the
    // dual-number conjugate is a homomorphism.
    CHECK(dq_diff(quaternion_conjugate(a * b), quaternion_conjugate(b) * quaternion_conjugate(a)) <= eps<T>(16));
    CHECK(dq_diff(combined_conjugate(a * b), combined_conjugate(b) * combined_conjugate(a)) <= eps<T>(16));
    CHECK(dq_diff(dual_conjugate(a * b), dual_conjugate(a) * dual_conjugate(b)) <= eps<T>(16));
    // σ σ* = ‖σ‖² is a real dual number: r·r + ε 2 r·d, no vector parts.
    const dual_quaternion<T> nn = a * quaternion_conjugate(a);
    const dual_number<T> n2 = squared_norm(a);
    CHECK(std::fabs(nn.real.w - n2.real) <= eps<T>(8));
    CHECK(std::fabs(nn.dual.w - n2.dual) <= eps<T>(16));
    CHECK(std::fabs(nn.real.x) + std::fabs(nn.real.y) + std::fabs(nn.real.z) <= eps<T>(16));
    CHECK(std::fabs(nn.dual.x) + std::fabs(nn.dual.y) + std::fabs(nn.dual.z) <= eps<T>(32));
    // ‖σ‖² = (‖σ‖)² in dual arithmetic: (n + εm)² = n² + ε 2nm.
    const dual_number<T> n = norm(a);
    CHECK(std::fabs(n.real * n.real - n2.real) <= eps<T>(8) * n2.real);
    CHECK(std::fabs(2 * n.real * n.dual - n2.dual) <= eps<T>(16) * (1 + std::fabs(n2.dual)));
  }
}

TEMPLATE_TEST_CASE("normalized meets both constraints and keeps the motion of a scaled unit", "[dual_quaternion]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1404);
  for (int i = 0; i < 2000; ++i) {
    const dual_quaternion<T> a = random_dq<T>(g);
    const dual_quaternion<T> u = normalized(a);
    CHECK(std::fabs(norm(u.real) - 1) <= eps<T>(4));
    CHECK(std::fabs(dot(u.real, u.dual)) <= eps<T>(16));
    CHECK(dq_diff(normalized(u), u) <= eps<T>(8));
    // k σ for a unit σ and k > 0 normalizes back to σ.
    const pose<T> p = random_pose<T>(g);
    const T k = static_cast<T>(g.uniform(0.1, 10));
    CHECK(approx_equal(to_pose(normalized(k * from_pose(p))), p, eps<T>(64)));
    CHECK(approx_equal(*try_to_pose(k * from_pose(p)), p, eps<T>(64)));
  }
}

TEMPLATE_TEST_CASE("inverse: σ σ⁻¹ = σ⁻¹ σ = 1 for any real part that is not zero", "[dual_quaternion]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1405);
  for (int i = 0; i < 1000; ++i) {
    const dual_quaternion<T> a = random_dq<T>(g);
    if (norm(a.real) < T(0.2)) continue;
    const T tol = eps<T>(256) / squared_norm(a.real);
    CHECK(dq_diff(a * inverse(a), dual_quaternion<T>::identity()) <= tol);
    CHECK(dq_diff(inverse(a) * a, dual_quaternion<T>::identity()) <= tol);
    CHECK(dq_diff(*try_inverse(a), inverse(a)) <= tol);
  }
}

TEMPLATE_TEST_CASE("exp and log: inverse of each other, exp of a sum of commuting parts, powers add", "[dual_quaternion]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1406);
  for (int i = 0; i < 2000; ++i) {
    const pose<T> p = random_pose<T>(g);
    const dual_quaternion<T> s = from_pose(p);
    const dual_quaternion<T> l = log(s);
    CHECK(l.real.w == Approx(0).margin(eps<T>(4)));
    CHECK(l.dual.w == Approx(0).margin(eps<T>(16)));
    CHECK(norm(l.real.vector()) <= quatkit_test::pi<T> / 2 + eps<T>(4));  // the short side
    CHECK(same_motion(exp(l), s, eps<T>(64)));
    // pow(σ, a) pow(σ, b) = pow(σ, a + b) and pow(σ, ½)² = σ.
    const T ta = static_cast<T>(g.uniform(-1, 1)), tb = static_cast<T>(g.uniform(-1, 1));
    CHECK(same_motion(pow(s, ta) * pow(s, tb), pow(s, ta + tb), eps<T>(256)));
    const dual_quaternion<T> half = pow(s, T(0.5));
    CHECK(same_motion(half * half, s, eps<T>(128)));
    CHECK(pow(s, T(0)) == dual_quaternion<T>::identity());
    // The power series: exp(X) = Σ Xⁿ/n!, summed here to 30 terms for a small X.
    const dual_quaternion<T> x = T(0.3) * random_dq<T>(g);
    dual_quaternion<T> term = dual_quaternion<T>::identity(), sum = term;
    for (int n = 1; n < 30; ++n) {
      term = (T(1) / T(n)) * (term * x);
      sum = sum + term;
    }
    CHECK(dq_diff(exp(x), sum) <= eps<T>(32));
    // Non-unit σ: exp(log σ) = ±σ, the dual norm included.
    const dual_quaternion<T> a = random_dq<T>(g);
    if (norm(a.real) > T(0.2)) CHECK(same_motion(exp(log(a)), a, eps<T>(256) / squared_norm(a.real)));
  }
}

TEMPLATE_TEST_CASE("exp and log at the edges: zero, tiny, half turn, pure translation", "[dual_quaternion][edge]", float, double) {
  using T = TestType;
  CHECK(exp(dual_quaternion<T>{quaternion<T>::zero(), quaternion<T>::zero()}) == dual_quaternion<T>::identity());
  const dual_quaternion<T> zero_log = log(dual_quaternion<T>::identity());
  CHECK(zero_log == dual_quaternion<T>(dual_quaternion<T>{quaternion<T>::zero(), quaternion<T>::zero()}));
  // A pure translation: log = ε t/2, exactly lerp-like.
  const pose<T> tr = pose<T>::from_translation({2, -4, 6});
  const dual_quaternion<T> lt = log(from_pose(tr));
  CHECK(vec_diff(lt.dual.vector(), vec3<T>{1, -2, 3}) <= eps<T>(8));
  CHECK(norm(lt.real.vector()) == 0);
  // Tiny and half-turn rotations with a translation off the axis.
  for (T angle : {T(1e-7), T(1e-3), T(0.124), T(0.126), quatkit_test::pi<T>}) {
    const T h = angle / 2;
    const pose<T> p{quaternion<T>::from_wxyz(std::cos(h), 0, std::sin(h), 0), {1, 2, 3}};
    INFO(angle);
    CHECK(same_motion(exp(log(from_pose(p))), from_pose(p), eps<T>(64)));
  }
  // −σ has the same log (the short side).
  quatkit_test::rng g(1407);
  const dual_quaternion<T> s = from_pose(random_pose<T>(g));
  CHECK(dq_diff(log(-s), log(s)) <= eps<T>(4));
}

TEMPLATE_TEST_CASE("flat orders: gl-matrix quat2 and scipy's dual_quat", "[dual_quaternion]", float, double) {
  using T = TestType;
  // scipy's own docs example (RigidTransform.from_dual_quat, scipy 1.16):
  // real part then dual part, each scalar last; its as_matrix() begins with
  // the row [0.79398752, -0.60213598, -0.08376202, 0.24605262].
  const dual_quaternion<T> s = dual_quaternion<T>::from_xyzw_xyzw(
      {T(0.0617101), T(-0.06483886), T(0.31432811), T(0.94508498), T(0.04985168), T(-0.26119618), T(0.1691491), T(-0.07743254)});
  const pose<T> p = *try_to_pose(s);
  CHECK(transform_point(p, vec3<T>{1, 0, 0}).x - p.translation.x == Approx(0.79398752).margin(2e-7));
  CHECK(transform_point(p, vec3<T>{0, 1, 0}).x - p.translation.x == Approx(-0.60213598).margin(2e-7));
  CHECK(p.translation.x == Approx(0.24605262).margin(2e-7));
  // gl-matrix's quat2.fromRotationTranslation writes dq[4..7] = ½ t q in xyzw:
  // for q = identity and t = (2, 4, 6) that is [1, 2, 3, 0].
  const std::array<T, 8> gl = from_pose(pose<T>::from_translation({2, 4, 6})).to_xyzw_xyzw();
  CHECK(gl == std::array<T, 8>{0, 0, 0, 1, 1, 2, 3, 0});
  const std::array<T, 8> first = from_pose(pose<T>::from_translation({2, 4, 6})).to_wxyz_wxyz();
  CHECK(first == std::array<T, 8>{1, 0, 0, 0, 0, 1, 2, 3});
  CHECK(dual_quaternion<T>::from_wxyz_wxyz(first) == dual_quaternion<T>::from_xyzw_xyzw(gl));
}

TEMPLATE_TEST_CASE("checked forms report zero real parts and non-finite input, never NaN", "[dual_quaternion][edge]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const dual_quaternion<T> zero_real{quaternion<T>::zero(), quaternion<T>::from_wxyz(1, 2, 3, 4)};
  const dual_quaternion<T> with_nan{quaternion<T>::identity(), quaternion<T>::from_wxyz(0, nan, 0, 0)};
  CHECK(try_normalized(zero_real).error().code == errc::zero_norm);
  CHECK(try_normalized(with_nan).error().code == errc::non_finite);
  CHECK(try_inverse(zero_real).error().code == errc::zero_norm);
  CHECK(try_log(zero_real).error().code == errc::zero_norm);
  CHECK(try_to_pose(zero_real).error().code == errc::zero_norm);
  CHECK(try_pow(dual_quaternion<T>::identity(), nan).error().code == errc::non_finite);
  CHECK(try_exp(with_nan).error().code == errc::non_finite);
  CHECK(std::string(try_log(zero_real).error().message).find("dual_quaternion log") == 0);
  // The unchecked forms' documented finite fallbacks.
  CHECK(normalized(zero_real) == dual_quaternion<T>::identity());
  CHECK(is_finite(log(zero_real)));
  CHECK(is_finite(pow(zero_real, T(0.5))));
  CHECK(is_finite(inverse(zero_real)));
}
