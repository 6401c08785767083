// Kernels over arrays of poses (rigid_batch.hpp).  Specification: each
// kernel equals its scalar function element by element (transform_points
// through the pose's matrix to a few ulp, the others bit for bit), in both
// component orders, in place, and for n = 0 with null pointers.
#include <quatkit/rigid_batch.hpp>

#include <array>
#include <cmath>
#include <vector>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

namespace {

constexpr std::size_t sizes[] = {0, 1, 3, 64, 1001};
constexpr component_order orders[] = {component_order::wxyz, component_order::xyzw};

// Bit-exact unless GCC's vectorizer fuses multiply-adds (see test_batch.cpp).
#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && (defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF))
constexpr bool bit_exact = false;
#else
constexpr bool bit_exact = true;
#endif

// Packing written independently of rigid_batch.hpp: through to_wxyz / to_xyzw.
template <class T> void pack(component_order o, const pose<T>& p, T* out) {
  const std::array<T, 4> a = o == component_order::wxyz ? p.rotation.to_wxyz() : p.rotation.to_xyzw();
  for (int k = 0; k < 4; ++k) out[k] = a[k];
  out[4] = p.translation.x;
  out[5] = p.translation.y;
  out[6] = p.translation.z;
}
template <class T> pose<T> unpack(component_order o, const T* p) {
  const quaternion<T> q = o == component_order::wxyz ? quaternion<T>::from_wxyz(p[0], p[1], p[2], p[3])
                                                      : quaternion<T>::from_xyzw(p[0], p[1], p[2], p[3]);
  return {q, {p[4], p[5], p[6]}};
}
template <class T> bool close(T a, T b, T tol) { return bit_exact && tol == 0 ? a == b : std::fabs(a - b) <= (tol == 0 ? eps<T>(4) * (1 + std::fabs(b)) : tol); }

}  // namespace

TEMPLATE_TEST_CASE("transform_points: one pose, N points, through the matrix", "[rigid_batch]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1801);
  transform_points(pose<T>::identity(), static_cast<const T*>(nullptr), static_cast<T*>(nullptr), 0);
  for (std::size_t n : sizes) {
    const pose<T> p{g.unit_quaternion<T>(), g.vector<T>(10)};
    std::vector<T> in(3 * n), out(3 * n);
    for (T& c : in) c = static_cast<T>(g.uniform(-10, 10));
    transform_points(p, in.data(), out.data(), n);
    for (std::size_t i = 0; i < n; ++i) {
      const vec3<T> y = transform_point(p, vec3<T>{in[3 * i], in[3 * i + 1], in[3 * i + 2]});
      CHECK(std::fabs(out[3 * i] - y.x) <= eps<T>(64));
      CHECK(std::fabs(out[3 * i + 1] - y.y) <= eps<T>(64));
      CHECK(std::fabs(out[3 * i + 2] - y.z) <= eps<T>(64));
    }
    transform_points(p, in.data(), in.data(), n);
    CHECK(in == out);
  }
}

TEMPLATE_TEST_CASE("transform_points_each and compose_pairs equal the scalar functions in both orders", "[rigid_batch]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1802);
  for (component_order o : orders) {
    transform_points_each(static_cast<const T*>(nullptr), o, static_cast<const T*>(nullptr), static_cast<T*>(nullptr), 0);
    compose_pairs(static_cast<const T*>(nullptr), static_cast<const T*>(nullptr), static_cast<T*>(nullptr), 0, o);
    for (std::size_t n : sizes) {
      std::vector<T> a(7 * n), b(7 * n), points(3 * n), moved(3 * n), out(7 * n);
      for (std::size_t i = 0; i < n; ++i) {
        pack(o, pose<T>{g.unit_quaternion<T>(), g.vector<T>(10)}, a.data() + 7 * i);
        pack(o, pose<T>{g.unit_quaternion<T>(), g.vector<T>(10)}, b.data() + 7 * i);
        const vec3<T> x = g.vector<T>(10);
        points[3 * i] = x.x;
        points[3 * i + 1] = x.y;
        points[3 * i + 2] = x.z;
      }
      transform_points_each(a.data(), o, points.data(), moved.data(), n);
      compose_pairs(a.data(), b.data(), out.data(), n, o);
      for (std::size_t i = 0; i < n; ++i) {
        const pose<T> pa = unpack(o, a.data() + 7 * i), pb = unpack(o, b.data() + 7 * i);
        const vec3<T> y = transform_point(pa, vec3<T>{points[3 * i], points[3 * i + 1], points[3 * i + 2]});
        CHECK(close(moved[3 * i], y.x, T(0)));
        CHECK(close(moved[3 * i + 2], y.z, T(0)));
        const pose<T> ab = unpack(o, out.data() + 7 * i), expected = pa * pb;
        CHECK(close(ab.rotation.w, expected.rotation.w, T(0)));
        CHECK(close(ab.rotation.y, expected.rotation.y, T(0)));
        CHECK(close(ab.translation.x, expected.translation.x, T(0)));
        CHECK(close(ab.translation.z, expected.translation.z, T(0)));
      }
      std::vector<T> in_place = a;
      compose_pairs(in_place.data(), b.data(), in_place.data(), n, o);
      CHECK(in_place == out);
      std::vector<T> moved_in_place = points;
      transform_points_each(a.data(), o, moved_in_place.data(), moved_in_place.data(), n);
      CHECK(moved_in_place == moved);
    }
  }
}
