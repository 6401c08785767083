// quatkit/pose.hpp — a rigid motion as a unit quaternion and a translation.
//
// A pose p = (q, t) maps a point x to R x + t, where R x = q x q⁻¹ is the
// active rotation of rotate.hpp: rotate first, then translate (scipy's
// RigidTransform.from_components(t, r), Eigen's Isometry3 = Translation ·
// Rotation, three.js's Object3D with unit scale).  Composition follows the
// quaternions' order: a * b applies b first, then a,
//
//     (a * b)(x) = a(b(x)),   a * b = (q_a q_b,  R_a t_b + t_a),
//
// so the pose of a child in world space is parent * child.  Directions
// (tangents, normals of a rigid motion) are only rotated: R d.
//
// Text: "{q: [s, (x, y, z)], t: (tx, ty, tz)}" — the rotation in the sheet's
// notation (text.hpp; "[w, x, y, z]" is also read), the translation as a
// parenthesized triple, every number the shortest decimal that reads back
// bit for bit.
#pragma once

#include <cmath>
#include <string>
#include <string_view>

#include "algebra.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "rotate.hpp"
#include "text.hpp"
#include "vec3.hpp"

namespace quatkit {

/// A rigid motion x ↦ R(rotation) x + translation.  `rotation` is meant to be
/// a unit quaternion (the functions below assume it; `try_make_pose`
/// normalizes and checks).  Default: the identity.
template <class T>
struct pose {
  static_assert(std::is_floating_point<T>::value, "quatkit::pose<T> needs a floating-point T");
  using value_type = T;
  quaternion<T> rotation{};
  vec3<T> translation{};

  /// The motion that does nothing: (1, 0).
  /// @code
  /// const vec3d x = transform_point(posed::identity(), vec3d{1, 2, 3});
  /// std::cout << x.x << ' ' << x.y << ' ' << x.z << '\n';
  /// // → 1 2 3
  /// @endcode
  static constexpr pose identity() noexcept { return {}; }
  /// Rotate by the unit quaternion q, then translate by t.
  /// @code
  /// // rotate a quarter turn about z, then move by (10, 0, 0)
  /// const posed p = posed::from_rotation_translation(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{10, 0, 0});
  /// const vec3d x = transform_point(p, vec3d{1, 0, 0});
  /// std::cout << x.x << ' ' << x.y << ' ' << x.z << '\n';
  /// // → 10 1 0
  /// @endcode
  static constexpr pose from_rotation_translation(const quaternion<T>& q, const vec3<T>& t) noexcept { return {q, t}; }
  /// A pure rotation about the origin.
  /// @code
  /// const posed p = posed::from_rotation(from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(180.0)));
  /// const vec3d x = transform_point(p, vec3d{1, 0, 0});
  /// std::cout << std::round(x.x) << ' ' << std::round(x.y) << ' ' << x.z << '\n';
  /// // → -1 0 0
  /// @endcode
  static constexpr pose from_rotation(const quaternion<T>& q) noexcept { return {q, {}}; }
  /// A pure translation.
  /// @code
  /// std::cout << format(posed::from_translation(vec3d{1, 2, 3})) << '\n';
  /// // → {q: [1, (0, 0, 0)], t: (1, 2, 3)}
  /// @endcode
  static constexpr pose from_translation(const vec3<T>& t) noexcept { return {quaternion<T>::identity(), t}; }

  /// Exact, component-wise equality (q and −q differ here; see `approx_equal`).
  friend constexpr bool operator==(const pose& a, const pose& b) noexcept {
    return a.rotation == b.rotation && a.translation == b.translation;
  }
  friend constexpr bool operator!=(const pose& a, const pose& b) noexcept { return !(a == b); }
};

using posef = pose<float>;
using posed = pose<double>;
static_assert(std::is_trivially_copyable<posed>::value, "pose must be trivially copyable");
static_assert(sizeof(posef) == 7 * sizeof(float), "pose must be seven packed scalars (w, x, y, z, tx, ty, tz)");

/// True when every component is finite.
template <class T> bool is_finite(const pose<T>& p) noexcept { return is_finite(p.rotation) && is_finite(p.translation); }

/// The pose (q/‖q‖, t), checked: errc::non_finite for a NaN or infinite
/// component, errc::zero_norm for a zero q (no rotation).
/// @code
/// std::cout << to_string(try_make_pose(quatd::zero(), vec3d{1, 2, 3}).error().code) << '\n';
/// std::cout << format(try_make_pose(quatd{2, 0, 0, 0}, vec3d{1, 2, 3}).value()) << '\n';
/// // → zero_norm
/// // → {q: [1, (0, 0, 0)], t: (1, 2, 3)}
/// @endcode
template <class T> result<pose<T>> try_make_pose(const quaternion<T>& q, const vec3<T>& t) noexcept {
  if (!is_finite(q) || !is_finite(t)) return error{errc::non_finite, "make_pose: `rotation` or `translation` has a NaN or infinite component"};
  const result<quaternion<T>> u = try_normalized(q);
  if (!u) return error{errc::zero_norm, "make_pose: `rotation` is the zero quaternion"};
  return pose<T>{*u, t};
}

/// The image of the point x: R x + t.  Assumes a unit rotation.
/// @code
/// const posed p{from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{10, 0, 0}};
/// const vec3d x = transform_point(p, vec3d{1, 0, 0});
/// std::cout << x.x << ' ' << x.y << ' ' << x.z << '\n';
/// // → 10 1 0
/// @endcode
template <class T> constexpr vec3<T> transform_point(const pose<T>& p, const vec3<T>& x) noexcept {
  return rotate(p.rotation, x) + p.translation;
}
/// The image of the direction d (a difference of points): R d, no translation.
/// @code
/// // a direction turns but does not move
/// const posed p{from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0)), vec3d{10, 0, 0}};
/// const vec3d d = transform_direction(p, vec3d{1, 0, 0});
/// std::cout << std::round(d.x) << ' ' << d.y << ' ' << d.z << '\n';
/// // → 0 1 0
/// @endcode
template <class T> constexpr vec3<T> transform_direction(const pose<T>& p, const vec3<T>& d) noexcept {
  return rotate(p.rotation, d);
}

/// a * b: the pose that applies b first, then a — (q_a q_b, R_a t_b + t_a).
/// Associative, not commutative; matches the quaternions' a * b.
template <class T> constexpr pose<T> operator*(const pose<T>& a, const pose<T>& b) noexcept {
  return {a.rotation * b.rotation, rotate(a.rotation, b.translation) + a.translation};
}
/// Named composition: compose(second, first) = second * first.
template <class T> constexpr pose<T> compose(const pose<T>& second, const pose<T>& first) noexcept { return second * first; }

/// The inverse motion (q*, −R* t), so p * inverse(p) = inverse(p) * p = identity
/// (to rounding).  Assumes a unit rotation (the conjugate is its inverse).
template <class T> constexpr pose<T> inverse(const pose<T>& p) noexcept {
  const quaternion<T> qi = conjugate(p.rotation);
  return {qi, -rotate(qi, p.translation)};
}

/// The pose with its rotation renormalized (q/‖q‖; a zero q becomes the
/// identity, `normalized`'s fallback).  For poses that went through long
/// chains of products.
template <class T> pose<T> normalized(const pose<T>& p) noexcept { return {normalized(p.rotation), p.translation}; }

/// The same rigid motion within tol: the rotations agree up to sign (q ≡ −q,
/// `same_rotation`) and every translation component differs by at most tol.
template <class T> bool approx_equal(const pose<T>& a, const pose<T>& b, T tol) noexcept {
  return same_rotation(a.rotation, b.rotation, tol) && std::fabs(a.translation.x - b.translation.x) <= tol &&
         std::fabs(a.translation.y - b.translation.y) <= tol && std::fabs(a.translation.z - b.translation.z) <= tol;
}

/// "{q: [s, (x, y, z)], t: (tx, ty, tz)}", each number the shortest decimal
/// that reads back bit for bit (as `format(quaternion)`).  Locale-independent.
template <class T> std::string format(const pose<T>& p) {
  char buf[detail::number_buffer];
  std::string s = "{q: ";
  s += format(p.rotation, notation::sheet);
  s += ", t: (";
  const T t[3] = {p.translation.x, p.translation.y, p.translation.z};
  for (int k = 0; k < 3; ++k) {
    if (k > 0) s += ", ";
    s.append(buf, detail::write_shortest(buf, t[k]));
  }
  s += ")}";
  return s;
}

namespace detail {

/// Reads the pose notation: the braces and keys are scanned here, the two
/// bracketed parts handed to the quaternion parser (the translation as the
/// quaternion "[0, tx, ty, tz]"), so numbers follow exactly its rules.
template <class T> class pose_parser {
 public:
  explicit pose_parser(std::string_view text) noexcept : text_(text) {}

  result<pose<T>> run() {
    if (!literal('{') || !literal('q') || !literal(':')) return fail("parse_pose: expected '{q:' at the start");
    skip_space();
    const std::size_t q_begin = i_;
    if (i_ >= text_.size() || text_[i_] != '[') return fail("parse_pose: expected '[' to open the rotation");
    const std::size_t q_end = text_.find(']', i_);
    if (q_end == std::string_view::npos) return fail("parse_pose: expected ']' to close the rotation");
    const result<quaternion<T>> q = try_parse_quaternion<T>(text_.substr(q_begin, q_end + 1 - q_begin));
    if (!q) return error{errc::parse_error, q.error().message, q_begin + q.error().position};
    i_ = q_end + 1;
    if (!literal(',') || !literal('t') || !literal(':') || !literal('(')) return fail("parse_pose: expected ', t: (' after the rotation");
    const std::size_t t_begin = i_;
    const std::size_t t_end = text_.find(')', i_);
    if (t_end == std::string_view::npos) return fail("parse_pose: expected ')' to close the translation");
    const std::string_view inner = text_.substr(t_begin, t_end - t_begin);
    if (inner.find_first_of("[]()") != std::string_view::npos) return fail("parse_pose: the translation must be three numbers");
    std::string as_quaternion = "[0,";
    as_quaternion.append(inner.data(), inner.size());
    as_quaternion += ']';
    const result<quaternion<T>> t = try_parse_quaternion<T>(as_quaternion);
    if (!t) {
      const std::size_t at = t.error().position >= 3 ? t.error().position - 3 : 0;
      return error{errc::parse_error, "parse_pose: the translation must be three numbers separated by ','", t_begin + at};
    }
    i_ = t_end + 1;
    if (!literal('}')) return fail("parse_pose: expected '}' after the translation");
    skip_space();
    if (i_ != text_.size()) return fail("parse_pose: expected end of text after the pose");
    return pose<T>{*q, {t->x, t->y, t->z}};
  }

 private:
  std::string_view text_;
  std::size_t i_ = 0;

  void skip_space() noexcept {
    while (i_ < text_.size() && is_space(text_[i_])) ++i_;
  }
  bool literal(char c) noexcept {
    skip_space();
    if (i_ < text_.size() && text_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  error fail(const char* message) const noexcept { return error{errc::parse_error, message, i_}; }
};

}  // namespace detail

/// Reads "{q: <quaternion>, t: (tx, ty, tz)}": the quaternion in the sheet's
/// "[s, (x, y, z)]" or the array "[w, x, y, z]" notation, numbers as
/// `try_parse_quaternion` reads them, whitespace between tokens.  The
/// rotation is returned as written (not normalized: format/parse round-trips
/// bit for bit).  Errors: errc::parse_error with the byte offset in `text`.
/// @code
/// const auto p = try_parse_pose<double>("{q: [1, (0, 0, 0)], t: (1, 2, 3)}");
/// std::cout << p.value().translation.z << '\n';
/// std::cout << try_parse_pose<double>("{q: [1, (0, 0, 0)]}").error().message << '\n';
/// // → 3
/// // → parse_pose: expected ', t: (' after the rotation
/// @endcode
template <class T> result<pose<T>> try_parse_pose(std::string_view text) { return detail::pose_parser<T>(text).run(); }

/// Unchecked form of try_parse_pose.  Fallback: malformed text gives the identity.
/// @code
/// std::cout << format(parse_pose<double>("{q: [0, (0, 0, 1)], t: (4, 5, 6)}")) << '\n';
/// // → {q: [0, (0, 0, 1)], t: (4, 5, 6)}
/// @endcode
template <class T> pose<T> parse_pose(std::string_view text) { return try_parse_pose<T>(text).value_or(pose<T>::identity()); }

}  // namespace quatkit
