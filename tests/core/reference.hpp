// Long-double references for the property tests: the constants, conversions
// and reference computations that more than one test file needs.  Written
// from the formulas, independently of the library's algorithms (quatkit is
// used only for its value types and the plain operators, evaluated in long
// double).
#pragma once

#include <cmath>

#include <quatkit/algebra.hpp>
#include <quatkit/matrix.hpp>
#include <quatkit/quaternion.hpp>
#include <quatkit/vec3.hpp>

namespace quatkit_test {

using LD = long double;

/// π in long double, and rounded to T.
constexpr LD pi_ld = 3.14159265358979323846264338327950288L;
template <class T> constexpr T pi = static_cast<T>(pi_ld);

/// The value in long double (exact: float and double widen without rounding).
template <class T> quatkit::quaternion<LD> ld(const quatkit::quaternion<T>& q) {
  return quatkit::quaternion<LD>::from_wxyz(q.w, q.x, q.y, q.z);
}
template <class T> quatkit::vec3<LD> ld(const quatkit::vec3<T>& v) { return {v.x, v.y, v.z}; }

/// Plain √(Σ cᵢ²) in long double (no rescaling: long double has the range).
inline LD norm_ld(const quatkit::quaternion<LD>& q) { return std::sqrt(squared_norm(q)); }
inline LD norm_ld(const quatkit::vec3<LD>& v) { return std::sqrt(squared_norm(v)); }
inline quatkit::quaternion<LD> unit_ld(const quatkit::quaternion<LD>& q) { return q / norm_ld(q); }
inline quatkit::vec3<LD> unit_ld(const quatkit::vec3<LD>& v) { return v / norm_ld(v); }

/// Euclidean distance ‖a − b‖ in R⁴, in long double (a and b may differ in type).
template <class A, class B> LD dist(const quatkit::quaternion<A>& a, const quatkit::quaternion<B>& b) {
  return norm_ld(ld(a) - ld(b));
}

/// The unit oblique axis (1, −2, 3)/√14, rounded to T.
template <class T> quatkit::vec3<T> oblique_axis() {
  const T k = T(1) / std::sqrt(T(14));
  return {k * 1, k * -2, k * 3};
}

// ---- 3×3 matrices in long double, and the polar factor by Newton's iteration ----

/// A 3×3 matrix in long double, a[row][col] (row-major, unlike quatkit::mat3).
struct mat3_ld {
  LD a[3][3];
};

template <class T> mat3_ld to_ld(const quatkit::mat3<T>& m) {
  mat3_ld r{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.a[i][j] = m.at(i, j);
  return r;
}

inline LD det(const mat3_ld& m) {
  return m.a[0][0] * (m.a[1][1] * m.a[2][2] - m.a[1][2] * m.a[2][1]) - m.a[0][1] * (m.a[1][0] * m.a[2][2] - m.a[1][2] * m.a[2][0]) +
         m.a[0][2] * (m.a[1][0] * m.a[2][1] - m.a[1][1] * m.a[2][0]);
}

/// The orthogonal polar factor of a non-singular matrix: R_{k+1} = (R_k + R_k^{-T}) / 2
/// converges quadratically (Higham, Functions of Matrices §8.3).
inline mat3_ld polar(mat3_ld r) {
  for (int it = 0; it < 200; ++it) {
    const LD d = det(r);
    mat3_ld cof{};  // cofactor matrix = det · R^{-T}
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
        cof.a[i][j] = r.a[i1][j1] * r.a[i2][j2] - r.a[i1][j2] * r.a[i2][j1];
      }
    LD change = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const LD next = (r.a[i][j] + cof.a[i][j] / d) / 2;
        change = std::fmax(change, std::fabs(next - r.a[i][j]));
        r.a[i][j] = next;
      }
    if (change < 1e-18L) break;
  }
  return r;
}

/// The sheet's M_q in long double, of q normalized in long double.
template <class T> mat3_ld matrix_ld(const quatkit::quaternion<T>& q) {
  const LD n = std::sqrt(LD(q.w) * q.w + LD(q.x) * q.x + LD(q.y) * q.y + LD(q.z) * q.z);
  const LD s = q.w / n, x = q.x / n, y = q.y / n, z = q.z / n;
  return mat3_ld{{{1 - 2 * (y * y + z * z), 2 * (x * y - s * z), 2 * (x * z + s * y)},
                  {2 * (x * y + s * z), 1 - 2 * (x * x + z * z), 2 * (y * z - s * x)},
                  {2 * (x * z - s * y), 2 * (y * z + s * x), 1 - 2 * (x * x + y * y)}}};
}

}  // namespace quatkit_test
