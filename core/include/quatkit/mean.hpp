// quatkit/mean.hpp — the weighted mean (average) of rotations given as quaternions.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "algebra.hpp"
#include "detail/symmetric_eigen4.hpp"
#include "quaternion.hpp"
#include "result.hpp"

namespace quatkit {

namespace detail {

// The unchecked mean; `weights` may be null (all 1).  Pairs with a zero
// quaternion or a zero or negative weight are skipped; NaN/inf propagate.
template <class T> quaternion<T> mean_unchecked(const quaternion<T>* q, const T* weights, std::size_t n) noexcept {
  using W = eigen4_work_t<T>;
  if (q == nullptr || n == 0) return quaternion<T>::identity();
  // Weights are divided by the largest so that no sum can overflow.
  W wmax = 1;
  if (weights != nullptr) {
    wmax = 0;
    for (std::size_t i = 0; i < n; ++i) wmax = std::fmax(wmax, static_cast<W>(weights[i]));
  }
  std::array<W, 16> m{};  // Σ wᵢ q̂ᵢ q̂ᵢᵀ, upper triangle, row-major
  for (std::size_t i = 0; i < n; ++i) {
    W w = weights != nullptr ? static_cast<W>(weights[i]) : W(1);
    if (w < 0 || w == 0) continue;  // NaN is kept, to propagate
    w = w / wmax;
    const quaternion<W> u{static_cast<W>(q[i].w), static_cast<W>(q[i].x), static_cast<W>(q[i].y), static_cast<W>(q[i].z)};
    if (u.w == 0 && u.x == 0 && u.y == 0 && u.z == 0) continue;
    const quaternion<W> h = normalized(u);  // exact range handling: tiny and huge q alike
    const W c[4] = {h.w, h.x, h.y, h.z};
    for (std::size_t r = 0; r < 4; ++r)
      for (std::size_t k = r; k < 4; ++k) m[r * 4 + k] += w * c[r] * c[k];
  }
  const auto eig = symmetric_eigen4(m);
  const auto& v = eig.vector;
  return canonical(quaternion<T>{static_cast<T>(v[0]), static_cast<T>(v[1]), static_cast<T>(v[2]), static_cast<T>(v[3])});
}

}  // namespace detail

/// The weighted mean rotation of q[0..n): the unit quaternion q̄ maximizing
/// Σ wᵢ (q̂ᵢ·q̄)², i.e. minimizing Σ wᵢ ‖R(q̂ᵢ) − R(q̄)‖²_F (the chordal L2 mean),
/// where q̂ᵢ = qᵢ/‖qᵢ‖.  Result canonical (w ≥ 0).
///
/// Algorithm: Markley, Cheng, Crassidis & Oshman (2007, J. Guidance 30(4):1193):
/// q̄ is the eigenvector of the largest eigenvalue of M = Σ wᵢ q̂ᵢ q̂ᵢᵀ, found by
/// cyclic Jacobi in double (long double for long double input).  M does not
/// change when any qᵢ is replaced by −qᵢ, so the sign of the inputs does not
/// matter (bit for bit), unlike the normalized sum, which needs the signs
/// aligned first.  For tightly clustered inputs the two agree to second
/// order in the spread.
///
/// Inputs need not be unit: each is normalized first (so a scaled quaternion
/// counts as its rotation, with weight wᵢ, not wᵢ‖qᵢ‖²).  `weights` may be null
/// (equal weights); otherwise weights[i] is the weight of q[i].
///
/// Accuracy: a few ε for well-separated data; in general ε·W/(λ₁ − λ₂) (W the
/// total weight, λ the eigenvalues of M).  When λ₁ = λ₂ the mean is not unique
/// (e.g. two rotations with equal weights whose quaternions are orthogonal,
/// i.e. 180° apart): the result is then a deterministic element of the top
/// eigenspace.
///
/// Checked: errc::empty_input for n = 0; errc::invalid_argument for a null `q`
/// (n > 0), a negative element of `weights`, or all weights zero;
/// errc::non_finite for a NaN/inf element of `q` or `weights`; errc::zero_norm
/// for a zero element of `q`.  For the per-element errors, error::position is
/// the index i of the offending element (the message names the argument).
/// @code
/// std::cout << to_string(try_mean(std::vector<quatd>{}).error().code) << '\n';
/// // → empty_input
/// @endcode
template <class T>
result<quaternion<T>> try_mean(const quaternion<T>* q, const typename quaternion<T>::value_type* weights, std::size_t n) noexcept {
  if (n == 0) return error{errc::empty_input, "mean: `q` is empty (n = 0)"};
  if (q == nullptr) return error{errc::invalid_argument, "mean: `q` is null"};
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_finite(q[i])) return error{errc::non_finite, "mean: an element of `q` has a NaN or infinite component", i};
    if (q[i].w == 0 && q[i].x == 0 && q[i].y == 0 && q[i].z == 0)
      return error{errc::zero_norm, "mean: an element of `q` is the zero quaternion", i};
  }
  if (weights != nullptr) {
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(weights[i])) return error{errc::non_finite, "mean: an element of `weights` is NaN or infinite", i};
      if (weights[i] < 0) return error{errc::invalid_argument, "mean: an element of `weights` is negative", i};
      any = any || weights[i] > 0;
    }
    if (!any) return error{errc::invalid_argument, "mean: all `weights` are zero"};
  }
  return detail::mean_unchecked(q, weights, n);
}

/// Unchecked `try_mean` (same algorithm, accuracy and conventions).
/// Preconditions: n > 0, q non-null, every qᵢ non-zero, weights ≥ 0 and not all
/// zero.  Fallbacks (finite, documented): n = 0 or a null `q` give the
/// identity; zero quaternions and pairs with a zero or negative weight are
/// skipped; if nothing is left, the identity.  NaN/inf in `q` or `weights`
/// propagate (NaN result).
/// @code
/// // signs do not matter: -q is the same rotation
/// const std::vector<quatd> qs = {from_axis_angle(vec3d{0, 0, 1}, 0.1), from_axis_angle(vec3d{0, 0, 1}, 0.3), -from_axis_angle(vec3d{0, 0, 1}, 0.2)};
/// std::cout << angle(mean(qs)) << '\n';
/// // → 0.2
/// @endcode
template <class T>
quaternion<T> mean(const quaternion<T>* q, const typename quaternion<T>::value_type* weights, std::size_t n) noexcept {
  return detail::mean_unchecked(q, weights, n);
}

/// `try_mean` over a vector, equal weights.
template <class T> result<quaternion<T>> try_mean(const std::vector<quaternion<T>>& q) noexcept {
  return try_mean(q.data(), nullptr, q.size());
}
/// `try_mean` over a vector with weights[i] for q[i]; errc::invalid_argument
/// when the sizes differ.
template <class T> result<quaternion<T>> try_mean(const std::vector<quaternion<T>>& q, const std::vector<T>& weights) noexcept {
  if (weights.size() != q.size()) return error{errc::invalid_argument, "mean: `weights` and `q` differ in size"};
  return try_mean(q.data(), weights.data(), q.size());
}
/// `mean` over a vector, equal weights (empty: the identity).
template <class T> quaternion<T> mean(const std::vector<quaternion<T>>& q) noexcept {
  return mean(q.data(), nullptr, q.size());
}
/// `mean` over a vector with weights[i] for q[i].  Precondition: equal sizes;
/// fallback: the identity when they differ.
template <class T> quaternion<T> mean(const std::vector<quaternion<T>>& q, const std::vector<T>& weights) noexcept {
  if (weights.size() != q.size()) return quaternion<T>::identity();
  return mean(q.data(), weights.data(), q.size());
}

}  // namespace quatkit
