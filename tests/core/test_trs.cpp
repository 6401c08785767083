// 4×4 matrices of poses and TRS transforms (trs.hpp) and the translation
// check of from_mat4 (from_matrix.hpp).  Specification: the matrices act on
// homogeneous points as the pose / x ↦ R (s ⊙ x) + t does; decomposition
// inverts composition, folds a reflection into scale.x, and reports shear,
// projective rows, zero scales and non-finite entries; never a NaN.
#include <quatkit/trs.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

namespace {

/// M (x, 1)ᵀ, read through at(row, col) (the column-major layout of matrix.hpp).
template <class T> vec3<T> apply(const mat4<T>& m, const vec3<T>& x) {
  return {m.at(0, 0) * x.x + m.at(0, 1) * x.y + m.at(0, 2) * x.z + m.at(0, 3),
          m.at(1, 0) * x.x + m.at(1, 1) * x.y + m.at(1, 2) * x.z + m.at(1, 3),
          m.at(2, 0) * x.x + m.at(2, 1) * x.y + m.at(2, 2) * x.z + m.at(2, 3)};
}
template <class T> T vec_diff(const vec3<T>& a, const vec3<T>& b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}
template <class T> T mat_diff(const mat4<T>& a, const mat4<T>& b) {
  T e = 0;
  for (std::size_t i = 0; i < 16; ++i) quatkit_test::keep_worst(e, std::fabs(a.m[i] - b.m[i]));
  return e;
}
template <class T> trs<T> random_trs(quatkit_test::rng& g) {
  trs<T> a;
  a.translation = g.vector<T>(10);
  a.rotation = g.unit_quaternion<T>();
  a.scale = {static_cast<T>(g.uniform(0.1, 10)), static_cast<T>(g.uniform(0.1, 10)), static_cast<T>(g.uniform(0.1, 10))};
  return a;
}

}  // namespace

TEMPLATE_TEST_CASE("pose <-> 4x4: the matrix acts as the pose, translation in m[12..14]", "[trs]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1601);
  for (int i = 0; i < 2000; ++i) {
    const pose<T> p{g.unit_quaternion<T>(), g.vector<T>(10)};
    const mat4<T> m = to_mat4(p);
    CHECK(m.m[12] == p.translation.x);
    CHECK(m.m[14] == p.translation.z);
    const vec3<T> x = g.vector<T>(10);
    CHECK(vec_diff(apply(m, x), transform_point(p, x)) <= eps<T>(128));
    CHECK(approx_equal(pose_from_mat4(m), p, eps<T>(16)));
    const auto checked = try_pose_from_mat4(m);
    REQUIRE(checked.has_value());
    CHECK(*checked == pose_from_mat4(m));
    // Composition is the matrix product.
    const pose<T> q{g.unit_quaternion<T>(), g.vector<T>(10)};
    CHECK(vec_diff(apply(to_mat4(p * q), x), apply(m, apply(to_mat4(q), x))) <= eps<T>(512));
  }
}

TEMPLATE_TEST_CASE("try_pose_from_mat4 reports scaled, projective and non-finite matrices", "[trs][edge]", float, double) {
  using T = TestType;
  mat4<T> scaled = mat4<T>::identity();
  scaled.at(1, 1) = 2;
  CHECK(try_pose_from_mat4(scaled).error().code == errc::not_a_rotation);
  mat4<T> projective = mat4<T>::identity();
  projective.at(3, 2) = T(0.5);
  const auto p = try_pose_from_mat4(projective);
  CHECK(p.error().code == errc::invalid_argument);
  CHECK(std::string(p.error().message).find("projective") != std::string::npos);
  mat4<T> bad = mat4<T>::identity();
  bad.m[13] = std::numeric_limits<T>::infinity();
  CHECK(try_pose_from_mat4(bad).error().code == errc::non_finite);
  CHECK(try_pose_from_mat4(mat4<T>::identity(), T(-1)).error().code == errc::invalid_argument);
  CHECK(is_finite(pose_from_mat4(mat4<T>{{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 1}})));
}

TEMPLATE_TEST_CASE("from_mat4 reads only the 3x3 block; the checked variant reports a translation", "[trs][from_matrix]", float, double) {
  using T = TestType;
  const quaternion<T> q = normalized(quaternion<T>::from_wxyz(1, 2, 3, 4));
  const mat4<T> with_t = to_mat4(q, vec3<T>{1, 2, 3});
  CHECK(from_mat4(with_t) == from_mat4(to_mat4(q)));
  const auto r = try_from_mat4_without_translation(with_t);
  CHECK(r.error().code == errc::invalid_argument);
  CHECK(std::string(r.error().message).find("pose_from_mat4") != std::string::npos);
  const auto ok = try_from_mat4_without_translation(to_mat4(q));
  REQUIRE(ok.has_value());
  CHECK(*ok == from_mat4(to_mat4(q)));
  mat4<T> projective = to_mat4(q);
  projective.at(3, 0) = 1;
  CHECK(try_from_mat4_without_translation(projective).error().code == errc::invalid_argument);
}

TEMPLATE_TEST_CASE("TRS: M = T R S acts as x -> R (s * x) + t; decompose inverts compose", "[trs]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1602);
  for (int i = 0; i < 2000; ++i) {
    const trs<T> a = random_trs<T>(g);
    const mat4<T> m = to_mat4(a);
    const vec3<T> x = g.vector<T>(1);
    const vec3<T> sx{a.scale.x * x.x, a.scale.y * x.y, a.scale.z * x.z};
    CHECK(vec_diff(apply(m, x), rotate(a.rotation, sx) + a.translation) <= eps<T>(256));
    const auto d = try_decompose_trs(m);
    REQUIRE(d.has_value());
    CHECK(*d == decompose_trs(m));
    CHECK(quatkit_test::sign_free_distance(d->rotation, a.rotation) <= eps<T>(64));
    CHECK(vec_diff(d->scale, a.scale) <= eps<T>(64));
    CHECK(d->translation == a.translation);
    CHECK(mat_diff(to_mat4(*d), m) <= eps<T>(512));
  }
}

TEMPLATE_TEST_CASE("TRS: a negative determinant is folded into scale.x, the rotation stays proper", "[trs][edge]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1603);
  for (int i = 0; i < 1000; ++i) {
    trs<T> a = random_trs<T>(g);
    // Any odd number of negative scales is a reflection; the decomposition
    // gives scale.x < 0 and the same matrix back.
    if (i % 3 == 0) a.scale.y = -a.scale.y;
    if (i % 3 == 1) a.scale.z = -a.scale.z;
    if (i % 3 == 2) a.scale.x = -a.scale.x;
    const mat4<T> m = to_mat4(a);
    const auto d = try_decompose_trs(m);
    REQUIRE(d.has_value());
    CHECK(d->scale.x < 0);
    CHECK(d->scale.y > 0);
    CHECK(d->scale.z > 0);
    CHECK(is_unit(d->rotation));
    CHECK(mat_diff(to_mat4(*d), m) <= eps<T>(512));
  }
}

TEMPLATE_TEST_CASE("TRS: shear, projective rows, zero scales and NaN are reported, never decomposed into NaN", "[trs][edge]", float, double) {
  using T = TestType;
  mat4<T> shear = mat4<T>::identity();
  shear.at(0, 1) = T(0.5);  // x += 0.5 y
  const auto s = try_decompose_trs(shear);
  CHECK(s.error().code == errc::not_a_rotation);
  CHECK(std::string(s.error().message).find("sheared") != std::string::npos);
  CHECK(is_finite(decompose_trs(shear).rotation));
  // A non-uniform scale applied after a rotation is a shear in the local frame.
  trs<T> a;
  a.rotation = normalized(quaternion<T>::from_wxyz(1, 0, 0, T(0.4)));  // not a quarter turn, which S would keep orthogonal
  mat4<T> after = to_mat4(a);
  for (std::size_t c = 0; c < 3; ++c) after.at(0, c) *= 3;  // S · R
  CHECK(try_decompose_trs(after).error().code == errc::not_a_rotation);
  mat4<T> projective = mat4<T>::identity();
  projective.m[15] = 2;
  CHECK(try_decompose_trs(projective).error().code == errc::invalid_argument);
  mat4<T> flat = mat4<T>::identity();
  flat.at(0, 2) = 0;
  flat.at(1, 2) = 0;
  flat.at(2, 2) = 0;
  CHECK(try_decompose_trs(flat).error().code == errc::zero_norm);
  const trs<T> f = decompose_trs(flat);
  CHECK(f.scale.z == 0);
  CHECK(is_finite(f.rotation));
  mat4<T> nan = mat4<T>::identity();
  nan.m[5] = std::numeric_limits<T>::quiet_NaN();
  CHECK(try_decompose_trs(nan).error().code == errc::non_finite);
  CHECK(try_decompose_trs(mat4<T>::identity(), std::numeric_limits<T>::quiet_NaN()).error().code == errc::invalid_argument);
}
