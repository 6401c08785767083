// Sheet §6 (the matrix M_q) and note 8 (a non-unit q does not preserve
// distances), plus the 4×4 homogeneous form and the matrix measurements.
#include <quatkit/axis_angle.hpp>
#include <quatkit/matrix.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/to_matrix.hpp>

#include <cmath>
#include <cstdio>
#include <limits>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::max_abs_diff;
using quatkit_test::type_name;

TEMPLATE_TEST_CASE("mat3 layout is column-major, indexed by at(row, col)", "[matrix]", float, double) {
  using M = mat3<TestType>;
  const M a = M::from_rows(1, 2, 3, 4, 5, 6, 7, 8, 9);
  CHECK(a.at(0, 1) == 2);
  CHECK(a.m[1] == 4);  // storage walks down the first column
  CHECK(a.m[3] == 2);  // element (row 0, col 1)
  CHECK(a.to_row_major() == std::array<TestType, 9>{1, 2, 3, 4, 5, 6, 7, 8, 9});
  CHECK(a.to_column_major() == std::array<TestType, 9>{1, 4, 7, 2, 5, 8, 3, 6, 9});
  CHECK(M::from_row_major({1, 2, 3, 4, 5, 6, 7, 8, 9}) == a);
  CHECK(M::from_column_major({1, 4, 7, 2, 5, 8, 3, 6, 9}) == a);
  CHECK(M::from_columns({1, 4, 7}, {2, 5, 8}, {3, 6, 9}) == a);
  CHECK(a.row(1) == vec3<TestType>{4, 5, 6});
  CHECK(a.column(2) == vec3<TestType>{3, 6, 9});
  CHECK(transpose(a) == M::from_rows(1, 4, 7, 2, 5, 8, 3, 6, 9));
  CHECK(M{} == M::identity());
  CHECK(a * M::identity() == a);
  CHECK(a * vec3<TestType>{1, 0, 0} == vec3<TestType>{1, 4, 7});
  CHECK(a * a == M::from_rows(30, 36, 42, 66, 81, 96, 102, 126, 150));
  CHECK(determinant(a) == 0);
  CHECK(determinant(M::from_rows(2, 0, 0, 0, 3, 0, 0, 0, 4)) == 24);
  CHECK(a != M::identity());
}

TEMPLATE_TEST_CASE("to_mat3 is the sheet's M_q, entry by entry", "[matrix]", float, double) {
  using T = TestType;
  quatkit_test::rng g(21);
  for (int i = 0; i < 1000; ++i) {
    const quaternion<T> q = g.any_quaternion<T>();  // the formula holds for any q, unit or not
    const T s = q.w, x = q.x, y = q.y, z = q.z;
    const mat3<T> sheet = mat3<T>::from_rows(1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * s * z, 2 * x * z + 2 * s * y,
                                             2 * x * y + 2 * s * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * s * x,
                                             2 * x * z - 2 * s * y, 2 * y * z + 2 * s * x, 1 - 2 * x * x - 2 * y * y);
    CHECK(max_abs_diff(to_mat3(q), sheet) <= eps<T>(16));
  }
  const T h = std::sqrt(T(0.5));
  const mat3<T> rz = to_mat3(quaternion<T>::from_wxyz(h, 0, 0, h));  // 90° about z
  CHECK(max_abs_diff(rz, mat3<T>::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1)) <= eps<T>(2));
}

TEMPLATE_TEST_CASE("unit q: M_q is a rotation, M_q v = q v q⁻¹, M(pq) = M(p) M(q)", "[matrix]", float, double) {
  using T = TestType;
  quatkit_test::rng g(22);
  double worst_orth = 0, worst_det = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> p = g.unit_quaternion<T>(), q = g.unit_quaternion<T>();
    const mat3<T> m = to_mat3(q);
    worst_orth = std::fmax(worst_orth, double(orthogonality_error(m)));
    worst_det = std::fmax(worst_det, std::fabs(double(determinant(m)) - 1));
    CHECK(is_rotation(m, eps<T>(16)));
    CHECK(max_abs_diff(to_mat3(p * q), to_mat3(p) * to_mat3(q)) <= eps<T>(16));
    CHECK(max_abs_diff(to_mat3(-q), m) == 0);  // sheet §4: −q, same matrix, exactly
    CHECK(max_abs_diff(to_mat3(conjugate(q)), transpose(m)) <= eps<T>(4));
    const vec3<T> v = g.vector<T>();
    const vec3<T> a = m * v, b = rotate(q, v);
    CHECK(norm(a - b) <= eps<T>(32) * norm(v));
  }
  std::printf("accuracy to_mat3 orthogonality/det %s: %.3g / %.3g\n", type_name<T>(), worst_orth,
              worst_det);
}

TEMPLATE_TEST_CASE("sheet note 8: non-unit q gives a non-orthogonal M_q that distorts", "[matrix][edge]", float, double) {
  using T = TestType;
  quatkit_test::rng g(23);
  for (int i = 0; i < 1000; ++i) {
    const quaternion<T> u = g.unit_quaternion<T>();
    const T k = static_cast<T>(g.uniform(1.1, 3.0));
    const quaternion<T> q = k * u;  // ‖q‖ = k, scalar part may exceed 1
    CHECK_FALSE(is_unit(q));
    const mat3<T> m = to_mat3(q);
    // exactly: M_q = ‖q‖² R + (1 − ‖q‖²) I, with R the rotation of q/‖q‖
    mat3<T> expected = to_mat3(u);
    for (T& e : expected.m) e *= k * k;
    for (std::size_t d = 0; d < 3; ++d) expected.at(d, d) += 1 - k * k;
    CHECK(max_abs_diff(m, expected) <= eps<T>(64));
    if (angle(u) > T(0.5)) {
      CHECK_FALSE(is_rotation(m, T(1e-3)));
      CHECK(orthogonality_error(m) > T(0.1));
    }
    const vec3<T> v = g.unit_vector<T>(), w = g.unit_vector<T>();
    // distances are not preserved: some pair of points moves apart or together
    const T before = norm(v - w), after = norm(m * v - m * w);
    CHECK(std::fabs(after - before) + std::fabs(norm(m * v) - 1) > T(1e-3));
    // the normalizing variant is a rotation again, equal to M of q/‖q‖
    CHECK(is_rotation(to_mat3_normalized(q), eps<T>(32)));
    CHECK(max_abs_diff(to_mat3_normalized(q), to_mat3(u)) <= eps<T>(16));
  }
  // the sheet's example: a scalar part above 1
  const mat3<T> m = to_mat3(quaternion<T>::from_wxyz(2, 0, 0, 0));
  CHECK(orthogonality_error(m) == 0);  // [2, 0] gives I: M_q ignores s alone…
  const mat3<T> m2 = to_mat3(quaternion<T>::from_wxyz(2, 0, 0, 1));
  CHECK(orthogonality_error(m2) > 1);  // …but any vector part shows the distortion
  CHECK(determinant(m2) > 1);
  CHECK(to_mat3_normalized(quaternion<T>::zero()) == mat3<T>::identity());
  const T nan = std::numeric_limits<T>::quiet_NaN();
  CHECK(std::isnan(orthogonality_error(to_mat3(quaternion<T>::from_wxyz(nan, 0, 0, 0)))));
  CHECK_FALSE(is_rotation(to_mat3(quaternion<T>::from_wxyz(nan, 0, 0, 0)), T(1)));
  CHECK_FALSE(is_rotation(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1), T(1e-3)));  // a reflection: orthogonal, det −1
  CHECK(orthogonality_error(mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1)) == 0);
}

TEMPLATE_TEST_CASE("to_mat4: homogeneous, column-major, translation last", "[matrix]", float, double) {
  using T = TestType;
  const quaternion<T> q = from_axis_angle(vec3<T>{1, 2, 3}, T(0.7));
  const mat4<T> m = to_mat4(q);
  const mat3<T> r = to_mat3(q);
  CHECK(m.linear() == r);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(m.at(3, i) == 0);
    CHECK(m.at(i, 3) == 0);
  }
  CHECK(m.at(3, 3) == 1);
  const mat4<T> t = to_mat4(q, vec3<T>{5, 6, 7});
  CHECK(t.m[12] == 5);
  CHECK(t.m[13] == 6);
  CHECK(t.m[14] == 7);
  CHECK(t.at(0, 3) == 5);
  CHECK(t.linear() == r);
  CHECK(t.to_row_major()[3] == 5);
  CHECK(mat4<T>::from_column_major(t.to_column_major()) == t);
  CHECK(mat4<T>{} == mat4<T>::identity());
  CHECK(to_mat4(quaternion<T>::identity()) == mat4<T>::identity());
  CHECK(t != m);
}
