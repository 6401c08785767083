// quatkit/interop/glm.hpp against GLM itself: components cross by name
// whatever GLM's storage order (this file is also compiled with
// GLM_FORCE_QUAT_DATA_WXYZ, as test_interop_glm_wxyz) and whatever its
// constructor's argument order, and every rotation — of vectors, as 3×3 and
// 4×4 matrices, from glm::angleAxis — is the same on both sides.
#include <quatkit/interop/glm.hpp>

#include <quatkit/axis_angle.hpp>
#include <quatkit/from_matrix.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/to_matrix.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

namespace {
constexpr int cases = 1000;

template <class T> T max_abs_diff(const vec3<T>& a, const glm::vec<3, T, glm::defaultp>& b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}
template <class T> T max_abs_diff(const mat4<T>& a, const glm::mat<4, 4, T, glm::defaultp>& b) {
  T e = 0;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) quatkit_test::keep_worst(e, std::fabs(a.at(std::size_t(r), std::size_t(c)) - b[c][r]));
  return e;
}
}  // namespace

TEMPLATE_TEST_CASE("glm: quaternions cross by component name, in either GLM storage order", "[interop][glm]", float, double) {
  using T = TestType;
  quatkit_test::rng g(4201);
#ifdef GLM_FORCE_QUAT_DATA_WXYZ
  const bool scalar_first = true;
#else
  const bool scalar_first = false;
#endif
  for (int i = 0; i < cases; ++i) {
    const quaternion<T> q = g.any_quaternion<T>();
    const glm::qua<T, glm::defaultp> m = to_glm(q);
    CHECK((m.w == q.w && m.x == q.x && m.y == q.y && m.z == q.z));
    CHECK(from_glm(m) == q);
    // GLM's memory (value_ptr, what a shader upload or a memcpy sees) follows its storage order.
    const T* p = glm::value_ptr(m);
    CHECK(from_glm(m) == (scalar_first ? quaternion<T>::from_wxyz(p[0], p[1], p[2], p[3])
                                       : quaternion<T>::from_xyzw(p[0], p[1], p[2], p[3])));
#ifndef GLM_FORCE_QUAT_DATA_XYZW
    // GLM's four-scalar constructor is w first here (GLM 1.0 with
    // GLM_FORCE_QUAT_DATA_XYZW makes it x first; the adapter calls no constructor).
    CHECK(glm::qua<T, glm::defaultp>(q.w, q.x, q.y, q.z) == m);
#endif
  }
  // The trap: reading GLM's memory in quatkit's storage order is another rotation (default GLM storage).
  const glm::qua<T, glm::defaultp> m = glm::angleAxis(T(1), glm::vec<3, T, glm::defaultp>(0, 0, 1));
  const T* p = glm::value_ptr(m);
  const quaternion<T> positional{p[0], p[1], p[2], p[3]};
  CHECK(same_rotation(positional, from_glm(m), T(0.1)) == scalar_first);
}

TEMPLATE_TEST_CASE("glm: rotations of vectors agree", "[interop][glm]", float, double) {
  using T = TestType;
  quatkit_test::rng g(4202);
  for (int i = 0; i < cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const vec3<T> v = g.vector<T>();
    // GLM's q * v (its own formula) against rotate(q, v).
    CHECK(max_abs_diff(rotate(q, v), to_glm(q) * to_glm(v)) <= eps<T>(32));
    CHECK(from_glm(to_glm(v)) == v);
    // glm::angleAxis (its own axis–angle formula) against from_axis_angle.
    const vec3<T> axis = g.unit_vector<T>();
    const T angle = static_cast<T>(g.uniform(-6, 6));
    CHECK(quatkit_test::max_abs_diff(from_glm(glm::angleAxis(angle, to_glm(axis))), from_axis_angle(axis, angle)) <= eps<T>(8));
  }
}

TEMPLATE_TEST_CASE("glm: 3x3 and 4x4 matrices agree", "[interop][glm]", float, double) {
  using T = TestType;
  using gvec3 = glm::vec<3, T, glm::defaultp>;
  using gmat4 = glm::mat<4, 4, T, glm::defaultp>;
  quatkit_test::rng g(4203);
  for (int i = 0; i < cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const vec3<T> v = g.vector<T>(), t = g.vector<T>();
    const glm::mat<3, 3, T, glm::defaultp> r = glm::mat3_cast(to_glm(q));
    CHECK(quatkit_test::max_abs_diff(from_glm(r), to_mat3(q)) <= eps<T>(8));
    // quatkit's matrix, handed to GLM, rotates as GLM's quaternion does.
    CHECK(max_abs_diff(rotate(q, v), to_glm(to_mat3(q)) * to_glm(v)) <= eps<T>(64));
    // Matrix → quaternion on both sides: the same rotation.
    CHECK(same_rotation(from_mat3(from_glm(r)), from_glm(glm::quat_cast(r)), eps<T>(16)));
    // 4×4: GLM's translate * mat4_cast (rotate, then translate) is to_mat4(q, t).
    const gmat4 rigid = glm::translate(gmat4(T(1)), to_glm(t)) * glm::mat4_cast(to_glm(q));
    CHECK(max_abs_diff(to_mat4(q, t), rigid) <= eps<T>(32));
    CHECK(max_abs_diff(from_glm(rigid), rigid) == 0);
    CHECK(max_abs_diff(to_mat4(q, t), to_glm(to_mat4(q, t))) == 0);
    const glm::vec<4, T, glm::defaultp> moved = to_glm(to_mat4(q, t)) * glm::vec<4, T, glm::defaultp>(to_glm(v), T(1));
    CHECK(max_abs_diff(rotate(q, v) + t, gvec3(moved)) <= eps<T>(64));
  }
}
