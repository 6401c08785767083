// Instantiates the whole public API for float and double under the compile
// check's language standard (C++17 and C++20), so template bodies — not only
// declarations — are checked by both standards and both compilers.
#include <quatkit/quatkit.hpp>

namespace {

template <class T> void use_everything() {
  using namespace quatkit;
  using Q = quaternion<T>;
  using V = vec3<T>;
  const Q a = Q::from_wxyz(1, 0, 0, 0), b = Q::from_xyzw(0, 0, 1, 0);
  const V v{1, 2, 3};
  volatile T sink = 0;
  Q q = a * b + a - b;
  q = T(2) * q / T(2);
  q = compose(q, -q);
  sink = dot(a, b) + norm(q) + squared_norm(q);
  q = normalized(q) + conjugate(q) + inverse(q) + canonical(q);
  q = try_normalized(q).value_or(a);
  q = try_inverse(q).value_or(a);
  sink = T(is_unit(q) + approx_equal(a, b, T(1)) + same_rotation(a, b, T(1)));
  q = from_axis_angle(v, T(1));
  q = try_from_axis_angle(v, T(1)).value_or(a);
  sink = to_axis_angle(q).angle + angle(q) + radians_from_degrees(T(1)) + degrees_from_radians(T(1));
  V r = rotate(q, v) + rotate_sandwich(q, v) + rotate_inverse(q, v);
  const mat3<T> m = to_mat3(q) * to_mat3_normalized(q);
  sink = determinant(m) + orthogonality_error(transpose(m)) + T(is_rotation(m, T(1)));
  const mat4<T> m4 = to_mat4(q, r);
  sink = m4.linear().at(0, 0) + (m * r).x;
  (void)sink;
}

}  // namespace

void quatkit_compile_check() {
  use_everything<float>();
  use_everything<double>();
}
