// The calls users write first compile and keep the quaternion's precision:
// a scalar argument never decides the type (`2.0 * quatf` is a quatf, the
// double converted to float), a braced list deduces its element type, and
// mixing float and double *objects* still does not compile (a conversion the
// user must write).  Compiled, never run: everything is a static_assert.
#include <quatkit/quatkit.hpp>

#include <type_traits>
#include <utility>

namespace {

using namespace quatkit;

template <class Expected, class Actual> constexpr bool is = std::is_same<Expected, Actual>::value;

// Detection idiom: is `rotate(A, B)` / `A * B` a valid call?
template <class, class, class = void> struct rotate_callable : std::false_type {};
template <class A, class B>
struct rotate_callable<A, B, std::void_t<decltype(rotate(std::declval<A>(), std::declval<B>()))>> : std::true_type {};
template <class, class, class = void> struct multipliable : std::false_type {};
template <class A, class B>
struct multipliable<A, B, std::void_t<decltype(std::declval<A>() * std::declval<B>())>> : std::true_type {};

constexpr quatf qf{};
constexpr vec3f vf{0, 0, 1};
constexpr mat3f mf{};
constexpr euler_convention zyx_intrinsic{euler_axes::zyx, euler_frame::intrinsic};

// Scalars next to float objects: double literals (and ints) convert, the result stays float.
static_assert(is<quatf, decltype(from_axis_angle(vec3f{0, 0, 1}, 0.5))>, "from_axis_angle(vec3f, double)");
static_assert(is<quatf, decltype(from_axis_angle(vf, 1))>, "from_axis_angle(vec3f, int)");
static_assert(is<result<quatf>, decltype(try_from_axis_angle(vf, 0.5))>, "try_from_axis_angle(vec3f, double)");
static_assert(is<quatf, decltype(from_axis_angle({0, 0, 1}, 0.5f))>, "a braced axis takes the angle's type (float)");
static_assert(is<quatd, decltype(from_axis_angle({0, 0, 1}, 0.5))>, "a braced axis takes the angle's type (double)");
static_assert(is<quatf, decltype(2.0 * quatf{})>, "double * quatf");
static_assert(is<quatf, decltype(qf * 2.0)>, "quatf * double");
static_assert(is<quatf, decltype(qf / 2.0)>, "quatf / double");
static_assert(is<quatf, decltype(2 * qf)>, "int * quatf");
static_assert(is<quatd, decltype(2.0f * quatd{})>, "float * quatd stays double");
static_assert(is<quatf&, decltype(std::declval<quatf&>() *= 2.0)>, "quatf *= double");
static_assert(is<quatf&, decltype(std::declval<quatf&>() /= 2.0)>, "quatf /= double");
static_assert(is<vec3f, decltype(2.0 * vf)>, "double * vec3f");
static_assert(is<vec3f, decltype(vf * 2.0)>, "vec3f * double");
static_assert(is<vec3f, decltype(vf / 2.0)>, "vec3f / double");
static_assert(is<bool, decltype(is_unit(qf, 1e-6))>, "is_unit(quatf, double)");
static_assert(is<bool, decltype(approx_equal(qf, qf, 1e-6))>, "approx_equal(quatf, quatf, double)");
static_assert(is<bool, decltype(same_rotation(qf, qf, 1e-6))>, "same_rotation(quatf, quatf, double)");
static_assert(is<bool, decltype(is_rotation(mf, 1e-5))>, "is_rotation(mat3f, double)");
static_assert(is<result<quatf>, decltype(try_from_mat3(mf, 1e-3))>, "try_from_mat3(mat3f, double)");
static_assert(is<result<quatf>, decltype(try_from_mat4(mat4f{}, 1e-3))>, "try_from_mat4(mat4f, double)");
static_assert(is<quatf, decltype(slerp(qf, qf, 0.5))>, "slerp(quatf, quatf, double)");
static_assert(is<quatf, decltype(nlerp(qf, qf, 0.5))>, "nlerp(quatf, quatf, double)");
static_assert(is<quatf, decltype(pow(qf, 0.5))>, "pow(quatf, double)");
static_assert(is<quatf, decltype(squad(qf, qf, qf, qf, 0.5))>, "squad(quatf..., double)");
static_assert(is<quatf, decltype(integrate(qf, vf, 0.01, velocity_frame::body))>, "integrate(quatf, vec3f, double)");
static_assert(is<quatf, decltype(integrate_body(qf, vf, 0.01))>, "integrate_body(quatf, vec3f, double)");
static_assert(is<quatf, decltype(integrate_world(qf, vf, 0.01))>, "integrate_world(quatf, vec3f, double)");
static_assert(is<result<quatf>, decltype(try_integrate(qf, vf, 0.01, velocity_frame::world))>, "try_integrate");
static_assert(is<vec3f, decltype(angular_velocity(qf, qf, 0.01, velocity_frame::body))>, "angular_velocity(..., double)");
static_assert(is<result<vec3f>, decltype(try_angular_velocity(qf, qf, 0.01, velocity_frame::body))>, "try_angular_velocity");

// Euler angles as braced lists: one element type deduces it; mixed types (or ints) give double.
static_assert(is<quatf, decltype(from_euler({0.1f, 0.2f, 0.3f}, zyx_intrinsic))>, "from_euler({float...}, conv)");
static_assert(is<quatd, decltype(from_euler({0.1, 0.2, 0.3}, zyx_intrinsic))>, "from_euler({double...}, conv)");
static_assert(is<quatd, decltype(from_euler({0, 0, 1.5}, zyx_intrinsic))>, "from_euler({int, int, double}, conv)");
static_assert(is<quatd, decltype(from_euler({0, 0, 1}, "xyz"))>, "from_euler({int...}, seq)");
static_assert(is<quatf, decltype(from_euler<float>({0.1, 0.2, 0.3}, "ZYX"))>, "from_euler<float>({double...}, seq)");
static_assert(is<quatf, decltype(from_euler({0.1f, 0.2f, 0.3f}, "ZYX"))>, "from_euler({float...}, seq)");
static_assert(is<quatf, decltype(from_euler(std::array<float, 3>{}, "ZYX"))>, "from_euler(array<float>, seq)");
static_assert(is<result<quatf>, decltype(try_from_euler({0.1f, 0.2f, 0.3f}, "ZYX"))>, "try_from_euler({float...}, seq)");
static_assert(is<result<quatd>, decltype(try_from_euler({0, 0, 1.5}, zyx_intrinsic))>, "try_from_euler({mixed}, conv)");
static_assert(is<euler_angles<float>, decltype(to_euler(qf, "ZYX"))>, "to_euler(quatf, seq)");
static_assert(is<euler_angles<float>, decltype(to_euler(qf, {euler_axes::zyx, euler_frame::intrinsic}))>,
              "a braced convention is still a convention, not a string");
static_assert(is<quatd, decltype(from_euler(std::array<double, 3>{}, {euler_axes::zyx, euler_frame::intrinsic}))>,
              "from_euler(array, braced convention)");

// Euler conventions named by string at compile time.
constexpr euler_convention parsed = euler_convention::parse("ZYX");
static_assert(parsed == zyx_intrinsic, "euler_convention::parse is constexpr");
static_assert(euler_convention::parse("zxz") == euler_convention{euler_axes::zxz, euler_frame::extrinsic}, "extrinsic");

// Degrees: an integer argument gives a double, not an integer division.
static_assert(is<double, decltype(radians_from_degrees(90))>, "radians_from_degrees(int) is double");
static_assert(radians_from_degrees(180) > 3.14159 && radians_from_degrees(180) < 3.1416, "radians_from_degrees(180)");
static_assert(is<float, decltype(radians_from_degrees(90.0f))>, "radians_from_degrees(float) is float");
static_assert(degrees_from_radians(1) > 57.29 && degrees_from_radians(1) < 57.30, "degrees_from_radians(1)");

// Objects of different precision do not mix silently: the user converts.
static_assert(!rotate_callable<quatf, vec3d>::value, "rotate(quatf, vec3d) must not compile");
static_assert(rotate_callable<quatf, vec3f>::value, "the detector itself works");
static_assert(!multipliable<quatf, quatd>::value, "quatf * quatd must not compile");
static_assert(multipliable<quatf, double>::value && multipliable<quatd, float>::value, "scalars convert");

}  // namespace
