// The convenience call forms give exactly the values of the typed forms they
// stand for: conventions named by string (checked, unchecked, constexpr),
// braced angle lists, and scalars of another arithmetic type than the
// quaternion's (converted once, at the call).  And the unchecked string forms
// keep their documented fallbacks for malformed strings.
#include <quatkit/algebra.hpp>
#include <quatkit/axis_angle.hpp>
#include <quatkit/euler.hpp>
#include <quatkit/slerp.hpp>

#include <array>
#include <string>

#include "catch.hpp"
#include "random_inputs.hpp"

using namespace quatkit;

TEMPLATE_TEST_CASE("Euler conventions by name: every string form is the typed form", "[euler][call_forms]", float, double) {
  using T = TestType;
  quatkit_test::rng g(5101);
  for (const euler_convention conv : all_euler_conventions) {
    const std::string name = to_string(conv);
    CAPTURE(name);
    CHECK(euler_convention::parse(name) == conv);
    for (int i = 0; i < 100; ++i) {
      const std::array<T, 3> angles{static_cast<T>(g.uniform(-4, 4)), static_cast<T>(g.uniform(-4, 4)),
                                    static_cast<T>(g.uniform(-4, 4))};
      const quaternion<T> q = from_euler(angles, conv);
      CHECK(from_euler(angles, name) == q);
      CHECK(try_from_euler(angles, name).value() == q);
      CHECK(from_euler({angles[0], angles[1], angles[2]}, name) == q);  // braced list, same type
      const euler_angles<T> e = to_euler(q, conv), by_name = to_euler(q, name);
      CHECK(by_name.angles == e.angles);
      CHECK(by_name.gimbal_lock == e.gimbal_lock);
    }
  }
}

TEMPLATE_TEST_CASE("Euler conventions by name: malformed strings", "[euler][call_forms][edge]", float, double) {
  using T = TestType;
  const std::array<T, 3> angles{T(0.3), T(-1.2), T(2.5)};
  const quaternion<T> q = from_euler(angles, euler_convention{euler_axes::zxz, euler_frame::intrinsic});
  for (const char* bad : {"", "xy", "xyzx", "xxy", "xYz", "abc", "ZZY", "x y"}) {
    CAPTURE(bad);
    CHECK_FALSE(try_from_euler(angles, bad));
    CHECK(try_from_euler(angles, bad).error().code == errc::invalid_argument);
    CHECK_FALSE(try_to_euler(q, bad));
    // The documented fallbacks of the unchecked forms: finite, never NaN.
    CHECK(from_euler(angles, bad) == quaternion<T>::identity());
    const euler_angles<T> e = to_euler(q, bad);
    CHECK((e.angles == std::array<T, 3>{0, 0, 0} && !e.gimbal_lock));
    CHECK(euler_convention::parse(bad) == euler_convention{});  // at run time: the default, extrinsic "xyz"
  }
}

TEST_CASE("braced angle lists: mixed element types are double", "[euler][call_forms]") {
  const euler_convention conv{euler_axes::zyx, euler_frame::intrinsic};
  CHECK(from_euler({0, 0, 1.5}, conv) == from_euler(std::array<double, 3>{0, 0, 1.5}, conv));
  CHECK(from_euler<float>({0.1, 0.2, 0.3}, conv) == from_euler(std::array<float, 3>{0.1f, 0.2f, 0.3f}, conv));
}

TEST_CASE("scalars of another type convert once, to the quaternion's type", "[algebra][call_forms]") {
  quatkit_test::rng g(5102);
  for (int i = 0; i < 1000; ++i) {
    const quatf q = g.any_quaternion<float>();
    const quatf p = g.unit_quaternion<float>();
    const vec3f axis = g.vector<float>();
    const double k = g.uniform(-3, 3), t = g.uniform(0, 1);
    const float kf = static_cast<float>(k), tf = static_cast<float>(t);
    CHECK(k * q == kf * q);
    CHECK(q * k == q * kf);
    CHECK(q / k == q / kf);
    CHECK(k * axis == kf * axis);
    CHECK(from_axis_angle(axis, k) == from_axis_angle(axis, kf));
    CHECK(try_from_axis_angle(axis, k).value() == from_axis_angle(axis, kf));
    CHECK(slerp(p, q, t) == slerp(p, q, tf));
    CHECK(is_unit(p, 1e-6) == is_unit(p, 1e-6f));
  }
  CHECK(radians_from_degrees(90) == radians_from_degrees(90.0));
  CHECK(degrees_from_radians(2) == degrees_from_radians(2.0));
}
