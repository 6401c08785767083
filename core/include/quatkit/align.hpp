// quatkit/align.hpp — Wahba's problem: the rotation that best maps one set of
// vectors onto another.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "algebra.hpp"
#include "detail/symmetric_eigen4.hpp"
#include "from_matrix.hpp"
#include "matrix.hpp"
#include "quaternion.hpp"
#include "result.hpp"
#include "vec3.hpp"

namespace quatkit {

namespace detail {

// a·b − c·d to within about 1.5 ulp of the result (Kahan's algorithm with a
// fused multiply-add; std::fma is exact by IEEE 754, not a contraction).
template <class W> W align_diff_of_products(W a, W b, W c, W d) noexcept {
  const W cd = c * d;
  const W err = std::fma(-c, d, cd);  // cd − c·d exactly
  return std::fma(a, b, -cd) + err;
}

// The shortest-arc unit quaternion taking the direction of a onto the
// direction of b (a, b non-zero and finite): [‖a‖‖b‖ + a·b, a × b] normalized.
// Backward stable at every angle: the cross product is computed with
// compensated differences (so its direction is right even when a and b are
// nearly anti-parallel and it is tiny), and for a·b < 0 the scalar part is
// ‖a × b‖² / (‖a‖‖b‖ − a·b), which does not cancel.  Anti-parallel (a × b at
// rounding level): the 180° turn about a × e_k, e_k the coordinate axis least
// aligned with a (x before y before z on ties).  Local to align.hpp on
// purpose; from_two_vectors.hpp has the public one.
template <class W> quaternion<W> align_shortest_arc(vec3<W> a, vec3<W> b) noexcept {
  a = a / norm(a);  // unit: no overflow below
  b = b / norm(b);
  const vec3<W> c{align_diff_of_products(a.y, b.z, a.z, b.y), align_diff_of_products(a.z, b.x, a.x, b.z),
                  align_diff_of_products(a.x, b.y, a.y, b.x)};
  const W d = dot(a, b);
  const W cn2 = squared_norm(c);
  if (d < 0 && cn2 <= W(64) * std::numeric_limits<W>::epsilon() * std::numeric_limits<W>::epsilon()) {
    const W ax = std::fabs(a.x), ay = std::fabs(a.y), az = std::fabs(a.z);
    const vec3<W> e = (ax <= ay && ax <= az) ? vec3<W>{1, 0, 0} : (ay <= az ? vec3<W>{0, 1, 0} : vec3<W>{0, 0, 1});
    return normalized(quaternion<W>::pure(cross(a, e)));
  }
  const W w = d >= 0 ? W(1) + d : cn2 / (W(1) - d);  // 1 + cos θ = sin²θ / (1 − cos θ)
  return normalized(quaternion<W>{w, c.x, c.y, c.z});
}

// Largest |component| of the n vectors whose pair takes part (weight not
// negative or zero; NaN is skipped, inf kept; 0 if none).  A skipped pair
// must not set the scale: 1e300 in a skipped pair would flush a used 1e-300
// pair to zero (found by tests/fuzz/fuzz_mean_align).
template <class T> T align_max_abs(const vec3<T>* v, const T* weights, std::size_t n) noexcept {
  T m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (weights != nullptr && (weights[i] < 0 || weights[i] == 0)) continue;
    m = std::fmax(m, std::fmax(std::fabs(v[i].x), std::fmax(std::fabs(v[i].y), std::fabs(v[i].z))));
  }
  return m;
}

template <class T> struct align_outcome {
  quaternion<T> q;
  bool no_information;  // every pair has a zero vector or a zero weight
};

// The unchecked solver; weights may be null (all 1).  Pairs with a negative
// weight are skipped; NaN/inf propagate.
template <class T>
align_outcome<T> align_unchecked(const vec3<T>* from, const vec3<T>* to, const T* weights, std::size_t n) noexcept {
  using W = eigen4_work_t<T>;
  align_outcome<T> out{quaternion<T>::identity(), true};
  if (from == nullptr || to == nullptr || n == 0) return out;
  // Exact power-of-two prescaling of each set and of the weights: the
  // minimizer is unchanged, and no product below can overflow or underflow.
  const T fmax_abs = align_max_abs(from, weights, n), tmax_abs = align_max_abs(to, weights, n);
  const int ef = fmax_abs > 0 && std::isfinite(fmax_abs) ? std::ilogb(fmax_abs) : 0;
  const int et = tmax_abs > 0 && std::isfinite(tmax_abs) ? std::ilogb(tmax_abs) : 0;
  W wmax = 1;
  if (weights != nullptr) {
    wmax = 0;
    for (std::size_t i = 0; i < n; ++i) wmax = std::fmax(wmax, static_cast<W>(weights[i]));
  }
  mat3<W> b{{0, 0, 0, 0, 0, 0, 0, 0, 0}};  // B = Σ wᵢ toᵢ fromᵢᵀ
  W mass = 0;  // S = Σ wᵢ ‖toᵢ‖ ‖fromᵢ‖ ≥ σ₁ + σ₂ + σ₃ (triangle inequality): the scale of B
  for (std::size_t i = 0; i < n; ++i) {
    W w = weights != nullptr ? static_cast<W>(weights[i]) : W(1);
    if (w < 0 || w == 0) continue;  // NaN is kept, to propagate
    w = w / wmax;
    const vec3<W> f{std::ldexp(static_cast<W>(from[i].x), -ef), std::ldexp(static_cast<W>(from[i].y), -ef),
                    std::ldexp(static_cast<W>(from[i].z), -ef)};
    const vec3<W> t{std::ldexp(static_cast<W>(to[i].x), -et), std::ldexp(static_cast<W>(to[i].y), -et),
                    std::ldexp(static_cast<W>(to[i].z), -et)};
    const W fw[3] = {w * f.x, w * f.y, w * f.z};
    const W tc[3] = {t.x, t.y, t.z};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 3; ++c) b.at(r, c) += tc[r] * fw[c];
    mass += w * norm(f) * norm(t);
  }
  if (mass == 0) return out;  // nothing to align: every pair has a zero vector
  out.no_information = false;
  // B's largest entry to [1, 2) by an exact power of two (S with it): the
  // minimizer is unchanged, and the rank-one branch's squared row and column
  // norms cannot underflow when a large `from` only meets small `to`s
  // (found by tests/fuzz/fuzz_mean_align).
  W bmax = 0;
  for (W e : b.m) bmax = std::fmax(bmax, std::fabs(e));
  if (bmax > 0 && std::isfinite(bmax)) {
    const int eb = std::ilogb(bmax);
    for (W& e : b.m) e = std::ldexp(e, -eb);
    mass = std::ldexp(mass, -eb);
  }

  const auto eig = symmetric_eigen4(davenport_k(b));
  // With B's singular values σ₁ ≥ σ₂ ≥ |σ₃|, K's eigenvalues are σ₁+σ₂+σ₃',
  // σ₁−σ₂−σ₃', −σ₁+σ₂−σ₃', −σ₁−σ₂+σ₃' (σ₃' = σ₃·sign det B), so
  // σ₁ = (λ₁+λ₂)/2 and σ₂ = (λ₁+λ₃)/2 come without an SVD.
  const W sigma1 = (eig.values[0] + eig.values[1]) / 2;
  const W sigma2 = (eig.values[0] + eig.values[2]) / 2;
  const W tiny = W(128) * static_cast<W>(std::numeric_limits<T>::epsilon()) * mass;
  quaternion<W> r;
  if (!(sigma1 > tiny) && std::isfinite(sigma1)) {
    // B ≈ 0: the pairs cancel (e.g. u→v and −u→v); every rotation has the same cost.
    return out;
  } else if (!(sigma2 > tiny) && std::isfinite(sigma2)) {
    // Rank one, B ≈ σ v uᵀ: all directions parallel.  Only R u = v is fixed;
    // take the shortest arc.  u, v from B's largest row and column.
    std::size_t rr = 0, cc = 0;
    W rn = 0, cn = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const W rk = squared_norm(b.row(k)), ck = squared_norm(b.column(k));
      if (rk > rn) rn = rk, rr = k;
      if (ck > cn) cn = ck, cc = k;
    }
    const W sgn = b.at(rr, cc) < 0 ? W(-1) : W(1);
    r = align_shortest_arc(sgn * b.row(rr), b.column(cc));
  } else {
    r = quaternion<W>{eig.vector[0], eig.vector[1], eig.vector[2], eig.vector[3]};
  }
  out.q = canonical(quaternion<T>{static_cast<T>(r.w), static_cast<T>(r.x), static_cast<T>(r.y), static_cast<T>(r.z)});
  return out;
}

}  // namespace detail

/// Wahba's problem: the rotation q minimizing Σ wᵢ ‖toᵢ − rotate(q, fromᵢ)‖²,
/// so that rotate(q, from[i]) ≈ to[i] — it maps `from` ONTO `to` (active
/// rotation, column vectors).  Result canonical (w ≥ 0).
///
/// Argument order versus scipy: `Rotation.align_vectors(a, b)` minimizes
/// Σ wᵢ ‖aᵢ − R bᵢ‖², mapping b onto a; so align_vectors(from, to, …) here is
/// scipy's align_vectors(a = to, b = from, …)[0].
///
/// Algorithm: Davenport's q-method (1968; Markley & Crassidis 2014, §5.5.3):
/// with B = Σ wᵢ toᵢ fromᵢᵀ, the cost is a constant minus 2 tr(RᵀB), and
/// tr(R(q)ᵀB) = qᵀKq, so q is the top eigenvector of the symmetric 4×4 K(B)
/// (detail::davenport_k), found by cyclic Jacobi in double (long double for long
/// double input).  Equivalently: the rotation nearest to B (see
/// `from_mat3_orthogonalized`).  Vectors are used as given (not normalized):
/// longer vectors count more, as in the cost above and in scipy.
///
/// Degenerate data (the minimizer is not unique):
///   - all directions parallel — a single pair, or every fromᵢ along ±u and
///     every toᵢ along ±v (B of rank one, numerically: σ₂ ≤ 128 ε_T Σwᵢ‖toᵢ‖‖fromᵢ‖):
///     only R u = v is determined (u, v signed so that the weighted pairs
///     agree); the result is the shortest-arc rotation taking u onto v.
///     Anti-parallel u, v: the 180° turn about u × e_k, e_k the coordinate
///     axis least aligned with u.
///   - pairs that cancel exactly (B ≈ 0, e.g. u→v and −u→v with equal weights):
///     every rotation has the same cost; the result is the identity.
/// Zero vectors are allowed and ignored (such a pair contributes a constant to
/// the cost); so are zero weights.  `weights` may be null (equal weights).
///
/// Accuracy: noise-free data with three or more non-collinear directions is
/// recovered to a few ε; in general within ε·σ₁/(σ₂ + σ₃') of the exact
/// minimizer (σ the singular values of B).
///
/// Checked: errc::empty_input for n = 0; errc::invalid_argument for a null
/// `from` or `to` (n > 0), a negative weight or all weights zero;
/// errc::non_finite for a NaN/inf component of `from`, `to` or `weights`;
/// errc::zero_norm when every pair has a zero vector (nothing to align).  For
/// the per-element errors error::position is the offending index.
/// @code
/// const std::vector<vec3d> from = {vec3d{1, 0, 0}}, to = {vec3d{0, 1, 0}, vec3d{0, 0, 1}};
/// std::cout << to_string(try_align_vectors(from, to).error().code) << '\n';
/// // → invalid_argument
/// @endcode
template <class T>
result<quaternion<T>> try_align_vectors(const vec3<T>* from, const vec3<T>* to, const typename vec3<T>::value_type* weights,
                                        std::size_t n) noexcept {
  if (n == 0) return error{errc::empty_input, "align_vectors: `from` and `to` are empty (n = 0)"};
  if (from == nullptr) return error{errc::invalid_argument, "align_vectors: `from` is null"};
  if (to == nullptr) return error{errc::invalid_argument, "align_vectors: `to` is null"};
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_finite(from[i])) return error{errc::non_finite, "align_vectors: an element of `from` has a NaN or infinite component", i};
    if (!is_finite(to[i])) return error{errc::non_finite, "align_vectors: an element of `to` has a NaN or infinite component", i};
  }
  if (weights != nullptr) {
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(weights[i])) return error{errc::non_finite, "align_vectors: an element of `weights` is NaN or infinite", i};
      if (weights[i] < 0) return error{errc::invalid_argument, "align_vectors: an element of `weights` is negative", i};
      any = any || weights[i] > 0;
    }
    if (!any) return error{errc::invalid_argument, "align_vectors: all `weights` are zero"};
  }
  const detail::align_outcome<T> r = detail::align_unchecked(from, to, weights, n);
  if (r.no_information)
    return error{errc::zero_norm, "align_vectors: every pair has a zero vector in `from` or `to` (nothing to align)"};
  return r.q;
}

/// Unchecked `try_align_vectors` (same algorithm, accuracy and conventions).
/// Preconditions: n > 0, non-null `from` and `to`, weights ≥ 0 and not all zero.
/// Fallbacks (finite, documented): the identity when n = 0, a pointer is null,
/// or no pair has two non-zero vectors and a positive weight; pairs with a
/// negative weight are skipped.  NaN/inf input propagates (NaN result).
/// @code
/// const quatd q = from_axis_angle(vec3d{1, 1, 1}, 1.0);
/// const std::vector<vec3d> from = {vec3d{1, 0, 0}, vec3d{0, 1, 0}, vec3d{0, 0, 1}};
/// std::vector<vec3d> to;
/// for (const vec3d& v : from) to.push_back(rotate(q, v));
/// std::cout << same_rotation(align_vectors(from, to), q, 1e-12) << '\n';
/// // → 1
/// @endcode
template <class T>
quaternion<T> align_vectors(const vec3<T>* from, const vec3<T>* to, const typename vec3<T>::value_type* weights, std::size_t n) noexcept {
  return detail::align_unchecked(from, to, weights, n).q;
}

/// `try_align_vectors` over vectors (equal weights); errc::invalid_argument
/// when `from` and `to` differ in size.
template <class T>
result<quaternion<T>> try_align_vectors(const std::vector<vec3<T>>& from, const std::vector<vec3<T>>& to) noexcept {
  if (from.size() != to.size()) return error{errc::invalid_argument, "align_vectors: `from` and `to` differ in size"};
  return try_align_vectors(from.data(), to.data(), nullptr, from.size());
}
/// `try_align_vectors` over vectors with weights[i] for pair i;
/// errc::invalid_argument when the sizes differ.
template <class T>
result<quaternion<T>> try_align_vectors(const std::vector<vec3<T>>& from, const std::vector<vec3<T>>& to, const std::vector<T>& weights) noexcept {
  if (from.size() != to.size() || weights.size() != from.size())
    return error{errc::invalid_argument, "align_vectors: `from`, `to` and `weights` differ in size"};
  return try_align_vectors(from.data(), to.data(), weights.data(), from.size());
}
/// `align_vectors` over vectors (equal weights).  Precondition: equal sizes;
/// fallback: the identity when they differ.
template <class T> quaternion<T> align_vectors(const std::vector<vec3<T>>& from, const std::vector<vec3<T>>& to) noexcept {
  if (from.size() != to.size()) return quaternion<T>::identity();
  return align_vectors(from.data(), to.data(), nullptr, from.size());
}
/// `align_vectors` over vectors with weights.  Precondition: equal sizes;
/// fallback: the identity when they differ.
template <class T>
quaternion<T> align_vectors(const std::vector<vec3<T>>& from, const std::vector<vec3<T>>& to, const std::vector<T>& weights) noexcept {
  if (from.size() != to.size() || weights.size() != from.size()) return quaternion<T>::identity();
  return align_vectors(from.data(), to.data(), weights.data(), from.size());
}

}  // namespace quatkit
