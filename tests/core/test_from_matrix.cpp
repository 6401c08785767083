// Matrix → quaternion (from_matrix.hpp): the inverse of the sheet's §6 M_q
// (Shepperd/Markley "largest of four"), the checked form, the 4×4 form, and
// the nearest-rotation form (Bar-Itzhack), checked against an independent
// polar decomposition computed here by Newton's iteration in long double.
#include <quatkit/from_matrix.hpp>

#include <quatkit/axis_angle.hpp>
#include <quatkit/to_matrix.hpp>

#include <array>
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
using quatkit_test::LD;
using quatkit_test::mat3_ld;
using quatkit_test::matrix_ld;
using quatkit_test::max_abs_diff;
using quatkit_test::polar;
using quatkit_test::sign_free_distance;
using quatkit_test::to_ld;
using quatkit_test::type_name;

namespace {

template <class T> int largest_component(const quaternion<T>& q) {
  const T c[4] = {std::fabs(q.w), std::fabs(q.x), std::fabs(q.y), std::fabs(q.z)};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (c[i] > c[k]) k = i;
  return k;
}

// Which of (trace, m00, m11, m22) is largest: 0 = trace, 1..3 = diagonal.
template <class T> int largest_candidate(const mat3<T>& m) {
  const T c[4] = {m.at(0, 0) + m.at(1, 1) + m.at(2, 2), m.at(0, 0), m.at(1, 1), m.at(2, 2)};
  int k = 0;
  for (int i = 1; i < 4; ++i)
    if (c[i] > c[k]) k = i;
  return k;
}

template <class T> mat3<T> scaled(const mat3<T>& m, T k) {
  mat3<T> r = m;
  for (auto& e : r.m) e *= k;
  return r;
}

// An exact unit quaternion (long double trigonometry) for an axis and angle, rounded to T.
template <class T> quaternion<T> rotation(LD ax, LD ay, LD az, LD angle) {
  const LD n = std::sqrt(ax * ax + ay * ay + az * az);
  const LD s = std::sin(angle / 2) / n;
  return quaternion<T>::from_wxyz(static_cast<T>(std::cos(angle / 2)), static_cast<T>(s * ax), static_cast<T>(s * ay),
                                  static_cast<T>(s * az));
}

// ‖M − R(q)‖_F², long double (R(q) and the polar factor: reference.hpp).
template <class T> LD frobenius_distance2(const mat3_ld& m, const quaternion<T>& q) {
  const mat3_ld r = matrix_ld(q);
  LD e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e += (m.a[i][j] - r.a[i][j]) * (m.a[i][j] - r.a[i][j]);
  return e;
}

}  // namespace

TEMPLATE_TEST_CASE("from_mat3 inverts to_mat3 on random unit quaternions", "[from_matrix]", float, double) {
  using T = TestType;
  quatkit_test::rng g(101);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const quaternion<T> p = from_mat3(to_mat3(q));
    worst = std::fmax(worst, sign_free_distance(p, q));
    CHECK(canonical(p) == p);  // canonical form, bit for bit
    CHECK(p.w >= 0);
    CHECK(is_unit(p, eps<T>(2)));
  }
  std::printf("accuracy from_matrix from_mat3-roundtrip %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(3));
}

TEMPLATE_TEST_CASE("from_mat3 at named angles: 0, 1e-9 rad, 90°, near and at 180°", "[from_matrix][edge]", float, double) {
  using T = TestType;
  const LD pi = 3.14159265358979323846264338327950288L;
  const LD axes[][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, -2, 3}, {-0.3L, 0.1L, 0.9L}, {0, -1, 1}};
  const LD angles[] = {0, 1e-9L, 1e-6L, pi / 2, 2, pi - 1e-3L, pi - 1e-6L, pi - 1e-9L, pi, pi + 1e-7L, -pi / 3};
  LD worst = 0;
  for (const auto& a : axes)
    for (const LD angle : angles) {
      const quaternion<T> q = rotation<T>(a[0], a[1], a[2], angle);
      const quaternion<T> p = from_mat3(to_mat3(q));
      INFO("axis (" << double(a[0]) << ", " << double(a[1]) << ", " << double(a[2]) << "), angle " << double(angle));
      CHECK(sign_free_distance(p, q) <= eps<T>(2));
      CHECK(p.w >= 0);
      worst = std::fmax(worst, sign_free_distance(p, q));
    }
  std::printf("accuracy from_matrix from_mat3-named-angles %s: %.3g\n", type_name<T>(), double(worst));

  // Exact 180° turns (w = 0 exactly) come back exactly, canonical (first non-zero of x, y, z positive).
  using Q = quaternion<T>;
  CHECK(from_mat3(mat3<T>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1)) == Q::from_wxyz(0, 1, 0, 0));
  CHECK(from_mat3(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, -1)) == Q::from_wxyz(0, 0, 1, 0));
  CHECK(from_mat3(mat3<T>::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1)) == Q::from_wxyz(0, 0, 0, 1));
  CHECK(from_mat3(to_mat3(Q::from_wxyz(0, 0, -1, 0))) == Q::from_wxyz(0, 0, 1, 0));
  // 180° about an oblique axis: w = 0 and the axis's sign fixed by canonical
  const T h = T(0.6), k = T(0.8);
  const Q oblique = Q::from_wxyz(0, 0, -h, k);  // 180° about (0, −0.6, 0.8)
  const Q p = from_mat3(to_mat3(oblique));
  CHECK(sign_free_distance(p, oblique) <= eps<T>(2));
  CHECK(p.w == 0);
  CHECK(p.y > 0);
  CHECK(from_mat3(mat3<T>::identity()) == Q::identity());
  // 90° about z, written by hand: (x, y) → (−y, x)
  const Q z90 = from_mat3(mat3<T>::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1));
  CHECK(approx_equal(z90, Q::from_wxyz(std::sqrt(T(0.5)), 0, 0, std::sqrt(T(0.5))), eps<T>(1)));
  // 1e-9 rad about x: the vector part survives (no 1 − cos cancellation)
  const Q tiny = from_mat3(to_mat3(rotation<T>(1, 0, 0, 1e-9L)));
  CHECK(tiny.x == Approx(T(5e-10)).epsilon(eps<T>(4)));
}

TEMPLATE_TEST_CASE("from_mat3 exercises each of the four branches", "[from_matrix]", float, double) {
  using T = TestType;
  quatkit_test::rng g(202);
  const char* names[] = {"w (trace)", "x (m00)", "y (m11)", "z (m22)"};
  for (int branch = 0; branch < 4; ++branch) {
    LD worst = 0;
    for (int i = 0; i < 2500; ++i) {
      // a random unit q whose component `branch` is the largest in magnitude
      quaternion<T> q = g.unit_quaternion<T>();
      std::array<T, 4> c = q.to_wxyz();
      int big = 0;
      for (int j = 1; j < 4; ++j)
        if (std::fabs(c[j]) > std::fabs(c[big])) big = j;
      std::swap(c[big], c[branch]);
      q = quaternion<T>::from_wxyz(c);
      const mat3<T> m = to_mat3(q);
      INFO("branch " << names[branch]);
      REQUIRE(largest_candidate(m) == branch);  // 4qᵢ² = s + 2·candidate − tr: same order
      const quaternion<T> p = from_mat3(m);
      CHECK(largest_component(p) == branch);
      worst = std::fmax(worst, sign_free_distance(p, q));
    }
    std::printf("accuracy from_matrix from_mat3-branch-%d %s: %.3g\n", branch, type_name<T>(), double(worst));
    CHECK(worst <= eps<T>(3));
  }
  // All four candidates tie (120° about (1,1,1)): the trace branch, still exact.
  const quaternion<T> q = quaternion<T>::from_wxyz(0.5, 0.5, 0.5, 0.5);
  CHECK(largest_candidate(to_mat3(q)) == 0);
  CHECK(sign_free_distance(from_mat3(to_mat3(q)), q) <= eps<T>(1));
}

TEMPLATE_TEST_CASE("from_mat3 removes a uniform positive scale", "[from_matrix]", float, double) {
  using T = TestType;
  quatkit_test::rng g(303);
  const T big = std::ldexp(T(1), std::numeric_limits<T>::max_exponent - 3);   // squares overflow
  const T small = std::ldexp(T(1), std::numeric_limits<T>::min_exponent + 20);  // squares underflow
  LD worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const mat3<T> r = to_mat3(q);
    const quaternion<T> p = from_mat3(r);
    // Power-of-two scales commute with rounding: bit-identical results.
    CHECK(from_mat3(scaled(r, T(2))) == p);
    CHECK(from_mat3(scaled(r, T(0.5))) == p);
    CHECK(from_mat3(scaled(r, big)) == p);
    // Other scales: the same rotation to rounding.
    const T ks[] = {T(3), T(1e-3), T(7.25), small};
    for (const T k : ks) worst = std::fmax(worst, sign_free_distance(from_mat3(scaled(r, k)), q));
  }
  std::printf("accuracy from_matrix from_mat3-scaled %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(4));
}

TEMPLATE_TEST_CASE("from_mat3 on non-rotations: finite unit output, documented meaning", "[from_matrix][edge]", float, double) {
  using T = TestType;
  quatkit_test::rng g(404);
  for (int i = 0; i < 2000; ++i) {
    mat3<T> m;
    for (auto& e : m.m) e = static_cast<T>(g.uniform(-1, 1));  // any determinant, reflections included
    const quaternion<T> p = from_mat3(m);
    CHECK(is_finite(p));
    CHECK(is_unit(p, eps<T>(4)));
    CHECK(p.w >= 0);
    // Largest-of-four is not the nearest rotation: the orthogonalized form is never farther.
    if (determinant(m) > T(0.05)) {
      const mat3_ld ml = to_ld(m);
      CHECK(frobenius_distance2(ml, from_mat3_orthogonalized(m)) <= frobenius_distance2(ml, p) * (1 + eps<T>(8)));
    }
  }
  CHECK(from_mat3(mat3<T>{{0, 0, 0, 0, 0, 0, 0, 0, 0}}) == quaternion<T>::identity());  // fallback
  const T nan = std::numeric_limits<T>::quiet_NaN();
  mat3<T> bad = mat3<T>::identity();
  bad.at(1, 2) = nan;
  CHECK_FALSE(is_finite(from_mat3(bad)));  // NaN propagates
  // A shear: unit, but visibly not the nearest rotation.
  const mat3<T> shear = mat3<T>::from_rows(1, T(0.5), 0, 0, 1, 0, 0, 0, 1);
  const quaternion<T> ps = from_mat3(shear), po = from_mat3_orthogonalized(shear);
  CHECK(is_unit(ps, eps<T>(2)));
  CHECK(sign_free_distance(ps, po) > T(1e-4));  // 6e-4 here
}

TEMPLATE_TEST_CASE("try_from_mat3 accepts rotations and rejects reflections, shears, scale, NaN", "[from_matrix][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng g(505);
  for (int i = 0; i < 1000; ++i) {
    const mat3<T> r = to_mat3(g.unit_quaternion<T>());
    const auto res = try_from_mat3(r);
    REQUIRE(res.has_value());
    CHECK(*res == from_mat3(r));
    CHECK(try_from_mat3(scaled(r, T(-1))).error().code == errc::not_a_rotation);  // −R: det −1
  }
  const auto code = [](const mat3<T>& m) { return try_from_mat3(m).error().code; };
  const auto refl = try_from_mat3(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1));
  REQUIRE_FALSE(refl.has_value());
  CHECK(refl.error().code == errc::not_a_rotation);
  CHECK(std::string(refl.error().message).find("determinant") != std::string::npos);
  CHECK(std::string(refl.error().message).find("from_mat3") == 0);
  CHECK(code(mat3<T>::from_rows(1, T(0.1), 0, 0, 1, 0, 0, 0, 1)) == errc::not_a_rotation);  // shear, det 1
  CHECK(code(scaled(mat3<T>::identity(), T(2))) == errc::not_a_rotation);
  CHECK(code(mat3<T>{{0, 0, 0, 0, 0, 0, 0, 0, 0}}) == errc::not_a_rotation);
  CHECK(code(mat3<T>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, 0)) == errc::not_a_rotation);  // singular
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  mat3<T> m = mat3<T>::identity();
  m.at(2, 0) = nan;
  CHECK(code(m) == errc::non_finite);
  m.at(2, 0) = inf;
  CHECK(code(m) == errc::non_finite);
  // Tolerance: a perturbation 10× the default is rejected, accepted with a looser tol.
  const T tol = std::sqrt(std::numeric_limits<T>::epsilon());
  mat3<T> noisy = to_mat3(rotation<T>(1, 2, 3, 0.7L));
  noisy.at(0, 1) += 10 * tol;
  CHECK(code(noisy) == errc::not_a_rotation);
  CHECK(try_from_mat3(noisy, 100 * tol).has_value());
  mat3<T> near = to_mat3(rotation<T>(1, 2, 3, 0.7L));
  near.at(0, 1) += tol / 100;
  CHECK(try_from_mat3(near).has_value());
  CHECK(try_from_mat3(near, T(-1)).error().code == errc::invalid_argument);
  CHECK(try_from_mat3(near, nan).error().code == errc::invalid_argument);
  CHECK(try_from_mat3(mat3<T>::identity()).value() == Q::identity());
}

TEMPLATE_TEST_CASE("from_mat4 reads the upper-left 3×3 block", "[from_matrix]", float, double) {
  using T = TestType;
  quatkit_test::rng g(606);
  for (int i = 0; i < 1000; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const mat4<T> m = to_mat4(q, g.vector<T>());
    CHECK(from_mat4(m) == from_mat3(to_mat3(q)));
    REQUIRE(try_from_mat4(m).has_value());
    CHECK(*try_from_mat4(m) == from_mat4(m));
  }
  mat4<T> m = to_mat4(rotation<T>(0, 1, 0, 1.0L));
  m.at(0, 3) = std::numeric_limits<T>::quiet_NaN();  // translation: not inspected
  CHECK(try_from_mat4(m).has_value());
  m.at(1, 1) = std::numeric_limits<T>::quiet_NaN();
  const auto r = try_from_mat4(m);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().code == errc::non_finite);
  CHECK(std::string(r.error().message).find("from_mat4") == 0);
  mat4<T> refl = mat4<T>::identity();
  refl.at(2, 2) = -1;
  CHECK(try_from_mat4(refl).error().code == errc::not_a_rotation);
}

TEMPLATE_TEST_CASE("from_mat3_orthogonalized is exact for rotations", "[from_matrix]", float, double) {
  using T = TestType;
  quatkit_test::rng g(707);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const quaternion<T> p = from_mat3_orthogonalized(to_mat3(q));
    worst = std::fmax(worst, sign_free_distance(p, q));
    CHECK(canonical(p) == p);
  }
  const LD pi = 3.14159265358979323846264338327950288L;
  const LD axes[][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}, {1, -2, 3}};
  const LD angles[] = {0, 1e-9L, pi / 2, pi - 1e-6L, pi - 1e-9L, pi};
  for (const auto& a : axes)
    for (const LD angle : angles) {
      const quaternion<T> q = rotation<T>(a[0], a[1], a[2], angle);
      worst = std::fmax(worst, sign_free_distance(from_mat3_orthogonalized(to_mat3(q)), q));
    }
  std::printf("accuracy from_matrix orthogonalized-rotation %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(4));
}

TEMPLATE_TEST_CASE("from_mat3_orthogonalized gives the nearest rotation (polar factor)", "[from_matrix][long_double_reference]", float, double) {
  using T = TestType;
  quatkit_test::rng g(808);
  const double noise_levels[] = {1e-6, 1e-3, 0.1, 0.4};
  LD worst = 0;
  int used = 0;
  for (const double sigma : noise_levels)
    for (int i = 0; i < 1000; ++i) {
      mat3<T> m = to_mat3(g.unit_quaternion<T>());
      for (auto& e : m.m) e += static_cast<T>(sigma * g.normal());
      if (i % 3 == 1) m = scaled(m, static_cast<T>(g.uniform(0.01, 100)));  // scale does not matter
      if (!(determinant(m) > 0)) continue;
      const mat3_ld ml = to_ld(m);
      const mat3_ld ref = polar(ml);
      // how well determined the answer is: a large condition makes it sensitive
      const quaternion<T> p = from_mat3_orthogonalized(m);
      CHECK(p.w >= 0);
      const LD e = max_abs_diff(matrix_ld(p), ref);
      worst = std::fmax(worst, e);
      ++used;
      // and it is a minimum of ‖M − R‖_F: random nearby rotations are farther
      const LD d0 = frobenius_distance2(ml, p);
      for (int k = 0; k < 4; ++k) {
        const quaternion<T> nudge = from_axis_angle(g.unit_vector<T>(), T(sizeof(T) == 4 ? 1e-2 : 1e-5));
        CHECK(d0 <= frobenius_distance2(ml, nudge * p));
      }
    }
  REQUIRE(used > 3500);
  std::printf("accuracy from_matrix orthogonalized-vs-polar %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(8));
}

TEMPLATE_TEST_CASE("from_mat3_orthogonalized: special inputs and errors", "[from_matrix][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  // det < 0: the nearest proper rotation (Kabsch's sign fix).  diag(3, 2, −1):
  // tr(RᵀM) is 4 for R = I, the maximum (180° about x gives 2, about z −6).
  CHECK(approx_equal(from_mat3_orthogonalized(mat3<T>::from_rows(3, 0, 0, 0, 2, 0, 0, 0, -1)), Q::identity(), eps<T>(2)));
  // A sheared rotation: same as the polar factor (checked above), and not the largest-of-four answer.
  const mat3<T> r = to_mat3(rotation<T>(1, 2, 3, 2.5L));
  CHECK(sign_free_distance(from_mat3_orthogonalized(scaled(r, T(5))), from_mat3(r)) <= eps<T>(4));
  // Rank one, M = u vᵀ: not unique; the answer is a nearest rotation, so it maps v̂ to û.
  const vec3<T> u{T(0.6), 0, T(0.8)}, v{0, 1, 0};
  mat3<T> uv;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) uv.at(i, j) = (i == 0 ? u.x : i == 1 ? u.y : u.z) * (j == 0 ? v.x : j == 1 ? v.y : v.z);
  const mat3<T> ruv = to_mat3(from_mat3_orthogonalized(uv));
  const vec3<T> rv = ruv * v;
  CHECK(std::fabs(rv.x - u.x) <= eps<T>(8));
  CHECK(std::fabs(rv.y - u.y) <= eps<T>(8));
  CHECK(std::fabs(rv.z - u.z) <= eps<T>(8));
  CHECK(from_mat3_orthogonalized(uv) == from_mat3_orthogonalized(uv));  // deterministic
  // Errors and fallbacks
  const mat3<T> zero{{0, 0, 0, 0, 0, 0, 0, 0, 0}};
  CHECK(from_mat3_orthogonalized(zero) == Q::identity());
  const auto z = try_from_mat3_orthogonalized(zero);
  REQUIRE_FALSE(z.has_value());
  CHECK(z.error().code == errc::zero_norm);
  CHECK(std::string(z.error().message).find("from_mat3_orthogonalized") == 0);
  mat3<T> bad = mat3<T>::identity();
  bad.at(0, 2) = std::numeric_limits<T>::infinity();
  CHECK(try_from_mat3_orthogonalized(bad).error().code == errc::non_finite);
  CHECK_FALSE(is_finite(from_mat3_orthogonalized(bad)));
  CHECK(try_from_mat3_orthogonalized(r).value() == from_mat3_orthogonalized(r));
  // Huge and tiny entries: no overflow, no underflow.
  const T big = std::numeric_limits<T>::max() / 8, tiny = std::numeric_limits<T>::min() * 8;
  CHECK(sign_free_distance(from_mat3_orthogonalized(scaled(r, big)), from_mat3(r)) <= eps<T>(4));
  CHECK(sign_free_distance(from_mat3_orthogonalized(scaled(r, tiny)), from_mat3(r)) <= eps<T>(4));
}

TEMPLATE_TEST_CASE("from_mat3_orthogonalized: entries near the largest finite value do not overflow", "[from_matrix][edge]",
                   float, double) {
  // Found by tests/fuzz/fuzz_from_matrix: Davenport's K sums three entries
  // of M, which overflowed to inf and gave NaN.  diag(−a, −max, −b) with
  // a, b ≪ max: the nearest rotation is the 180° turn about x (tr(RᵀM) =
  // −a + max + b), and every finite M gives a finite unit answer.
  using T = TestType;
  const T big = std::numeric_limits<T>::max();
  const mat3<T> m = mat3<T>::from_rows(-big / 4, 0, 0, 0, -big, 0, 0, 0, -big / 2);
  const quaternion<T> q = from_mat3_orthogonalized(m);
  CHECK(is_unit(q));
  CHECK(sign_free_distance(q, quaternion<T>::from_wxyz(0, 1, 0, 0)) <= eps<T>(2));
  const mat3<T> all_big = mat3<T>::from_rows(big, big, -big, -big, big, big, big, -big, big);
  CHECK(is_unit(from_mat3_orthogonalized(all_big)));
  // The same matrices scaled down to the subnormals: same rotation.
  const T tiny = std::numeric_limits<T>::denorm_min();
  CHECK(sign_free_distance(from_mat3_orthogonalized(mat3<T>::from_rows(-tiny, 0, 0, 0, -4 * tiny, 0, 0, 0, -2 * tiny)),
                           quaternion<T>::from_wxyz(0, 1, 0, 0)) <= eps<T>(2));
}
