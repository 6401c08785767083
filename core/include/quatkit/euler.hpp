// quatkit/euler.hpp — Euler angles: the 12 axis sequences, extrinsic and
// intrinsic (24 conventions), both ways, with the notation, semantics, output
// ranges and gimbal-lock choices of scipy.spatial.transform.Rotation
// (from_euler / as_euler).
//
// Notation (scipy's): a three-letter string, one letter per rotation.
//   lower case "xyz": EXTRINSIC — rotations about the fixed axes x, y, z,
//                     applied first to last: q = Rz(c) · Ry(b) · Rx(a);
//   upper case "XYZ": INTRINSIC — rotations about the moving (body) axes:
//                     q = Rx(a) · Ry(b) · Rz(c).
// Angle n is always the angle about axis letter n.  Radians, right-hand rule,
// active rotations, Hamilton product (a * b applies b first), as everywhere
// in quatkit.  Intrinsic "XYZ" (a, b, c) is the same rotation as extrinsic
// "zyx" (c, b, a).
//
// Tait–Bryan sequences use three different axes (xyz xzy yxz yzx zxy zyx);
// proper Euler sequences repeat the first axis last (xyx xzx yxy yzy zxz zyz).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>
#include <type_traits>

#include "algebra.hpp"
#include "quaternion.hpp"
#include "result.hpp"

namespace quatkit {

/// The 12 axis sequences, named by their axes in the order the angles are
/// given.  Tait–Bryan first, then proper Euler.
enum class euler_axes { xyz, xzy, yxz, yzx, zxy, zyx, xyx, xzx, yxy, yzy, zxz, zyz };

/// Extrinsic: about the fixed axes (scipy's lower case).  Intrinsic: about
/// the moving axes (scipy's upper case).
enum class euler_frame { extrinsic, intrinsic };

/// One of the 24 conventions: an axis sequence and a frame.
struct euler_convention {
  euler_axes axes = euler_axes::xyz;
  euler_frame frame = euler_frame::extrinsic;

  /// The convention named in scipy's notation ("xyz" extrinsic, "ZYX"
  /// intrinsic, ...), unchecked and constexpr: in a constant expression,
  /// e.g. `constexpr auto zyx = euler_convention::parse("ZYX");`, a malformed
  /// string does not compile (the error names
  /// `euler_convention_string_is_invalid`).  At run time a malformed string
  /// gives the default convention, extrinsic "xyz" (precondition: `seq` is
  /// valid); use `try_parse_euler_convention` for strings from users.
  /// @code
  /// constexpr euler_convention zyx = euler_convention::parse("ZYX");
  /// std::cout << to_string(zyx) << ' ' << (zyx.frame == euler_frame::intrinsic) << '\n';
  /// // → ZYX 1
  /// @endcode
  static constexpr euler_convention parse(std::string_view seq) noexcept;

  friend constexpr bool operator==(const euler_convention& a, const euler_convention& b) noexcept {
    return a.axes == b.axes && a.frame == b.frame;
  }
  friend constexpr bool operator!=(const euler_convention& a, const euler_convention& b) noexcept { return !(a == b); }
};

/// True for the proper Euler sequences (first axis = third axis), whose
/// middle angle lies in [0, π]; false for Tait–Bryan ([−π/2, π/2]).
/// @code
/// std::cout << is_proper_euler(euler_axes::zxz) << ' ' << is_proper_euler(euler_axes::zyx) << '\n';
/// // → 1 0
/// @endcode
constexpr bool is_proper_euler(euler_axes axes) noexcept {
  return static_cast<int>(axes) >= static_cast<int>(euler_axes::xyx);
}

/// All 24 conventions: the 12 extrinsic ones in `euler_axes` order, then the 12 intrinsic ones.
constexpr std::array<euler_convention, 24> all_euler_conventions = {{
    {euler_axes::xyz, euler_frame::extrinsic}, {euler_axes::xzy, euler_frame::extrinsic},
    {euler_axes::yxz, euler_frame::extrinsic}, {euler_axes::yzx, euler_frame::extrinsic},
    {euler_axes::zxy, euler_frame::extrinsic}, {euler_axes::zyx, euler_frame::extrinsic},
    {euler_axes::xyx, euler_frame::extrinsic}, {euler_axes::xzx, euler_frame::extrinsic},
    {euler_axes::yxy, euler_frame::extrinsic}, {euler_axes::yzy, euler_frame::extrinsic},
    {euler_axes::zxz, euler_frame::extrinsic}, {euler_axes::zyz, euler_frame::extrinsic},
    {euler_axes::xyz, euler_frame::intrinsic}, {euler_axes::xzy, euler_frame::intrinsic},
    {euler_axes::yxz, euler_frame::intrinsic}, {euler_axes::yzx, euler_frame::intrinsic},
    {euler_axes::zxy, euler_frame::intrinsic}, {euler_axes::zyx, euler_frame::intrinsic},
    {euler_axes::xyx, euler_frame::intrinsic}, {euler_axes::xzx, euler_frame::intrinsic},
    {euler_axes::yxy, euler_frame::intrinsic}, {euler_axes::yzy, euler_frame::intrinsic},
    {euler_axes::zxz, euler_frame::intrinsic}, {euler_axes::zyz, euler_frame::intrinsic},
}};

/// Three angles in radians (angle n about axis letter n of the convention)
/// and whether the rotation is at gimbal lock.
///
/// Ranges (scipy's): angles[0] and angles[2] in [−π, π]; angles[1] in
/// [−π/2, π/2] for Tait–Bryan sequences, [0, π] for proper Euler sequences.
/// `gimbal_lock` is true when the middle angle is within
/// `euler_gimbal_tolerance<T>()` of its singular value (±π/2 for Tait–Bryan,
/// 0 or π for proper Euler); there only the sum or difference of the first
/// and third angles is determined, and, as scipy does, the THIRD angle
/// (angles[2], in both frames) is set to zero.
template <class T>
struct euler_angles {
  std::array<T, 3> angles{};
  bool gimbal_lock = false;
};

/// How close (radians) the middle angle must be to its singular value for
/// `to_euler` to report gimbal lock: max(1e-7, 16 ε).  For double this is
/// scipy's 1e-7 exactly; for float it is 16 ε ≈ 1.9e-6, because the middle
/// angle of a float quaternion built at gimbal lock is already off by up to
/// ~1.3 ε (π/2 itself is not a float), and scipy's 1e-7 would miss it.
/// @code
/// std::cout << euler_gimbal_tolerance<double>() << ' ' << euler_gimbal_tolerance<float>() << '\n';
/// // → 1e-07 1.90735e-06
/// @endcode
template <class T> constexpr T euler_gimbal_tolerance() noexcept {
  return T(1e-7) > T(16) * std::numeric_limits<T>::epsilon() ? T(1e-7) : T(16) * std::numeric_limits<T>::epsilon();
}

namespace detail {

// Axis indices (0 = x, 1 = y, 2 = z) of each sequence, in `euler_axes` order.
inline constexpr int euler_axis_table[12][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0},
                                                {0, 1, 0}, {0, 2, 0}, {1, 0, 1}, {1, 2, 1}, {2, 0, 2}, {2, 1, 2}};
inline constexpr const char* euler_names[2][12] = {
    {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz"},
    {"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ"}};

// The messages of the string parser, one set for each public entry point
// that parses, so the message names the function the caller called.
struct euler_parse_messages {
  const char* length;
  const char* letter;
  const char* mixed;
  const char* repeat;
};
inline constexpr euler_parse_messages euler_messages[3] = {
    {"parse_euler_convention: `seq` must be exactly 3 letters, like \"xyz\" (extrinsic) or \"ZXZ\" (intrinsic)",
     "parse_euler_convention: `seq` may contain only x, y, z (extrinsic) or X, Y, Z (intrinsic)",
     "parse_euler_convention: `seq` mixes lower case (extrinsic) and upper case (intrinsic) axes",
     "parse_euler_convention: `seq` names the same axis twice in a row"},
    {"from_euler: `seq` must be exactly 3 letters, like \"xyz\" (extrinsic) or \"ZXZ\" (intrinsic)",
     "from_euler: `seq` may contain only x, y, z (extrinsic) or X, Y, Z (intrinsic)",
     "from_euler: `seq` mixes lower case (extrinsic) and upper case (intrinsic) axes",
     "from_euler: `seq` names the same axis twice in a row"},
    {"to_euler: `seq` must be exactly 3 letters, like \"xyz\" (extrinsic) or \"ZXZ\" (intrinsic)",
     "to_euler: `seq` may contain only x, y, z (extrinsic) or X, Y, Z (intrinsic)",
     "to_euler: `seq` mixes lower case (extrinsic) and upper case (intrinsic) axes",
     "to_euler: `seq` names the same axis twice in a row"}};

constexpr result<euler_convention> parse_euler(std::string_view seq, int caller) noexcept {
  const euler_parse_messages& m = euler_messages[caller];
  if (seq.size() != 3) return error{errc::invalid_argument, m.length, seq.size() < 3 ? seq.size() : std::size_t(3)};
  int index[3] = {0, 0, 0};
  bool upper[3] = {false, false, false};
  for (std::size_t n = 0; n < 3; ++n) {
    const char ch = seq[n];
    if (ch >= 'x' && ch <= 'z') {
      index[n] = ch - 'x';
    } else if (ch >= 'X' && ch <= 'Z') {
      index[n] = ch - 'X';
      upper[n] = true;
    } else {
      return error{errc::invalid_argument, m.letter, n};
    }
  }
  for (std::size_t n = 1; n < 3; ++n)
    if (upper[n] != upper[0]) return error{errc::invalid_argument, m.mixed, n};
  for (std::size_t n = 1; n < 3; ++n)
    if (index[n] == index[n - 1]) return error{errc::invalid_argument, m.repeat, n};
  const euler_frame frame = upper[0] ? euler_frame::intrinsic : euler_frame::extrinsic;
  for (int s = 0; s < 12; ++s)
    if (euler_axis_table[s][0] == index[0] && euler_axis_table[s][1] == index[1] && euler_axis_table[s][2] == index[2])
      return euler_convention{static_cast<euler_axes>(s), frame};
  return error{errc::invalid_argument, m.letter, 0};  // unreachable: every valid triple is in the table
}

// Not constexpr on purpose: reached only for a malformed string, it turns a
// constant-evaluated euler_convention::parse into a compile error that names it.
inline void euler_convention_string_is_invalid() noexcept {}
// True for the 24 conventions the enums name: a value cast from an integer
// outside them (euler_axes(12), euler_frame(2)) would index past the tables.
constexpr bool euler_convention_valid(euler_convention c) noexcept {
  return static_cast<unsigned>(c.axes) < 12u && (c.frame == euler_frame::extrinsic || c.frame == euler_frame::intrinsic);
}
inline constexpr const char* euler_invalid_messages[2] = {
    "from_euler: `conv` is not one of the 24 conventions (an euler_axes or euler_frame value outside the enum)",
    "to_euler: `conv` is not one of the 24 conventions (an euler_axes or euler_frame value outside the enum)"};

template <class T> constexpr T euler_pi() noexcept { return T(3.14159265358979323846264338327950288L); }

// The rotation by `angle` about basis axis `axis` (0, 1, 2): [cos(θ/2), sin(θ/2) e_axis].
template <class T> quaternion<T> elementary_rotation(int axis, T angle) noexcept {
  const T h = angle / T(2);
  quaternion<T> q{std::cos(h), 0, 0, 0};
  const T s = std::sin(h);
  if (axis == 0) q.x = s;
  else if (axis == 1) q.y = s;
  else q.z = s;
  return q;
}

// Bring x into [−π, π] with one shift of 2π (enough: every input is in [−2π, 2π]).
template <class T> T euler_wrap(T x) noexcept {
  const T pi = euler_pi<T>();
  if (x < -pi) return x + T(2) * pi;
  if (x > pi) return x - T(2) * pi;
  return x;
}

}  // namespace detail

/// Parses scipy's notation: "xyz" (extrinsic) ... "ZYZ" (intrinsic), exactly
/// three letters, all lower or all upper case, no axis twice in a row.
/// Errors (errc::invalid_argument, `position` = offending character): wrong
/// length, a letter other than x/y/z, mixed case, a repeated adjacent axis.
/// @code
/// const auto r = try_parse_euler_convention("XYY");
/// std::cout << r.has_value() << ' ' << r.error().message << '\n';
/// // → 0 parse_euler_convention: `seq` names the same axis twice in a row
/// @endcode
constexpr result<euler_convention> try_parse_euler_convention(std::string_view seq) noexcept {
  return detail::parse_euler(seq, 0);
}

constexpr euler_convention euler_convention::parse(std::string_view seq) noexcept {
  const result<euler_convention> c = detail::parse_euler(seq, 0);
  if (!c) detail::euler_convention_string_is_invalid();
  return c.value_or(euler_convention{});
}

/// scipy's notation for a convention: "xyz" for extrinsic, "XYZ" for intrinsic.
/// Inverse of `try_parse_euler_convention`.  A value outside the enums gives "invalid".
constexpr const char* to_string(euler_convention c) noexcept {
  if (!detail::euler_convention_valid(c)) return "invalid";
  return detail::euler_names[c.frame == euler_frame::intrinsic ? 1 : 0][static_cast<int>(c.axes)];
}

/// The rotation given by Euler angles (radians; angle n about axis letter n).
/// Extrinsic "ijk": q = R_k(angles[2]) · R_j(angles[1]) · R_i(angles[0]);
/// intrinsic "IJK": q = R_i(angles[0]) · R_j(angles[1]) · R_k(angles[2]),
/// with R_a(θ) = [cos(θ/2), sin(θ/2) e_a].  Same product, in the same order,
/// as scipy's from_euler, so the same quaternion (including its sign; it is
/// not canonicalized).  Any angles (no range restriction).  Returns a unit
/// quaternion to within a few ε.  NaN/inf angles propagate (see `try_from_euler`).
///
/// The angles: a `std::array<T, 3>`, or a braced list — `{0.1f, 0.2f, 0.3f}`
/// gives a quatf, `{0.1, 0.2, 0.3}` a quatd, a list of mixed types (`{0, 0, 1.5}`)
/// a quatd; `from_euler<float>({...}, ...)` chooses.
/// Fallback: a `conv` outside the 24 conventions (an enum value cast from an
/// integer out of range) gives the identity, reading no table out of bounds.
/// @code
/// // three.js new Euler(0.1, 0.2, 0.3, 'ZYX'): intrinsic z, then y, then x; angles in the sequence's order
/// const quatd q = from_euler(std::array<double, 3>{0.3, 0.2, 0.1}, "ZYX");
/// std::cout << format(q, notation::array_wxyz, 6) << '\n';
/// // → [0.983347, 0.0342708, 0.106021, 0.143572]
/// @endcode
template <class T = double> quaternion<T> from_euler(const std::array<T, 3>& angles, euler_convention conv) noexcept {
  if (!detail::euler_convention_valid(conv)) return quaternion<T>::identity();
  const int* axis = detail::euler_axis_table[static_cast<int>(conv.axes)];
  quaternion<T> q = detail::elementary_rotation(axis[0], angles[0]);
  for (std::size_t n = 1; n < 3; ++n) {
    const quaternion<T> e = detail::elementary_rotation(axis[n], angles[n]);
    q = conv.frame == euler_frame::intrinsic ? q * e : e * q;
  }
  return q;
}

/// `from_euler`, checked: errc::non_finite when an angle is NaN or infinite,
/// errc::invalid_argument for a `conv` outside the 24 conventions.
/// @code
/// std::cout << try_from_euler(std::array<double, 3>{0.3, 0.2, 0.1}, "ZYZX").error().message << '\n';
/// // → from_euler: `seq` must be exactly 3 letters, like "xyz" (extrinsic) or "ZXZ" (intrinsic)
/// @endcode
template <class T = double>
result<quaternion<T>> try_from_euler(const std::array<T, 3>& angles, euler_convention conv) noexcept {
  if (!detail::euler_convention_valid(conv)) return error{errc::invalid_argument, detail::euler_invalid_messages[0]};
  if (!std::isfinite(angles[0]) || !std::isfinite(angles[1]) || !std::isfinite(angles[2]))
    return error{errc::non_finite, "from_euler: `angles` has a NaN or infinite component"};
  return from_euler(angles, conv);
}

/// `from_euler` with the convention in scipy's notation ("xyz", "ZXZ", ...):
/// errc::invalid_argument for a malformed `seq`, errc::non_finite for NaN/inf angles.
template <class T = double>
result<quaternion<T>> try_from_euler(const std::array<T, 3>& angles, std::string_view seq) noexcept {
  const result<euler_convention> conv = detail::parse_euler(seq, 1);
  if (!conv) return conv.error();
  return try_from_euler(angles, *conv);
}

/// `from_euler` with the convention in scipy's notation, unchecked.
/// Precondition: `seq` is a valid convention.  Fallback: a malformed `seq`
/// gives the identity (as a zero axis does in `from_axis_angle`); use
/// `try_from_euler` to detect it, or a `constexpr euler_convention::parse`
/// to reject it at compile time.
template <class T = double> quaternion<T> from_euler(const std::array<T, 3>& angles, std::string_view seq) noexcept {
  const result<euler_convention> conv = detail::parse_euler(seq, 1);
  return conv ? from_euler(angles, *conv) : quaternion<T>::identity();
}

// Braced angle lists whose elements share one floating-point type deduce it:
// `from_euler({0.1f, 0.2f, 0.3f}, "XYZ")` is a quatf.
template <class T, std::enable_if_t<std::is_floating_point<T>::value, int> = 0>
quaternion<T> from_euler(const T (&angles)[3], euler_convention conv) noexcept {
  return from_euler(std::array<T, 3>{angles[0], angles[1], angles[2]}, conv);
}
template <class T, std::enable_if_t<std::is_floating_point<T>::value, int> = 0>
quaternion<T> from_euler(const T (&angles)[3], std::string_view seq) noexcept {
  return from_euler(std::array<T, 3>{angles[0], angles[1], angles[2]}, seq);
}
template <class T, std::enable_if_t<std::is_floating_point<T>::value, int> = 0>
result<quaternion<T>> try_from_euler(const T (&angles)[3], euler_convention conv) noexcept {
  return try_from_euler(std::array<T, 3>{angles[0], angles[1], angles[2]}, conv);
}
template <class T, std::enable_if_t<std::is_floating_point<T>::value, int> = 0>
result<quaternion<T>> try_from_euler(const T (&angles)[3], std::string_view seq) noexcept {
  return try_from_euler(std::array<T, 3>{angles[0], angles[1], angles[2]}, seq);
}

/// The Euler angles of the rotation q in the given convention, with scipy's
/// ranges and gimbal-lock choices (see `euler_angles`).
///
/// Algorithm: Bernardes & Viollet, "Quaternion to Euler angles conversion: a
/// direct, general and computationally efficient method", PLoS ONE 17(11):
/// e0276302 (2022) — the method of scipy's as_euler since 1.11.  The
/// quaternion's components are permuted (for Tait–Bryan sequences, also
/// turned by π/2 about the middle axis) so that the sequence becomes a proper
/// Euler one; then the middle angle is 2·atan2(‖(c, d)‖, ‖(a, b)‖) and the
/// half sum and half difference of the outer angles are atan2(b, a) and
/// atan2(d, c).  Intrinsic sequences are computed as the reversed extrinsic one.
/// Only atan2 and hypot: no acos/asin, no clamping, no matrix.
///
/// Any non-zero q: the formulas are homogeneous, so the norm does not matter
/// (q is rescaled by an exact power of two when its components are huge or
/// tiny).  q and −q give bit-identical angles (q is first brought to the
/// canonical sign, w ≥ 0).  Precondition: q ≠ 0; fallback: the zero
/// quaternion gives the angles of the identity.  NaN/inf components give NaN
/// angles (see `try_to_euler`).  Fallback: a `conv` outside the 24
/// conventions gives the angles {0, 0, 0} (no table is read out of bounds).
///
/// Accuracy: away from gimbal lock, angles to a few ε; near it the first and
/// third angles are individually ill-conditioned (error ~ ε / distance to the
/// singular middle angle) but `from_euler` of the result reproduces q to a
/// few ε.  When `gimbal_lock` is set the third angle is forced to zero, so
/// the reproduction error is bounded by the distance δ ≤
/// `euler_gimbal_tolerance<T>()` of the middle angle from its singular value
/// (exact, to rounding, when the middle angle is exactly singular).
/// @code
/// const quatd q = from_euler(std::array<double, 3>{0.3, 0.2, 0.1}, "ZYX");
/// const euler_angles<double> e = to_euler(q, "ZYX");
/// std::cout << e.angles[0] << ' ' << e.angles[1] << ' ' << e.angles[2] << ' ' << e.gimbal_lock << '\n';
/// // → 0.3 0.2 0.1 0
/// @endcode
template <class T> euler_angles<T> to_euler(const quaternion<T>& q_in, euler_convention conv) noexcept {
  if (!detail::euler_convention_valid(conv)) return {};
  if (!is_finite(q_in)) {
    const T nan = std::numeric_limits<T>::quiet_NaN();
    return {{nan, nan, nan}, false};
  }
  quaternion<T> q = q_in;
  const T m = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)), std::fmax(std::fabs(q.y), std::fabs(q.z)));
  if (m == 0) {
    q = quaternion<T>::identity();
  } else if (!(m >= T(0x1p-60) && m <= T(0x1p60))) {
    // Scale by 2^−e, exactly, per component (no intermediate overflow for subnormal m).
    const int e = std::ilogb(m);
    q = {std::ldexp(q.w, -e), std::ldexp(q.x, -e), std::ldexp(q.y, -e), std::ldexp(q.z, -e)};
  }
  q = canonical(q);  // q and −q: the same rotation, the same angles, bit for bit

  const bool extrinsic = conv.frame == euler_frame::extrinsic;
  const int* seq = detail::euler_axis_table[static_cast<int>(conv.axes)];
  // Intrinsic "IJK" (α, β, γ) is extrinsic "kji" (γ, β, α): compute that one.
  const int i = extrinsic ? seq[0] : seq[2];
  const int j = seq[1];
  int k = extrinsic ? seq[2] : seq[0];
  const bool symmetric = i == k;
  if (symmetric) k = 3 - i - j;              // the axis not in the sequence
  const int sign = (i - j) * (j - k) * (k - i) / 2;  // +1 for an even permutation (i, j, k), −1 for odd
  const T s = T(sign);
  const T v[3] = {q.x, q.y, q.z};

  // Step 1 of the paper: permuted components.  For Tait–Bryan sequences the
  // extra π/2 turn about axis j is folded in (times √2, which cancels in atan2).
  T a, b, c, d;
  if (symmetric) {
    a = q.w;
    b = v[i];
    c = v[j];
    d = s * v[k];
  } else {
    a = q.w - v[j];
    b = v[i] + s * v[k];
    c = v[j] + q.w;
    d = s * v[k] - v[i];
  }

  // Step 2: the middle angle, in [0, π] before the Tait–Bryan shift.
  const T pi = detail::euler_pi<T>();
  T middle = T(2) * std::atan2(std::hypot(c, d), std::hypot(a, b));
  const T tol = euler_gimbal_tolerance<T>();
  const int singular = middle <= tol ? 1 : (std::fabs(middle - pi) <= tol ? 2 : 0);

  // Step 3: outer angles of the extrinsic sequence (i, j, k), from their half
  // sum and half difference.
  const T half_sum = std::atan2(b, a);
  const T half_diff = std::atan2(d, c);
  T first, third;
  if (singular == 0) {
    first = half_sum - half_diff;
    third = half_sum + half_diff;
  } else if (extrinsic) {
    // Gimbal lock: scipy sets the user's third angle to zero ...
    first = singular == 1 ? T(2) * half_sum : T(-2) * half_diff;
    third = 0;
  } else {
    // ... which, the sequence being reversed, is the computed first angle here.
    first = 0;
    third = singular == 1 ? T(2) * half_sum : T(2) * half_diff;
  }
  if (!symmetric) {
    if (third != 0) third *= s;  // (skipping zero keeps the zeroed angle +0, not −0)
    middle -= pi / T(2);
  }

  euler_angles<T> out;
  out.angles = extrinsic ? std::array<T, 3>{first, middle, third} : std::array<T, 3>{third, middle, first};
  for (T& x : out.angles) x = detail::euler_wrap(x);
  out.gimbal_lock = singular != 0;
  return out;
}

/// `to_euler`, checked: errc::non_finite for a NaN/inf component,
/// errc::zero_norm for the zero quaternion (any other q: the norm does not matter),
/// errc::invalid_argument for a `conv` outside the 24 conventions.
/// @code
/// // at gimbal lock the third angle is 0, as in scipy
/// const quatd q = from_euler(std::array<double, 3>{0.5, radians_from_degrees(90.0), 0.2}, "ZYX");
/// const auto e = try_to_euler(q, "ZYX").value();
/// std::cout << e.angles[0] << ' ' << e.angles[1] << ' ' << e.angles[2] << ' ' << e.gimbal_lock << '\n';
/// // → 0.3 1.5708 0 1
/// @endcode
template <class T>
result<euler_angles<T>> try_to_euler(const quaternion<T>& q, euler_convention conv) noexcept {
  if (!detail::euler_convention_valid(conv)) return error{errc::invalid_argument, detail::euler_invalid_messages[1]};
  if (!is_finite(q)) return error{errc::non_finite, "to_euler: q has a NaN or infinite component"};
  if (q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0)
    return error{errc::zero_norm, "to_euler: q is the zero quaternion, which is not a rotation"};
  return to_euler(q, conv);
}

/// `to_euler` with the convention in scipy's notation ("xyz", "ZXZ", ...):
/// errc::invalid_argument for a malformed `seq`, then as `try_to_euler` above.
template <class T> result<euler_angles<T>> try_to_euler(const quaternion<T>& q, std::string_view seq) noexcept {
  const result<euler_convention> conv = detail::parse_euler(seq, 2);
  if (!conv) return conv.error();
  return try_to_euler(q, *conv);
}

/// `to_euler` with the convention in scipy's notation, unchecked.
/// Precondition: `seq` is a valid convention.  Fallback: a malformed `seq`
/// gives the angles {0, 0, 0} without gimbal lock (those of the identity);
/// use `try_to_euler` to detect it.
template <class T> euler_angles<T> to_euler(const quaternion<T>& q, std::string_view seq) noexcept {
  const result<euler_convention> conv = detail::parse_euler(seq, 2);
  return conv ? to_euler(q, *conv) : euler_angles<T>{};
}

}  // namespace quatkit
