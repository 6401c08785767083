// quatkit/result.hpp — the library's single error policy.
//
// Every operation that can fail on valid-looking input (normalizing or
// inverting a zero quaternion, a zero-length axis, non-finite input, a
// malformed string) has a checked form named `try_*` that returns
// `result<T>`: either a value or an `error` saying what went wrong.  Beside
// it stands an unchecked fast form with a stated precondition; when that
// precondition is violated with finite input, the unchecked form returns a
// documented finite fallback (never NaN).  NaN or infinity passed to an
// unchecked form propagates; the checked forms report `errc::non_finite`.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <stdexcept>
#include <utility>

#include "detail/fast_math_guard.hpp"

namespace quatkit {

/// What went wrong in a checked (`try_*`) operation.
enum class errc {
  zero_norm,        ///< a quaternion or vector of (numerically) zero length
  non_finite,       ///< an input component is NaN or infinite
  parallel_vectors, ///< two vectors that must span a plane are parallel
  not_a_rotation,   ///< a matrix that is not (close to) a proper rotation
  empty_input,      ///< a set that must not be empty is empty
  parse_error,      ///< text that is not a quaternion in a supported notation
  invalid_argument, ///< any other argument outside the function's domain
};

/// A short, stable English name for an error code ("zero_norm", ...).
/// @code
/// std::cout << to_string(errc::zero_norm) << '\n';
/// // → zero_norm
/// @endcode
constexpr const char* to_string(errc code) noexcept {
  switch (code) {
    case errc::zero_norm: return "zero_norm";
    case errc::non_finite: return "non_finite";
    case errc::parallel_vectors: return "parallel_vectors";
    case errc::not_a_rotation: return "not_a_rotation";
    case errc::empty_input: return "empty_input";
    case errc::parse_error: return "parse_error";
    case errc::invalid_argument: return "invalid_argument";
  }
  return "unknown";
}

/// An error: a code, a human-readable message naming the argument and what is
/// wrong (a string literal with static storage), and a position: for parse
/// errors the byte offset in the text where parsing stopped, for functions
/// over arrays (mean, align) the index of the offending element, else 0.
struct error {
  errc code;
  const char* message;
  std::size_t position = 0;
};

/// Thrown by `result<T>::value()` when the result holds an error.
class bad_result_access : public std::logic_error {
 public:
  explicit bad_result_access(const error& e) : std::logic_error(e.message), error_(e) {}
  /// The error the `result` held.
  /// @code
  /// try {
  ///   try_normalized(quatd::zero()).value();
  /// } catch (const bad_result_access& e) {
  ///   std::cout << to_string(e.error().code) << ": " << e.what() << '\n';
  /// }
  /// // → zero_norm: normalized: q is the zero quaternion
  /// @endcode
  const quatkit::error& error() const noexcept { return error_; }

 private:
  quatkit::error error_;
};

/// Either a value of type T or an `error`.  T must be default-constructible
/// and trivially copyable (all quatkit value types are).
template <class T>
class result {
 public:
  constexpr result(const T& value) noexcept : value_(value), ok_(true) {}  // NOLINT: implicit by design
  constexpr result(const quatkit::error& e) noexcept : value_(), error_(e), ok_(false) {}  // NOLINT

  /// True when this holds a value (not an error).
  /// @code
  /// std::cout << try_normalized(quatd{1, 1, 0, 0}).has_value() << ' ' << try_normalized(quatd::zero()).has_value() << '\n';
  /// // → 1 0
  /// @endcode
  constexpr bool has_value() const noexcept { return ok_; }
  /// has_value(), for `if (auto r = try_…(…))`.
  /// @code
  /// if (const auto r = try_inverse(quatd{0, 0, 2, 0})) std::cout << *r << '\n';
  /// // → [0, (-0, -0.5, -0)]
  /// @endcode
  constexpr explicit operator bool() const noexcept { return ok_; }

  /// The value; throws `bad_result_access` if this holds an error (aborts
  /// when compiled without exceptions — check has_value() first there).
  /// @code
  /// std::cout << try_from_axis_angle(vec3d{0, 0, 1}, 0.0).value() << '\n';
  /// // → [1, (0, 0, 0)]
  /// @endcode
  constexpr const T& value() const {
#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
    if (!ok_) throw bad_result_access(error_);
#else
    if (!ok_) std::abort();
#endif
    return value_;
  }
  /// The value, or `fallback` if this holds an error.
  /// @code
  /// std::cout << try_normalized(quatd::zero()).value_or(quatd::identity()) << '\n';
  /// // → [1, (0, 0, 0)]
  /// @endcode
  constexpr T value_or(const T& fallback) const noexcept { return ok_ ? value_ : fallback; }
  /// The value without checking; precondition: has_value().
  /// @code
  /// const auto r = try_normalized(quatd{0, 3, 0, 4});
  /// if (r) std::cout << *r << '\n';
  /// // → [0, (0.6000000000000001, 0, 0.8)]
  /// @endcode
  constexpr const T& operator*() const noexcept { return value_; }
  /// The value's members without checking; precondition: has_value().
  /// @code
  /// const auto r = try_to_euler(quatd::identity(), "ZYX");
  /// if (r) std::cout << r->gimbal_lock << '\n';
  /// // → 0
  /// @endcode
  constexpr const T* operator->() const noexcept { return &value_; }
  /// The error; precondition: !has_value().
  /// @code
  /// const auto r = try_from_axis_angle(vec3d{0, 0, 0}, 1.0);
  /// if (!r) std::cout << to_string(r.error().code) << ": " << r.error().message << '\n';
  /// // → zero_norm: from_axis_angle: axis is the zero vector
  /// @endcode
  constexpr const quatkit::error& error() const noexcept { return error_; }

 private:
  T value_;
  quatkit::error error_{errc::invalid_argument, "", 0};
  bool ok_;
};

}  // namespace quatkit
