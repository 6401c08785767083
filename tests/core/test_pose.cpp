// Poses x ↦ R x + t (pose.hpp).  Specification: a pose acts as its 4×4
// matrix [R t; 0 1] computed independently in long double; a * b applies b
// first; inverse undoes; directions ignore the translation; q ≡ −q in
// approx_equal; text format → parse is the identity bit for bit.
#include <quatkit/pose.hpp>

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

// R x + t with R the sheet's matrix of q built in long double (reference.hpp).
template <class T> vec3<LD> apply_ld(const pose<T>& p, const vec3<T>& x) {
  const quatkit_test::mat3_ld r = quatkit_test::matrix_ld(p.rotation);
  const LD v[3] = {x.x, x.y, x.z};
  LD out[3];
  for (int i = 0; i < 3; ++i) out[i] = r.a[i][0] * v[0] + r.a[i][1] * v[1] + r.a[i][2] * v[2];
  return {out[0] + p.translation.x, out[1] + p.translation.y, out[2] + p.translation.z};
}

template <class T> LD vec_diff(const vec3<T>& a, const vec3<LD>& b) {
  LD e = 0;
  quatkit_test::keep_worst(e, std::fabs(a.x - b.x));
  quatkit_test::keep_worst(e, std::fabs(a.y - b.y));
  quatkit_test::keep_worst(e, std::fabs(a.z - b.z));
  return e;
}

template <class T> pose<T> random_pose(quatkit_test::rng& g) {
  return pose<T>::from_rotation_translation(g.unit_quaternion<T>(), g.vector<T>(10));
}

}  // namespace

TEMPLATE_TEST_CASE("transform_point is R x + t, transform_direction is R d", "[pose]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1301);
  for (int i = 0; i < 2000; ++i) {
    const pose<T> p = random_pose<T>(g);
    const vec3<T> x = g.vector<T>(10);
    CHECK(vec_diff(transform_point(p, x), apply_ld(p, x)) <= eps<T>(64));
    const vec3<LD> d = apply_ld(pose<T>::from_rotation(p.rotation), x);
    CHECK(vec_diff(transform_direction(p, x), d) <= eps<T>(64));
  }
}

TEMPLATE_TEST_CASE("a * b applies b first, then a; associative", "[pose]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1302);
  for (int i = 0; i < 2000; ++i) {
    const pose<T> a = random_pose<T>(g), b = random_pose<T>(g), c = random_pose<T>(g);
    const vec3<T> x = g.vector<T>(10);
    const vec3<T> bx = transform_point(b, x);
    CHECK(vec_diff(transform_point(a * b, x), apply_ld(a, bx)) <= eps<T>(256));
    CHECK(compose(a, b) == a * b);
    CHECK(approx_equal((a * b) * c, a * (b * c), eps<T>(256)));
  }
}

TEMPLATE_TEST_CASE("inverse undoes the pose from either side", "[pose]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1303);
  for (int i = 0; i < 2000; ++i) {
    const pose<T> p = random_pose<T>(g);
    CHECK(approx_equal(p * inverse(p), pose<T>::identity(), eps<T>(128)));
    CHECK(approx_equal(inverse(p) * p, pose<T>::identity(), eps<T>(128)));
    const vec3<T> x = g.vector<T>(10);
    const vec3<T> back = transform_point(inverse(p), transform_point(p, x));
    CHECK(vec_diff(back, quatkit_test::ld(x)) <= eps<T>(256));
  }
}

TEMPLATE_TEST_CASE("identity and the named factories", "[pose]", float, double) {
  using T = TestType;
  const vec3<T> x{1, -2, 3};
  CHECK(transform_point(pose<T>::identity(), x) == x);
  CHECK(transform_point(pose<T>::from_translation({4, 5, 6}), x) == vec3<T>{5, 3, 9});
  // 90° about z takes +x to +y (right-handed, active).
  const T h = std::sqrt(T(0.5));
  const pose<T> rz = pose<T>::from_rotation(quaternion<T>::from_wxyz(h, 0, 0, h));
  CHECK(vec_diff(transform_point(rz, vec3<T>{1, 0, 0}), vec3<LD>{0, 1, 0}) <= eps<T>(4));
  CHECK(transform_direction(pose<T>::from_translation({4, 5, 6}), x) == x);
}

TEMPLATE_TEST_CASE("approx_equal treats q and -q as the same pose, not a different translation", "[pose][edge]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1304);
  const pose<T> p = random_pose<T>(g);
  const pose<T> flipped{-p.rotation, p.translation};
  CHECK(approx_equal(p, flipped, T(0)));
  CHECK_FALSE(p == flipped);
  pose<T> moved = p;
  moved.translation.y += T(1e-3);
  CHECK_FALSE(approx_equal(p, moved, T(1e-4)));
  CHECK(approx_equal(p, moved, T(2e-3)));
}

TEMPLATE_TEST_CASE("try_make_pose normalizes and reports zero and non-finite input", "[pose][edge]", float, double) {
  using T = TestType;
  const auto ok = try_make_pose(quaternion<T>::from_wxyz(2, 0, 0, 0), vec3<T>{1, 2, 3});
  REQUIRE(ok.has_value());
  CHECK(ok->rotation == quaternion<T>::identity());
  CHECK(ok->translation == vec3<T>{1, 2, 3});
  const auto zero = try_make_pose(quaternion<T>::zero(), vec3<T>{});
  CHECK(zero.error().code == errc::zero_norm);
  CHECK(std::string(zero.error().message).find("make_pose") == 0);
  const auto nan = try_make_pose(quaternion<T>::identity(), vec3<T>{0, std::numeric_limits<T>::quiet_NaN(), 0});
  CHECK(nan.error().code == errc::non_finite);
  CHECK(normalized(pose<T>{quaternion<T>::zero(), {1, 2, 3}}).rotation == quaternion<T>::identity());
}

TEMPLATE_TEST_CASE("pose text: format then parse is the identity bit for bit", "[pose][text]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1305);
  for (int i = 0; i < 500; ++i) {
    pose<T> p = random_pose<T>(g);
    if (i == 0) p.translation.x = -T(0);
    if (i == 1) p.translation.z = std::numeric_limits<T>::denorm_min();
    if (i == 2) p.translation.y = std::numeric_limits<T>::max();
    const std::string s = format(p);
    const auto back = try_parse_pose<T>(s);
    REQUIRE(back.has_value());
    CHECK(std::memcmp(&*back, &p, sizeof p) == 0);
  }
  CHECK(format(pose<T>::from_translation({1, T(0.5), -2})) == "{q: [1, (0, 0, 0)], t: (1, 0.5, -2)}");
  const auto spaced = try_parse_pose<T>("  { q : [1, 0, 0, 0] , t : ( 1 , 2 , 3 ) }  ");
  REQUIRE(spaced.has_value());
  CHECK(*spaced == pose<T>::from_translation({1, 2, 3}));
}

TEMPLATE_TEST_CASE("pose text: malformed input names the place", "[pose][text][edge]", float, double) {
  using T = TestType;
  struct bad {
    const char* text;
    std::size_t position;
  };
  const bad cases[] = {
      {"", 0},
      {"{q: [1, (0, 0, 0)]}", 18},
      {"{q: [1, (0, 0, 0)], t: (1, 2)}", 28},  // at the ")" where a "," was due,
      {"{q: [1, (0, 0, 0)], t: (1, 2, 3, 4)}", 31},  // at the third ",",
      {"{q: [1, (0, 0, 0)], t: (1, 2, 3)} x", 34},
      {"{q: [1, (0, x, 0)], t: (1, 2, 3)}", 12},
      {"{q: [1, (0, 0, 0)], t: (1, 2, 3)", 32},
  };
  for (const bad& b : cases) {
    INFO(b.text);
    const auto r = try_parse_pose<T>(b.text);
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().code == errc::parse_error);
    CHECK(r.error().position == b.position);
    CHECK(parse_pose<T>(b.text) == pose<T>::identity());
  }
}
