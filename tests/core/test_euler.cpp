// Euler angles: the 24 conventions (12 axis sequences × extrinsic/intrinsic)
// with scipy.spatial.transform.Rotation's notation, semantics, ranges and
// gimbal-lock choices; both directions; float and double.
#include <quatkit/euler.hpp>

#include <quatkit/algebra.hpp>
#include <quatkit/axis_angle.hpp>
#include <quatkit/rotate.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <string>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::pi_ld;
using quatkit_test::sign_free_distance;
using quatkit_test::type_name;

namespace {

// The sequence's axes as indices 0, 1, 2, read back from the string notation
// (so the tests do not reuse the header's table).
std::array<int, 3> axes_of(euler_convention c) {
  const std::string s = to_string(c);
  std::array<int, 3> a{};
  for (int n = 0; n < 3; ++n) a[n] = (s[n] | 0x20) - 'x';  // 'X' | 0x20 == 'x'
  return a;
}

template <class T> vec3<T> basis(int axis) {
  vec3<T> e{0, 0, 0};
  (axis == 0 ? e.x : axis == 1 ? e.y : e.z) = T(1);
  return e;
}

// The singular middle angles: ±π/2 for Tait–Bryan, 0 and π for proper Euler.
std::array<long double, 2> singular_middles(euler_convention c) {
  if (is_proper_euler(c.axes)) return {0.0L, pi_ld};
  return {-pi_ld / 2, pi_ld / 2};
}

// Distance of a middle angle from the nearest singular value.
long double gimbal_distance(euler_convention c, long double middle) {
  const auto s = singular_middles(c);
  return std::min(std::fabs(middle - s[0]), std::fabs(middle - s[1]));
}

// |a − b| modulo 2π (so π and −π are the same angle).
long double angle_diff(long double a, long double b) {
  long double d = std::fmod(std::fabs(a - b), 2 * pi_ld);
  return std::min(d, 2 * pi_ld - d);
}

template <class T> bool in_range(const euler_angles<T>& e, euler_convention c) {
  const T pi = T(pi_ld);
  const bool outer = e.angles[0] >= -pi && e.angles[0] <= pi && e.angles[2] >= -pi && e.angles[2] <= pi;
  const bool middle = is_proper_euler(c.axes) ? (e.angles[1] >= 0 && e.angles[1] <= pi)
                                              : (e.angles[1] >= -pi / 2 && e.angles[1] <= pi / 2);
  return outer && middle;
}

// Random angles inside scipy's output ranges.
template <class T> std::array<T, 3> random_angles(quatkit_test::rng& g, euler_convention c) {
  const double p = static_cast<double>(pi_ld);
  const double m = is_proper_euler(c.axes) ? g.uniform(0, p) : g.uniform(-p / 2, p / 2);
  return {static_cast<T>(g.uniform(-p, p)), static_cast<T>(m), static_cast<T>(g.uniform(-p, p))};
}

// ---- an independent model of the conventions: rotation matrices in long double ----
using mat = std::array<std::array<long double, 3>, 3>;

// Rodrigues: rotation by θ about the unit axis u (right-hand rule, active).
mat rodrigues(const std::array<long double, 3>& u, long double t) {
  const long double c = std::cos(t), s = std::sin(t), k = 1 - c;
  return {{{c + u[0] * u[0] * k, u[0] * u[1] * k - u[2] * s, u[0] * u[2] * k + u[1] * s},
           {u[1] * u[0] * k + u[2] * s, c + u[1] * u[1] * k, u[1] * u[2] * k - u[0] * s},
           {u[2] * u[0] * k - u[1] * s, u[2] * u[1] * k + u[0] * s, c + u[2] * u[2] * k}}};
}
mat mul(const mat& a, const mat& b) {
  mat r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) r[i][j] += a[i][k] * b[k][j];
  return r;
}
std::array<long double, 3> column(const mat& m, int j) { return {m[0][j], m[1][j], m[2][j]}; }
std::array<long double, 3> unit(int axis) {
  std::array<long double, 3> e{0, 0, 0};
  e[axis] = 1;
  return e;
}

// The rotation matrix of Euler angles by their DEFINITION: extrinsic — each
// rotation about a fixed world axis, applied first to last; intrinsic — each
// rotation about the body axis as moved by the rotations before it.
mat euler_matrix(const std::array<long double, 3>& angles, euler_convention c) {
  const std::array<int, 3> ax = axes_of(c);
  mat m = rodrigues(unit(ax[0]), angles[0]);
  for (int n = 1; n < 3; ++n) {
    // the n-th axis: fixed (extrinsic) or carried along by the rotation so far (intrinsic)
    const std::array<long double, 3> axis = c.frame == euler_frame::extrinsic ? unit(ax[n]) : column(m, ax[n]);
    m = mul(rodrigues(axis, angles[n]), m);
  }
  return m;
}

}  // namespace

// ---------------------------------------------------------------------------
// Notation: the parser and to_string.
// ---------------------------------------------------------------------------

TEST_CASE("the 24 conventions and their scipy names", "[euler][parse]") {
  const char* names[24] = {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
                           "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"};
  std::set<std::string> seen;
  for (int n = 0; n < 24; ++n) {
    const euler_convention c = all_euler_conventions[n];
    CHECK(std::string(to_string(c)) == names[n]);
    const result<euler_convention> p = try_parse_euler_convention(names[n]);
    REQUIRE(p.has_value());
    CHECK(*p == c);
    CHECK(p->frame == (n < 12 ? euler_frame::extrinsic : euler_frame::intrinsic));
    CHECK(is_proper_euler(c.axes) == (names[n][0] == names[n][2]));
    seen.insert(to_string(c));
  }
  CHECK(seen.size() == 24);
  CHECK(euler_convention{euler_axes::zyx, euler_frame::intrinsic} != euler_convention{euler_axes::zyx, euler_frame::extrinsic});
  CHECK(euler_convention{euler_axes::zyx, euler_frame::intrinsic} != euler_convention{euler_axes::zyz, euler_frame::intrinsic});
  // The parser and the names are usable at compile time.
  static_assert(try_parse_euler_convention("ZXZ").has_value(), "constexpr parse");
  static_assert(*try_parse_euler_convention("ZXZ") == euler_convention{euler_axes::zxz, euler_frame::intrinsic},
                "constexpr parse");
  static_assert(!try_parse_euler_convention("xyZ").has_value(), "constexpr parse rejects");
  static_assert(all_euler_conventions.size() == 24, "24 conventions");
  static_assert(to_string(euler_convention{euler_axes::yzx, euler_frame::intrinsic})[0] == 'Y', "constexpr to_string");
}

TEST_CASE("malformed convention strings are invalid_argument, naming the argument", "[euler][parse][edge]") {
  struct bad {
    const char* seq;
    const char* why;  // a word the message must contain
    std::size_t position;
  };
  const bad cases[] = {
      {"xyZ", "mixes", 2}, {"XYz", "mixes", 2},  {"xYx", "mixes", 1},  {"xxy", "twice", 1},  {"XYY", "twice", 2},
      {"zzz", "twice", 1}, {"xy", "exactly 3", 2}, {"", "exactly 3", 0}, {"xyzx", "exactly 3", 3},
      {"abc", "only x, y, z", 0}, {"xya", "only x, y, z", 2}, {"x y", "only x, y, z", 1}, {"xyw", "only x, y, z", 2},
  };
  for (const bad& b : cases) {
    INFO("seq = \"" << b.seq << "\"");
    const result<euler_convention> r = try_parse_euler_convention(b.seq);
    REQUIRE_FALSE(r.has_value());
    CHECK(r.error().code == errc::invalid_argument);
    const std::string msg = r.error().message;
    CHECK(msg.find("parse_euler_convention") != std::string::npos);
    CHECK(msg.find("`seq`") != std::string::npos);
    CHECK(msg.find(b.why) != std::string::npos);
    CHECK(r.error().position == b.position);
    // the string overloads report the same problem under their own name
    const auto f = try_from_euler(std::array<double, 3>{0.1, 0.2, 0.3}, b.seq);
    REQUIRE_FALSE(f.has_value());
    CHECK(f.error().code == errc::invalid_argument);
    CHECK(std::string(f.error().message).rfind("from_euler: `seq`", 0) == 0);
    const auto t = try_to_euler(quatd::identity(), b.seq);
    REQUIRE_FALSE(t.has_value());
    CHECK(t.error().code == errc::invalid_argument);
    CHECK(std::string(t.error().message).rfind("to_euler: `seq`", 0) == 0);
  }
  // a proper Euler sequence repeats an axis, but not adjacently: valid
  CHECK(try_parse_euler_convention("xyx").has_value());
}

// ---------------------------------------------------------------------------
// from_euler: the definition.
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("from_euler is the product of elementary rotations in the documented order", "[euler]", float,
                   double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng g(101);
  long double worst_product = 0, worst_matrix = 0;
  for (const euler_convention c : all_euler_conventions) {
    INFO("convention " << to_string(c));
    const std::array<int, 3> ax = axes_of(c);
    for (int n = 0; n < 2000; ++n) {
      // any angles, not only the output ranges
      const std::array<T, 3> a{static_cast<T>(g.uniform(-7, 7)), static_cast<T>(g.uniform(-7, 7)),
                               static_cast<T>(g.uniform(-7, 7))};
      const Q r0 = from_axis_angle(basis<T>(ax[0]), a[0]);
      const Q r1 = from_axis_angle(basis<T>(ax[1]), a[1]);
      const Q r2 = from_axis_angle(basis<T>(ax[2]), a[2]);
      // extrinsic "ijk": q = R_k(c) R_j(b) R_i(a); intrinsic "IJK": q = R_i(a) R_j(b) R_k(c)
      const Q expected = c.frame == euler_frame::extrinsic ? r2 * (r1 * r0) : (r0 * r1) * r2;
      const Q q = from_euler(a, c);
      // the same quaternion, sign included (scipy does not canonicalize from_euler)
      const long double dp = std::max({std::fabs(static_cast<long double>(q.w) - expected.w),
                                       std::fabs(static_cast<long double>(q.x) - expected.x),
                                       std::fabs(static_cast<long double>(q.y) - expected.y),
                                       std::fabs(static_cast<long double>(q.z) - expected.z)});
      worst_product = std::max(worst_product, dp);
      CHECK(approx_equal(q, expected, eps<T>(2)));
      // and the rotation that the definition (fixed or moving axes) describes
      const mat m = euler_matrix({a[0], a[1], a[2]}, c);
      for (int j = 0; j < 3; ++j) {
        const vec3<T> v = rotate(q, basis<T>(j));
        const long double dv = std::max({std::fabs(v.x - m[0][j]), std::fabs(v.y - m[1][j]), std::fabs(v.z - m[2][j])});
        worst_matrix = std::max(worst_matrix, dv);
        if (dv > eps<T>(8)) CHECK(dv <= eps<T>(8));
      }
      if (n == 0) {
        const result<Q> t = try_from_euler(a, c);
        REQUIRE(t.has_value());
        CHECK(*t == q);
        CHECK(*try_from_euler(a, to_string(c)) == q);
      }
    }
  }
  std::printf("accuracy euler from_euler_vs_product %s: %.3g\n", type_name<T>(), static_cast<double>(worst_product));
  std::printf("accuracy euler from_euler_vs_matrix %s: %.3g\n", type_name<T>(), static_cast<double>(worst_matrix));
}

TEMPLATE_TEST_CASE("intrinsic \"IJK\" (a, b, c) is extrinsic \"kji\" (c, b, a)", "[euler]", float, double) {
  using T = TestType;
  quatkit_test::rng g(102);
  for (int s = 0; s < 12; ++s) {
    const euler_convention in{static_cast<euler_axes>(s), euler_frame::intrinsic};
    std::string rev = to_string(in);
    std::reverse(rev.begin(), rev.end());
    for (char& ch : rev) ch = static_cast<char>(ch | 0x20);
    const euler_convention ex = *try_parse_euler_convention(rev);
    INFO(to_string(in) << " vs " << to_string(ex));
    for (int n = 0; n < 1000; ++n) {
      const std::array<T, 3> a = random_angles<T>(g, in);
      const quaternion<T> qi = from_euler(a, in);
      CHECK(approx_equal(qi, from_euler(std::array<T, 3>{a[2], a[1], a[0]}, ex), eps<T>(4)));
      // away from gimbal lock, to_euler computes the same thing: bit-identical, reversed
      const euler_angles<T> ei = to_euler(qi, in), ee = to_euler(qi, ex);
      REQUIRE(ei.gimbal_lock == ee.gimbal_lock);
      if (!ei.gimbal_lock) {
        CHECK(ei.angles[0] == ee.angles[2]);
        CHECK(ei.angles[1] == ee.angles[1]);
        CHECK(ei.angles[2] == ee.angles[0]);
      }
    }
  }
}

// ---------------------------------------------------------------------------
// to_euler: round trips, ranges.
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("round trip angles → q → angles → q on random angles, every convention", "[euler]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng g(103);
  long double worst_rotation = 0, worst_angles = 0;
  for (const euler_convention c : all_euler_conventions) {
    INFO("convention " << to_string(c));
    for (int n = 0; n < 2000; ++n) {
      const std::array<T, 3> a = random_angles<T>(g, c);
      const Q q = from_euler(a, c);
      const euler_angles<T> e = to_euler(q, c);
      CHECK(in_range(e, c));
      const Q back = from_euler(e.angles, c);
      const long double dr = sign_free_distance(q, back);
      worst_rotation = std::max(worst_rotation, dr);
      if (dr > eps<T>(4)) CHECK(dr <= eps<T>(4));
      // the angles themselves, where they are determined: away from gimbal
      // lock (error ~ ε / sin(distance)), and away from the ±π seam of the outer angles
      const long double dist = gimbal_distance(c, a[1]);
      if (dist > 0.1L) {
        CHECK_FALSE(e.gimbal_lock);
        long double da = 0;
        for (int k = 0; k < 3; ++k) da = std::max(da, angle_diff(e.angles[k], a[k]));
        worst_angles = std::max(worst_angles, da);
        if (da > eps<T>(16)) CHECK(da <= eps<T>(16));
      }
    }
  }
  std::printf("accuracy euler round_trip_angles %s: %.3g\n", type_name<T>(), static_cast<double>(worst_angles));
  std::printf("accuracy euler round_trip_rotation %s: %.3g\n", type_name<T>(), static_cast<double>(worst_rotation));
}

TEMPLATE_TEST_CASE("random unit quaternions: angles in scipy's ranges, rotation reproduced", "[euler]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng g(104);
  long double worst = 0;
  for (const euler_convention c : all_euler_conventions) {
    INFO("convention " << to_string(c));
    for (int n = 0; n < 2000; ++n) {
      const Q q = g.unit_quaternion<T>();
      const euler_angles<T> e = to_euler(q, c);
      CHECK(in_range(e, c));
      const long double dr = sign_free_distance(q, from_euler(e.angles, c));
      worst = std::max(worst, dr);
      if (dr > eps<T>(4)) CHECK(dr <= eps<T>(4));
      // and against the definition, independently of from_euler
      const mat m = euler_matrix({e.angles[0], e.angles[1], e.angles[2]}, c);
      for (int j = 0; j < 3; ++j) {
        const vec3<T> v = rotate(q, basis<T>(j));
        const long double dv = std::max({std::fabs(v.x - m[0][j]), std::fabs(v.y - m[1][j]), std::fabs(v.z - m[2][j])});
        if (dv > eps<T>(16)) CHECK(dv <= eps<T>(16));
      }
    }
  }
  std::printf("accuracy euler quat_round_trip_rotation %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("named rotations: identity, 180° about each axis and an oblique one, 1e-9 rad", "[euler][edge]",
                   float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T s = T(1) / std::sqrt(T(3));
  const Q named[] = {
      Q::identity(),
      Q::from_wxyz(0, 1, 0, 0),
      Q::from_wxyz(0, 0, 1, 0),
      Q::from_wxyz(0, 0, 0, 1),
      Q::from_wxyz(0, s, s, s),  // 180° about (1, 1, 1)
      from_axis_angle(vec3<T>{1, -2, 3}, T(2.5)),
      from_axis_angle(vec3<T>{1, 0, 0}, T(1e-9)),
      from_axis_angle(vec3<T>{0, 1, 1}, T(1e-9)),
      from_axis_angle(vec3<T>{-1, 2, 0.5}, T(3.14159)),
  };
  for (const euler_convention c : all_euler_conventions) {
    for (const Q& q : named) {
      INFO("convention " << to_string(c) << ", q = [" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << "]");
      const euler_angles<T> e = to_euler(q, c);
      CHECK(in_range(e, c));
      // In the gimbal-lock band the third angle is zeroed, as scipy does, which
      // costs up to the middle angle's distance δ from its singular value (the
      // 1e-9 rad rotations about an axis across the sequence's first axis are such a case).
      const long double delta = e.gimbal_lock ? gimbal_distance(c, e.angles[1]) : 0;
      CHECK(sign_free_distance(q, from_euler(e.angles, c)) <= eps<T>(4) + delta);
    }
    // the identity: all angles zero; for proper Euler sequences that is gimbal lock (middle angle 0)
    const euler_angles<T> id = to_euler(Q::identity(), c);
    CHECK(id.angles == std::array<T, 3>{0, 0, 0});
    CHECK(id.gimbal_lock == is_proper_euler(c.axes));
  }
}

// ---------------------------------------------------------------------------
// Gimbal lock.
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("gimbal lock in every sequence: flag set, third angle zeroed, rotation reproduced", "[euler][edge]",
                   float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng g(105);
  const T tol = euler_gimbal_tolerance<T>();
  long double worst_exact = 0, worst_near = 0;
  for (const euler_convention c : all_euler_conventions) {
    const std::array<long double, 2> sing = singular_middles(c);
    for (int which = 0; which < 2; ++which) {
      // exactly singular, and 1e-9 rad away on the side inside the range
      // (in float, π/2 ± 1e-9 rounds to π/2 itself; 1e-9 and π − 1e-9 do not)
      const long double inward = (which == 0) ? 1 : -1;
      const long double middles[] = {sing[which], sing[which] + inward * 1e-9L, sing[which] - inward * 1e-9L};
      for (int m = 0; m < 3; ++m) {
        INFO("convention " << to_string(c) << ", middle angle " << static_cast<double>(middles[m]));
        for (int n = 0; n < 300; ++n) {
          const double p = static_cast<double>(pi_ld);
          const std::array<T, 3> a{static_cast<T>(g.uniform(-p, p)), static_cast<T>(middles[m]),
                                   static_cast<T>(g.uniform(-p, p))};
          const Q q = from_euler(a, c);
          const euler_angles<T> e = to_euler(q, c);
          REQUIRE(e.gimbal_lock);
          CHECK(e.angles[2] == 0);  // scipy zeroes the third angle, extrinsic and intrinsic alike
          CHECK_FALSE(std::signbit(e.angles[2]));
          CHECK(in_range(e, c));
          CHECK(gimbal_distance(c, e.angles[1]) <= tol);
          // The rotation is reproduced: to rounding when the middle angle is
          // exactly singular; within the 1e-9 offset otherwise (only the outer
          // angles' sum or difference is kept, as in scipy).
          const long double dr = sign_free_distance(q, from_euler(e.angles, c));
          const long double offset = std::fabs(static_cast<long double>(a[1]) - sing[which]);
          if (m == 0) worst_exact = std::max(worst_exact, dr);
          else worst_near = std::max(worst_near, dr);
          const long double bound = eps<T>(4) + offset;
          if (dr > bound) CHECK(dr <= bound);
          // from_euler accepts the out-of-range side too: the output is brought into range
          // (a middle angle past ±π/2 becomes one inside it, with the outer angles turned by π).
        }
      }
    }
    // Clearly outside the tolerance, no gimbal lock is reported.
    for (int which = 0; which < 2; ++which) {
      const long double inward = (which == 0) ? 1 : -1;
      const std::array<T, 3> a{T(0.3), static_cast<T>(sing[which] + inward * 10 * tol), T(-0.7)};
      const euler_angles<T> e = to_euler(from_euler(a, c), c);
      CHECK_FALSE(e.gimbal_lock);
      CHECK(e.angles[2] != 0);
      const std::array<T, 3> b{T(0.3), static_cast<T>(sing[which] + inward * tol / 10), T(-0.7)};
      CHECK(to_euler(from_euler(b, c), c).gimbal_lock);
    }
  }
  std::printf("accuracy euler gimbal_exact_rotation %s: %.3g\n", type_name<T>(), static_cast<double>(worst_exact));
  std::printf("accuracy euler gimbal_1e-9_rotation %s: %.3g\n", type_name<T>(), static_cast<double>(worst_near));
}

// ---------------------------------------------------------------------------
// Reference values.
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("hand-derived scipy reference values", "[euler]", float, double) {
  // Derived by hand from the definitions (not copied from a program run), and
  // agreeing with scipy 1.10.1's Rotation.from_euler / as_euler:
  //  * q = [½, ½, ½, ½] (120° about (1, 1, 1)) maps x → y, y → z, z → x.
  //    Extrinsic "xyz": Rz(c) Ry(b) Rx(a) = that matrix gives −sin b = M₃₁ = 0,
  //    tan c = M₂₁/M₁₁ = 1/0, tan a = M₃₂/M₃₃ = 1/0: (π/2, 0, π/2).  Check:
  //    Rx(90°) then Rz(90°) takes x → x → y, y → z → z, z → −y → x.
  //  * intrinsic "ZYX" (a, b, c) = extrinsic "xyz" (c, b, a): (π/2, 0, π/2).
  //  * extrinsic "zxz": M₃₃ = cos b = 0 → b = π/2; R e_z = Rz(c)(0, −1, 0) =
  //    (sin c, −cos c, 0) = e_x → c = π/2; row 3 of R = (sin a, cos a, 0) =
  //    (0, 1, 0) → a = 0: (0, π/2, π/2).
  //  * intrinsic "XYZ": M₁₃ = sin b = 1, gimbal lock; third angle 0, then
  //    Rx(a) Ry(π/2) e_x = (0, sin a, −cos a) = e_y → a = π/2: (π/2, π/2, 0).
  //  * from_euler "xyz" (π/2, π/2, 0) = Ry(90°) Rx(90°) = [½, ½, ½, −½].
  //  * gimbal lock, extrinsic "xyz" (0, π/2, π/2): Ry(π/2) Rx(a) = Rz(−a) Ry(π/2), so
  //    Rz(c) Ry(π/2) Rx(a) = Ry(π/2) Rx(a − c): scipy returns (−π/2, π/2, 0);
  //    (0, −π/2, π/2): Ry(−π/2) Rx(a) = Rz(a) Ry(−π/2): (π/2, −π/2, 0).
  //  * gimbal lock, intrinsic "XYZ" (0, π/2, π/2): Ry(π/2) Rz(c) = Rx(c) Ry(π/2): (π/2, π/2, 0).
  //  * gimbal lock, intrinsic "ZXZ" (0.3, 0, 0.5) = Rz(0.8): (0.8, 0, 0);
  //    extrinsic "zxz" (0.3, π, 0.5): Rz(0.5) Rx(π) Rz(0.3) = Rx(π) Rz(−0.2) = "zxz" (−0.2, π, 0).
  using T = TestType;
  using Q = quaternion<T>;
  const T h = T(pi_ld / 2), pi = T(pi_ld), half = T(0.5);
  const Q q120 = Q::from_wxyz(half, half, half, half);
  struct ref {
    const char* seq;
    Q q;
    std::array<T, 3> angles;
    bool gimbal;
  };
  const ref refs[] = {
      {"xyz", q120, {h, 0, h}, false},
      {"ZYX", q120, {h, 0, h}, false},
      {"zxz", q120, {0, h, h}, false},
      {"XYZ", q120, {h, h, 0}, true},
      {"xyz", from_euler(std::array<T, 3>{0, h, h}, *try_parse_euler_convention("xyz")), {-h, h, 0}, true},
      {"xyz", from_euler(std::array<T, 3>{0, -h, h}, *try_parse_euler_convention("xyz")), {h, -h, 0}, true},
      {"XYZ", from_euler(std::array<T, 3>{0, h, h}, *try_parse_euler_convention("XYZ")), {h, h, 0}, true},
      {"ZXZ", from_euler(std::array<T, 3>{T(0.3), 0, T(0.5)}, *try_parse_euler_convention("ZXZ")), {T(0.8), 0, 0}, true},
      {"zxz", from_euler(std::array<T, 3>{T(0.3), pi, T(0.5)}, *try_parse_euler_convention("zxz")), {T(-0.2), pi, 0}, true},
      {"xyz", Q::from_wxyz(std::sqrt(half), std::sqrt(half), 0, 0), {h, 0, 0}, false},  // 90° about x
      {"zyx", Q::from_wxyz(std::sqrt(half), 0, 0, std::sqrt(half)), {h, 0, 0}, false},  // 90° about z
  };
  for (const ref& r : refs) {
    INFO(r.seq << " expected (" << r.angles[0] << ", " << r.angles[1] << ", " << r.angles[2] << ")");
    const result<euler_angles<T>> e = try_to_euler(r.q, r.seq);
    REQUIRE(e.has_value());
    INFO("got (" << e->angles[0] << ", " << e->angles[1] << ", " << e->angles[2] << ")");
    CHECK(e->gimbal_lock == r.gimbal);
    for (int k = 0; k < 3; ++k) CHECK(std::fabs(e->angles[k] - r.angles[k]) <= eps<T>(8));
  }
  const Q q = *try_from_euler(std::array<T, 3>{h, h, 0}, "xyz");
  CHECK(approx_equal(q, Q::from_wxyz(half, half, half, -half), eps<T>(2)));
}

// ---------------------------------------------------------------------------
// Sign, norm and non-finite input.
// ---------------------------------------------------------------------------

TEMPLATE_TEST_CASE("q and −q give identical angles", "[euler][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng g(106);
  for (const euler_convention c : all_euler_conventions) {
    INFO("convention " << to_string(c));
    for (int n = 0; n < 1000; ++n) {
      const Q q = g.unit_quaternion<T>();
      const euler_angles<T> a = to_euler(q, c), b = to_euler(-q, c);
      CHECK(a.angles == b.angles);
      CHECK(a.gimbal_lock == b.gimbal_lock);
    }
    // 180° rotations (w = 0, either sign of zero) and a gimbal-locked one
    const Q half_turns[] = {Q::from_wxyz(0, 1, 0, 0), Q::from_wxyz(0, 0, 1, 0), Q::from_wxyz(0, 0, 0, 1),
                            Q::from_wxyz(T(-0.0), T(0.6), 0, T(-0.8)),
                            from_euler(std::array<T, 3>{T(0.4), static_cast<T>(singular_middles(c)[1]), T(1.1)}, c)};
    for (const Q& q : half_turns) {
      const euler_angles<T> a = to_euler(q, c), b = to_euler(-q, c);
      CHECK(a.angles == b.angles);
      CHECK(a.gimbal_lock == b.gimbal_lock);
    }
  }
}

TEMPLATE_TEST_CASE("the norm does not matter: non-unit q gives the angles of q/‖q‖", "[euler][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng g(107);
  const T huge = std::numeric_limits<T>::max() / 4, tiny = std::numeric_limits<T>::denorm_min() * 4096;
  long double worst = 0;
  for (const euler_convention c : all_euler_conventions) {
    INFO("convention " << to_string(c));
    for (int n = 0; n < 1000; ++n) {
      const Q u = g.unit_quaternion<T>();
      const euler_angles<T> eu = to_euler(u, c);
      // an exact power of two: bit-identical angles
      const euler_angles<T> e2 = to_euler(u * T(0.125), c);
      CHECK(e2.angles == eu.angles);
      // any scale, against the normalized form
      const T k = static_cast<T>(std::exp(g.uniform(-7, 7)));
      const Q q = u * k;
      const euler_angles<T> eq = to_euler(q, c), en = to_euler(normalized(q), c);
      CHECK(eq.gimbal_lock == en.gimbal_lock);
      long double d = 0;
      for (int j = 0; j < 3; ++j) d = std::max(d, angle_diff(eq.angles[j], en.angles[j]));
      // the angles are as well determined as the rotation: skip the ill-conditioned outer angles near gimbal lock
      if (gimbal_distance(c, en.angles[1]) > 0.1L) {
        worst = std::max(worst, d);
        if (d > eps<T>(16)) CHECK(d <= eps<T>(16));
      }
      const long double dr = sign_free_distance(normalized(q), from_euler(eq.angles, c));
      if (dr > eps<T>(8)) CHECK(dr <= eps<T>(8));
    }
    // components near overflow and in the subnormal range
    const Q u = normalized(Q::from_wxyz(T(0.5), T(-0.25), T(0.75), T(0.125)));
    const euler_angles<T> eu = to_euler(u, c);
    for (const Q& q : {Q::from_wxyz(huge, -huge / 2, huge * T(1.5), huge / 4),
                       Q::from_wxyz(tiny * 4, -tiny * 2, tiny * 6, tiny)}) {
      const result<euler_angles<T>> e = try_to_euler(q, c);
      REQUIRE(e.has_value());
      for (int j = 0; j < 3; ++j) CHECK(angle_diff(e->angles[j], eu.angles[j]) <= eps<T>(16));
    }
  }
  std::printf("accuracy euler non_unit_angles %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("non-finite and zero input: checked forms report, unchecked forms propagate or fall back",
                   "[euler][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (const euler_convention c : all_euler_conventions) {
    INFO("convention " << to_string(c));
    for (int k = 0; k < 3; ++k) {
      for (const T bad : {nan, inf, -inf}) {
        std::array<T, 3> a{T(0.1), T(0.2), T(0.3)};
        a[k] = bad;
        const result<Q> r = try_from_euler(a, c);
        REQUIRE_FALSE(r.has_value());
        CHECK(r.error().code == errc::non_finite);
        CHECK(std::string(r.error().message).find("`angles`") != std::string::npos);
        CHECK(try_from_euler(a, to_string(c)).error().code == errc::non_finite);
        CHECK_FALSE(is_finite(from_euler(a, c)));  // propagates
      }
    }
    for (int k = 0; k < 4; ++k) {
      for (const T bad : {nan, inf}) {
        std::array<T, 4> w{T(0.5), T(0.5), T(0.5), T(0.5)};
        w[k] = bad;
        const Q q = Q::from_wxyz(w);
        const result<euler_angles<T>> r = try_to_euler(q, c);
        REQUIRE_FALSE(r.has_value());
        CHECK(r.error().code == errc::non_finite);
        CHECK(try_to_euler(q, to_string(c)).error().code == errc::non_finite);
        const euler_angles<T> e = to_euler(q, c);  // propagates as NaN angles
        CHECK(std::isnan(e.angles[0]));
        CHECK(std::isnan(e.angles[1]));
        CHECK(std::isnan(e.angles[2]));
      }
    }
    const result<euler_angles<T>> z = try_to_euler(Q::zero(), c);
    REQUIRE_FALSE(z.has_value());
    CHECK(z.error().code == errc::zero_norm);
    CHECK(std::string(z.error().message).find("zero") != std::string::npos);
    // unchecked: the zero quaternion falls back to the identity's angles (finite, documented)
    const euler_angles<T> e0 = to_euler(Q::zero(), c), id = to_euler(Q::identity(), c);
    CHECK(e0.angles == id.angles);
    CHECK(e0.gimbal_lock == id.gimbal_lock);
  }
}

TEMPLATE_TEST_CASE("a convention outside the enums is reported by the try_ forms and read out of no table", "[euler][edge]", float,
                   double) {
  // Under UBSan (the sanitize build) the old table lookup euler_axis_table[12] was an out-of-bounds read.
  using T = TestType;
  using Q = quaternion<T>;
  const std::array<T, 3> angles{T(0.1), T(0.2), T(0.3)};
  const Q q = from_euler(angles, {euler_axes::zyx, euler_frame::intrinsic});
  for (const euler_convention bad : {euler_convention{static_cast<euler_axes>(12), euler_frame::extrinsic},
                                     euler_convention{static_cast<euler_axes>(-1), euler_frame::intrinsic},
                                     euler_convention{static_cast<euler_axes>(1000000), euler_frame::extrinsic},
                                     euler_convention{euler_axes::xyz, static_cast<euler_frame>(2)}}) {
    const result<Q> f = try_from_euler(angles, bad);
    REQUIRE_FALSE(f.has_value());
    CHECK(f.error().code == errc::invalid_argument);
    CHECK(std::string(f.error().message).rfind("from_euler: `conv`", 0) == 0);
    const result<euler_angles<T>> e = try_to_euler(q, bad);
    REQUIRE_FALSE(e.has_value());
    CHECK(e.error().code == errc::invalid_argument);
    CHECK(std::string(e.error().message).rfind("to_euler: `conv`", 0) == 0);
    // The unchecked forms' documented fallbacks.
    CHECK(from_euler(angles, bad) == Q::identity());
    const euler_angles<T> zero = to_euler(q, bad);
    CHECK((zero.angles == std::array<T, 3>{0, 0, 0} && !zero.gimbal_lock));
    CHECK(std::string(to_string(bad)) == "invalid");
  }
}
