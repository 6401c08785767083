// quatkit/detail/symmetric_eigen4.hpp — the dominant eigenvector of a real
// symmetric 4×4 matrix.  One small solver shared by the three "top eigenvector"
// problems of the library: the nearest rotation to a matrix (Bar-Itzhack 2000),
// the quaternion mean (Markley et al. 2007) and Wahba's problem (Davenport's
// q-method).  Internal: the public API lives in from_matrix.hpp, mean.hpp and
// align.hpp.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

namespace quatkit {
namespace detail {

/// The scalar the 4×4 eigenproblems are solved in: double for float input
/// (so a float result is the correctly rounded double answer, give or take an
/// ulp), T itself for double and long double.
template <class T> using eigen4_work_t = typename std::common_type<T, double>::type;

/// Eigenvalues (largest first) and a unit eigenvector of the largest.
template <class T>
struct symmetric_eigen4_result {
  std::array<T, 4> values;  ///< all four eigenvalues, sorted in decreasing order
  std::array<T, 4> vector;  ///< unit eigenvector of values[0]; largest |component| positive
};

/// Eigen-decomposition of the symmetric 4×4 matrix `a` (row-major; only the
/// upper triangle a[r*4+c], r ≤ c, is read and mirrored), returning all
/// eigenvalues and the eigenvector of the largest.
///
/// Algorithm: cyclic Jacobi (Jacobi 1846; the rotation formulas of Rutishauser
/// 1971 / Numerical Recipes §11.1: t = sgn θ / (|θ| + √(θ² + 1)), which never
/// cancels), at most 50 sweeps (4×4 symmetric matrices converge quadratically
/// in about 5–8).  The matrix is first scaled by an exact power of two so its
/// largest entry is in [1, 2): no overflow or underflow for any finite input.
/// No allocation, noexcept, deterministic (the output is a function of the
/// input bits only).
///
/// Accuracy: the eigenvector matrix is a product of plane rotations, so it is
/// orthogonal to a few ε; eigenvalues are within a few ε·‖A‖ (absolute);
/// the returned eigenvector is within about ε·‖A‖ / (λ₁ − λ₂) of the exact one
/// (the usual bound: it is only as well determined as the gap allows).
///
/// Sign and ties: the sign is fixed so that the component of largest
/// magnitude is positive (the first such component on exact ties).  When the
/// top eigenvalue is repeated, every unit vector of its eigenspace is a correct
/// answer; this returns the Jacobi column with the largest diagonal entry (the
/// lowest index among exactly equal ones) — deterministic, but which vector of
/// the eigenspace it is depends on the input's rounding.  The zero matrix
/// gives values 0 and the vector (1, 0, 0, 0).  A NaN or infinite entry gives
/// NaN values and a NaN vector.
template <class T> symmetric_eigen4_result<T> symmetric_eigen4(const std::array<T, 16>& a) noexcept {
  static_assert(std::is_floating_point<T>::value, "symmetric_eigen4 needs a floating-point T");
  symmetric_eigen4_result<T> out{{T(0), T(0), T(0), T(0)}, {T(1), T(0), T(0), T(0)}};

  T big = 0;
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = r; c < 4; ++c) {
      const T v = a[r * 4 + c];
      if (!std::isfinite(v)) {
        const T nan = std::numeric_limits<T>::quiet_NaN();
        out.values = {nan, nan, nan, nan};
        out.vector = {nan, nan, nan, nan};
        return out;
      }
      big = std::fmax(big, std::fabs(v));
    }
  if (big == 0) return out;

  // Exact power-of-two scaling: largest entry in [1, 2).
  const int e = std::ilogb(big);
  T s[4][4];
  T v[4][4];
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) {
      s[r][c] = std::ldexp(r <= c ? a[r * 4 + c] : a[c * 4 + r], -e);
      v[r][c] = r == c ? T(1) : T(0);
    }

  // Off-diagonal entries below ε² of the (scaled, ≥ 1) norm are rounding
  // dust: dropping one moves the eigenvalues by far less than an ulp.
  const T dust = std::numeric_limits<T>::epsilon() * std::numeric_limits<T>::epsilon();
  constexpr int max_sweeps = 50;
  for (int sweep = 0; sweep < max_sweeps; ++sweep) {
    T off = 0;
    for (std::size_t p = 0; p < 3; ++p)
      for (std::size_t q = p + 1; q < 4; ++q) off += std::fabs(s[p][q]);
    if (off == 0) break;
    for (std::size_t p = 0; p < 3; ++p)
      for (std::size_t q = p + 1; q < 4; ++q) {
        const T apq = s[p][q];
        if (apq == 0) continue;
        const T app = s[p][p], aqq = s[q][q];
        const T g = T(100) * std::fabs(apq);
        // Negligible next to both diagonal entries (after a few sweeps, as
        // in Numerical Recipes), or dust: set to zero instead of rotating.
        if (std::fabs(apq) < dust ||
            (sweep > 3 && std::fabs(app) + g == std::fabs(app) && std::fabs(aqq) + g == std::fabs(aqq))) {
          s[p][q] = s[q][p] = 0;
          continue;
        }
        const T h = aqq - app;
        T t;  // tan of the rotation angle, the smaller root: |angle| ≤ π/4
        if (std::fabs(h) + g == std::fabs(h)) {
          t = apq / h;  // θ² would overflow; t = 1/(2θ) to full precision
        } else {
          const T theta = h / (T(2) * apq);
          t = T(1) / (std::fabs(theta) + std::sqrt(T(1) + theta * theta));
          if (theta < 0) t = -t;
        }
        const T c = T(1) / std::sqrt(T(1) + t * t);
        const T sn = t * c;
        s[p][p] = app - t * apq;
        s[q][q] = aqq + t * apq;
        s[p][q] = s[q][p] = 0;
        for (std::size_t k = 0; k < 4; ++k) {
          if (k != p && k != q) {
            const T kp = s[k][p], kq = s[k][q];
            s[k][p] = s[p][k] = c * kp - sn * kq;
            s[k][q] = s[q][k] = sn * kp + c * kq;
          }
          const T vp = v[k][p], vq = v[k][q];
          v[k][p] = c * vp - sn * vq;
          v[k][q] = sn * vp + c * vq;
        }
      }
  }

  std::size_t top = 0;
  for (std::size_t k = 1; k < 4; ++k)
    if (s[k][k] > s[top][top]) top = k;  // strict: the lowest index wins exact ties

  T n2 = 0;
  for (std::size_t k = 0; k < 4; ++k) n2 += v[k][top] * v[k][top];
  const T inv = T(1) / std::sqrt(n2);  // n2 = 1 to a few ε: columns of an orthogonal matrix
  std::size_t lead = 0;
  for (std::size_t k = 1; k < 4; ++k)
    if (std::fabs(v[k][top]) > std::fabs(v[lead][top])) lead = k;
  const T sign = v[lead][top] < 0 ? T(-1) : T(1);
  for (std::size_t k = 0; k < 4; ++k) out.vector[k] = sign * inv * v[k][top] + T(0);  // + 0 clears −0

  for (std::size_t k = 0; k < 4; ++k) out.values[k] = std::ldexp(s[k][k], e);
  // Insertion sort, decreasing: four elements.
  for (std::size_t i = 1; i < 4; ++i)
    for (std::size_t j = i; j > 0 && out.values[j] > out.values[j - 1]; --j) {
      const T tmp = out.values[j];
      out.values[j] = out.values[j - 1];
      out.values[j - 1] = tmp;
    }
  return out;
}

}  // namespace detail
}  // namespace quatkit
