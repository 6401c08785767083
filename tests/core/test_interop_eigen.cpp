// quatkit/interop/eigen.hpp against Eigen itself: components cross by name
// (the coeffs() trap), and every rotation — of vectors, as 3×3 and 4×4
// matrices, from Eigen's AngleAxis — is the same on both sides.
#include <quatkit/interop/eigen.hpp>

#include <quatkit/axis_angle.hpp>
#include <quatkit/from_matrix.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/to_matrix.hpp>

#include <Eigen/Geometry>

#include <cmath>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

namespace {
constexpr int cases = 1000;

template <class T, class D> T max_abs_diff(const vec3<T>& a, const Eigen::MatrixBase<D>& b) {
  return std::fmax(std::fabs(a.x - b(0)), std::fmax(std::fabs(a.y - b(1)), std::fabs(a.z - b(2))));
}
template <class T, class M> T max_abs_diff(const mat4<T>& a, const M& b) {
  T e = 0;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) quatkit_test::keep_worst(e, std::fabs(a.at(std::size_t(r), std::size_t(c)) - b(r, c)));
  return e;
}
}  // namespace

TEMPLATE_TEST_CASE("eigen: quaternions cross by component name, not by position", "[interop][eigen]", float, double) {
  using T = TestType;
  quatkit_test::rng g(4101);
  for (int i = 0; i < cases; ++i) {
    const quaternion<T> q = g.any_quaternion<T>();
    const Eigen::Quaternion<T> e = to_eigen(q);
    CHECK((e.w() == q.w && e.x() == q.x && e.y() == q.y && e.z() == q.z));
    CHECK(from_eigen(e) == q);
    // Eigen stores x, y, z, w: the adapter agrees with quatkit's named xyzw factory ...
    const Eigen::Matrix<T, 4, 1> c = e.coeffs();
    CHECK(from_eigen(e) == quaternion<T>::from_xyzw(c(0), c(1), c(2), c(3)));
    // ... and an Eigen::Map over an xyzw buffer (how Eigen reads raw memory) as well.
    const T buffer[4] = {q.x, q.y, q.z, q.w};
    CHECK(from_eigen(Eigen::Map<const Eigen::Quaternion<T>>(buffer)) == q);
  }
  // The trap: positional aggregate initialization from coeffs() is another rotation.
  const Eigen::Quaternion<T> e(Eigen::AngleAxis<T>(T(1), Eigen::Matrix<T, 3, 1>(0, 0, 1)));
  const Eigen::Matrix<T, 4, 1> c = e.coeffs();
  const quaternion<T> positional{c(0), c(1), c(2), c(3)};
  CHECK_FALSE(same_rotation(positional, from_eigen(e), T(0.1)));
}

TEMPLATE_TEST_CASE("eigen: rotations of vectors agree", "[interop][eigen]", float, double) {
  using T = TestType;
  quatkit_test::rng g(4102);
  for (int i = 0; i < cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const vec3<T> v = g.vector<T>();
    // Eigen's q * v (its own formula) against rotate(q, v).
    CHECK(max_abs_diff(rotate(q, v), to_eigen(q) * to_eigen(v)) <= eps<T>(32));
    CHECK(from_eigen(to_eigen(v)) == v);
    // Eigen's AngleAxis (its own axis–angle formula) against from_axis_angle.
    const vec3<T> axis = g.unit_vector<T>();
    const T angle = static_cast<T>(g.uniform(-6, 6));
    const quaternion<T> from_eigen_angle_axis = from_eigen(Eigen::Quaternion<T>(Eigen::AngleAxis<T>(angle, to_eigen(axis))));
    CHECK(quatkit_test::max_abs_diff(from_eigen_angle_axis, from_axis_angle(axis, angle)) <= eps<T>(8));
  }
}

TEMPLATE_TEST_CASE("eigen: 3x3 and 4x4 matrices agree, in either Eigen storage order", "[interop][eigen]", float, double) {
  using T = TestType;
  quatkit_test::rng g(4103);
  for (int i = 0; i < cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const vec3<T> v = g.vector<T>(), t = g.vector<T>();
    const Eigen::Matrix<T, 3, 3> r = to_eigen(q).toRotationMatrix();
    CHECK(quatkit_test::max_abs_diff(from_eigen(r), to_mat3(q)) <= eps<T>(8));
    // quatkit's matrix, handed to Eigen, rotates as Eigen's quaternion does.
    CHECK(max_abs_diff(rotate(q, v), to_eigen(to_mat3(q)) * to_eigen(v)) <= eps<T>(64));
    // Row-major Eigen storage: the same matrix, element for element.
    const Eigen::Matrix<T, 3, 3, Eigen::RowMajor> r_row = r;
    CHECK(from_eigen(r_row) == from_eigen(r));
    // Matrix → quaternion on both sides: the same rotation.
    CHECK(same_rotation(from_mat3(from_eigen(r)), from_eigen(Eigen::Quaternion<T>(r)), eps<T>(16)));
    // 4×4: Eigen's isometry (rotation, then translation) is to_mat4(q, t).
    Eigen::Transform<T, 3, Eigen::Isometry> iso = Eigen::Transform<T, 3, Eigen::Isometry>::Identity();
    iso.translate(to_eigen(t)).rotate(to_eigen(q));
    CHECK(max_abs_diff(to_mat4(q, t), iso.matrix()) <= eps<T>(32));
    CHECK(max_abs_diff(from_eigen(iso.matrix()), iso.matrix()) == 0);
    CHECK(max_abs_diff(to_mat4(q, t), to_eigen(to_mat4(q, t))) == 0);
    CHECK(from_mat4(from_eigen(iso.matrix())) == from_mat3(from_eigen(iso.linear().eval())));
  }
}
