// The symmetric 4×4 eigen-solver (detail/symmetric_eigen4.hpp), the Markley
// quaternion mean (mean.hpp) and Wahba's problem (align.hpp), checked against
// independent computations: eigen-identities and long-double power iteration,
// closed forms for two rotations about one axis, the long-double polar factor
// of B, and brute-force cost comparisons.
#include <quatkit/align.hpp>
#include <quatkit/detail/symmetric_eigen4.hpp>
#include <quatkit/mean.hpp>

#include <quatkit/axis_angle.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/to_matrix.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::det;
using quatkit_test::eps;
using quatkit_test::LD;
using quatkit_test::mat3_ld;
using quatkit_test::matrix_ld;
using quatkit_test::max_abs_diff;
using quatkit_test::polar;
using quatkit_test::sign_free_distance;
using quatkit_test::type_name;

namespace {

// Angle in radians between the rotations a and b (unit), long double.
template <class T> LD rotation_angle_between(const quaternion<T>& a, const quaternion<T>& b) {
  const LD d = std::fabs(LD(a.w) * b.w + LD(a.x) * b.x + LD(a.y) * b.y + LD(a.z) * b.z);
  const LD na = std::sqrt(LD(a.w) * a.w + LD(a.x) * a.x + LD(a.y) * a.y + LD(a.z) * a.z);
  const LD nb = std::sqrt(LD(b.w) * b.w + LD(b.x) * b.x + LD(b.y) * b.y + LD(b.z) * b.z);
  const LD c = std::fmin(LD(1), d / (na * nb));
  return 2 * std::acos(c);
}

// Top eigenvector of a symmetric 4×4 matrix in long double, independently of
// the library: shift to positive definite, then repeated squaring of the matrix
// (P ← P²/‖P‖, 2⁶⁴ power steps in 64 products: converges for any usable gap),
// take its largest column, and polish by a few plain power steps.
std::array<LD, 4> power_iteration(const std::array<LD, 16>& a) {
  LD fro = 0;
  for (const LD x : a) fro += x * x;
  std::array<LD, 16> m = a;
  for (int k = 0; k < 4; ++k) m[k * 5] += std::sqrt(fro) + 1;  // all eigenvalues now > 0, same vectors
  std::array<LD, 16> p = m;
  for (int it = 0; it < 64; ++it) {
    std::array<LD, 16> q{};
    LD big = 0;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        for (int k = 0; k < 4; ++k) q[r * 4 + c] += p[r * 4 + k] * p[k * 4 + c];
        big = std::fmax(big, std::fabs(q[r * 4 + c]));
      }
    for (int k = 0; k < 16; ++k) p[k] = q[k] / big;
  }
  int col = 0;
  LD best = 0;
  for (int c = 0; c < 4; ++c) {
    LD n = 0;
    for (int r = 0; r < 4; ++r) n += p[r * 4 + c] * p[r * 4 + c];
    if (n > best) best = n, col = c;
  }
  std::array<LD, 4> v{};
  for (int r = 0; r < 4; ++r) v[r] = p[r * 4 + col];
  for (int it = 0; it < 8; ++it) {
    std::array<LD, 4> w{};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) w[r] += m[r * 4 + c] * v[c];
    LD n = 0;
    for (const LD x : w) n += x * x;
    n = std::sqrt(n);
    for (int r = 0; r < 4; ++r) v[r] = w[r] / n;
  }
  return v;
}

// ---- long-double matrices (mat3_ld, polar, matrix_ld: reference.hpp) ----
// B = Σ wᵢ toᵢ fromᵢᵀ in long double.
template <class T> mat3_ld attitude_profile(const std::vector<vec3<T>>& from, const std::vector<vec3<T>>& to, const std::vector<T>& w) {
  mat3_ld b{};
  for (std::size_t i = 0; i < from.size(); ++i) {
    const LD f[3] = {from[i].x, from[i].y, from[i].z}, t[3] = {to[i].x, to[i].y, to[i].z};
    const LD wi = w.empty() ? LD(1) : LD(w[i]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) b.a[r][c] += wi * t[r] * f[c];
  }
  return b;
}
// Wahba's cost Σ wᵢ ‖toᵢ − R(q) fromᵢ‖² in long double.
template <class T> LD wahba_cost(const quaternion<T>& q, const std::vector<vec3<T>>& from, const std::vector<vec3<T>>& to, const std::vector<T>& w) {
  const mat3_ld r = matrix_ld(q);
  LD cost = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const LD f[3] = {from[i].x, from[i].y, from[i].z}, t[3] = {to[i].x, to[i].y, to[i].z};
    const LD wi = w.empty() ? LD(1) : LD(w[i]);
    for (int k = 0; k < 3; ++k) {
      const LD d = t[k] - (r.a[k][0] * f[0] + r.a[k][1] * f[1] + r.a[k][2] * f[2]);
      cost += wi * d * d;
    }
  }
  return cost;
}

// Eigenvalues (decreasing) of a symmetric 3×3 matrix, closed form (Smith 1961), long double.
std::array<LD, 3> sym3_eigenvalues(const mat3_ld& a) {
  const LD p1 = a.a[0][1] * a.a[0][1] + a.a[0][2] * a.a[0][2] + a.a[1][2] * a.a[1][2];
  const LD q = (a.a[0][0] + a.a[1][1] + a.a[2][2]) / 3;
  const LD p2 = (a.a[0][0] - q) * (a.a[0][0] - q) + (a.a[1][1] - q) * (a.a[1][1] - q) + (a.a[2][2] - q) * (a.a[2][2] - q) + 2 * p1;
  const LD p = std::sqrt(p2 / 6);
  if (p == 0) return {q, q, q};
  mat3_ld b = a;
  for (int i = 0; i < 3; ++i) b.a[i][i] -= q;
  for (auto& row : b.a)
    for (LD& x : row) x /= p;
  const LD r = std::fmax(LD(-1), std::fmin(LD(1), det(b) / 2));
  const LD phi = std::acos(r) / 3;
  const LD two_pi_3 = 2.09439510239319549230842892218633526L;
  const LD e1 = q + 2 * p * std::cos(phi), e3 = q + 2 * p * std::cos(phi + two_pi_3);
  return {e1, 3 * q - e1 - e3, e3};
}

// σ₁ / (σ₂ + σ₃) for B with det B > 0 and polar factor R: the singular values
// are the eigenvalues of the symmetric factor P = RᵀB.  K's gap is 2(σ₂ + σ₃).
LD condition_of(const mat3_ld& b, const mat3_ld& r) {
  mat3_ld p{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) p.a[i][j] += r.a[k][i] * b.a[k][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) p.a[i][j] = p.a[j][i] = (p.a[i][j] + p.a[j][i]) / 2;
  const std::array<LD, 3> s = sym3_eigenvalues(p);
  return s[0] / (s[1] + s[2]);
}

template <class T> std::array<T, 16> random_symmetric(quatkit_test::rng& g) {
  std::array<T, 16> a{};
  for (int r = 0; r < 4; ++r)
    for (int c = r; c < 4; ++c) a[r * 4 + c] = a[c * 4 + r] = static_cast<T>(g.uniform(-1, 1));
  return a;
}

// The 4×4 orthogonal matrix of left multiplication by a unit quaternion p (row-major).
template <class T> std::array<LD, 16> left_mult(const quaternion<T>& p) {
  const LD w = p.w, x = p.x, y = p.y, z = p.z;
  return {w, -x, -y, -z, x, w, -z, y, y, z, w, -x, z, -y, x, w};
}

}  // namespace

// ============================== eigen-solver ===============================

TEMPLATE_TEST_CASE("symmetric_eigen4: eigenpairs of random symmetric matrices", "[eigen4]", float, double) {
  using T = TestType;
  quatkit_test::rng g(11);
  LD worst_residual = 0, worst_vs_power = 0;
  for (int i = 0; i < 3000; ++i) {
    const std::array<T, 16> a = random_symmetric<T>(g);
    const auto e = detail::symmetric_eigen4(a);
    const auto& v = e.vector;
    // unit, sorted, sign convention
    LD n2 = 0;
    for (const T x : v) n2 += LD(x) * x;
    CHECK(std::fabs(n2 - 1) <= eps<T>(4));
    CHECK(e.values[0] >= e.values[1]);
    CHECK(e.values[1] >= e.values[2]);
    CHECK(e.values[2] >= e.values[3]);
    int lead = 0;
    for (int k = 1; k < 4; ++k)
      if (std::fabs(v[k]) > std::fabs(v[lead])) lead = k;
    CHECK(v[lead] > 0);
    // residual ‖A v − λ₁ v‖ (long double), and the trace / Frobenius / determinant identities
    LD res = 0, tr = 0, fro = 0, sum = 0, sum2 = 0;
    for (int r = 0; r < 4; ++r) {
      LD av = 0;
      for (int c = 0; c < 4; ++c) {
        av += LD(a[r * 4 + c]) * v[c];
        fro += LD(a[r * 4 + c]) * a[r * 4 + c];
      }
      res = std::fmax(res, std::fabs(av - LD(e.values[0]) * v[r]));
      tr += a[r * 4 + r];
      sum += e.values[r];
      sum2 += LD(e.values[r]) * e.values[r];
    }
    worst_residual = std::fmax(worst_residual, res);
    CHECK(std::fabs(sum - tr) <= eps<T>(16));
    CHECK(std::fabs(sum2 - fro) <= eps<T>(32));
    // compare with an independent long-double solver where the gap is usable
    if (e.values[0] - e.values[1] > T(1e-3)) {
      std::array<LD, 16> al{};
      for (int k = 0; k < 16; ++k) al[k] = a[k];
      const std::array<LD, 4> p = power_iteration(al);
      LD dp = 0, dm = 0;
      for (int k = 0; k < 4; ++k) {
        dp = std::fmax(dp, std::fabs(p[k] - v[k]));
        dm = std::fmax(dm, std::fabs(p[k] + v[k]));
      }
      worst_vs_power = std::fmax(worst_vs_power, std::fmin(dp, dm) * (e.values[0] - e.values[1]));
    }
  }
  std::printf("accuracy eigen4 residual %s: %.3g\n", type_name<T>(), double(worst_residual));
  std::printf("accuracy eigen4 vector-error-times-gap %s: %.3g\n", type_name<T>(), double(worst_vs_power));
  CHECK(worst_residual <= eps<T>(8));
  CHECK(worst_vs_power <= eps<T>(8));
}

TEMPLATE_TEST_CASE("symmetric_eigen4: diagonal, repeated, zero, scaled, NaN", "[eigen4][edge]", float, double) {
  using T = TestType;
  using A = std::array<T, 16>;
  const auto diag = [](T a, T b, T c, T d) { return A{a, 0, 0, 0, 0, b, 0, 0, 0, 0, c, 0, 0, 0, 0, d}; };
  auto e = detail::symmetric_eigen4(diag(1, 3, 2, 0));
  CHECK(e.vector == std::array<T, 4>{0, 1, 0, 0});
  CHECK(e.values == std::array<T, 4>{3, 2, 1, 0});
  e = detail::symmetric_eigen4(diag(-1, -3, -2, -5));  // all negative: the largest is −1
  CHECK(e.vector == std::array<T, 4>{1, 0, 0, 0});
  // Repeated top eigenvalue, exactly: the lowest index wins.
  CHECK(detail::symmetric_eigen4(diag(1, 2, 2, 0)).vector == std::array<T, 4>{0, 1, 0, 0});
  CHECK(detail::symmetric_eigen4(diag(5, 5, 5, 5)).vector == std::array<T, 4>{1, 0, 0, 0});
  // Repeated top eigenvalue in a rotated basis: some vector of the eigenspace,
  // the same bits every time.
  quatkit_test::rng g(12);
  for (int i = 0; i < 200; ++i) {
    const std::array<LD, 16> q = left_mult(g.unit_quaternion<double>());
    const LD lam[4] = {3, 3, 1, -1};
    A a{};
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) {
        LD s = 0;
        for (int k = 0; k < 4; ++k) s += q[r * 4 + k] * lam[k] * q[c * 4 + k];
        a[r * 4 + c] = static_cast<T>(s);
      }
    const auto r1 = detail::symmetric_eigen4(a), r2 = detail::symmetric_eigen4(a);
    CHECK(r1.vector == r2.vector);
    // in the eigenspace: the component along the two λ = 3 columns is everything
    LD in = 0;
    for (int k = 0; k < 2; ++k) {
      LD d = 0;
      for (int r = 0; r < 4; ++r) d += q[r * 4 + k] * r1.vector[r];
      in += d * d;
    }
    CHECK(std::fabs(in - 1) <= eps<T>(16));
    CHECK(std::fabs(r1.values[0] - 3) <= eps<T>(16));
    CHECK(std::fabs(r1.values[1] - 3) <= eps<T>(16));
  }
  // Zero: values 0, vector e₀ (documented); NaN: NaN out.
  e = detail::symmetric_eigen4(A{});
  CHECK(e.vector == std::array<T, 4>{1, 0, 0, 0});
  CHECK(e.values == std::array<T, 4>{0, 0, 0, 0});
  A bad = diag(1, 2, 3, 4);
  bad[6] = std::numeric_limits<T>::quiet_NaN();
  e = detail::symmetric_eigen4(bad);
  CHECK(std::isnan(e.vector[0]));
  CHECK(std::isnan(e.values[0]));
  // Power-of-two scaling to the ends of the range: bit-identical vector, exactly scaled values.
  const A a = random_symmetric<T>(g);
  const auto ref = detail::symmetric_eigen4(a);
  const int scales[] = {std::numeric_limits<T>::max_exponent - 2, std::numeric_limits<T>::min_exponent + 4, 7, -9};
  for (const int k : scales) {
    A s = a;
    for (auto& x : s) x = std::ldexp(x, k);
    const auto r = detail::symmetric_eigen4(s);
    CHECK(r.vector == ref.vector);
    CHECK(r.values[0] == std::ldexp(ref.values[0], k));
  }
  // Only the upper triangle is read.
  A upper = a;
  for (int r = 1; r < 4; ++r)
    for (int c = 0; c < r; ++c) upper[r * 4 + c] = T(1e6);
  CHECK(detail::symmetric_eigen4(upper).vector == ref.vector);
}

// ================================== mean ===================================

TEMPLATE_TEST_CASE("mean of one quaternion is itself, normalized and canonical", "[mean]", float, double) {
  using T = TestType;
  quatkit_test::rng g(21);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const quaternion<T> scaled_q = static_cast<T>(g.uniform(0.1, 10)) * q;  // non-unit: normalized first
    const quaternion<T> m = mean(&scaled_q, nullptr, 1);
    worst = std::fmax(worst, sign_free_distance(m, q));
    CHECK(m.w >= 0);
    CHECK(canonical(m) == m);
  }
  std::printf("accuracy mean_align mean-of-one %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(2));
}

TEMPLATE_TEST_CASE("mean ignores the sign of its inputs (q and −q count alike)", "[mean]", float, double) {
  using T = TestType;
  quatkit_test::rng g(22);
  for (int i = 0; i < 1000; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const std::vector<quaternion<T>> copies{q, -q, q, -q, -q};
    CHECK(sign_free_distance(mean(copies), q) <= eps<T>(2));
    // random sets with random sign flips: bit-identical (q qᵀ = (−q)(−q)ᵀ exactly)
    std::vector<quaternion<T>> set, flipped;
    std::vector<T> w;
    const int n = 2 + static_cast<int>(g.uniform() * 10);
    for (int k = 0; k < n; ++k) {
      set.push_back(g.any_quaternion<T>());
      flipped.push_back(g.uniform() < 0.5 ? -set.back() : set.back());
      w.push_back(static_cast<T>(g.uniform(0.1, 3)));
    }
    CHECK(mean(set) == mean(flipped));
    CHECK(mean(set, w) == mean(flipped, w));
  }
}

TEMPLATE_TEST_CASE("mean equals the top eigenvector of Σ wᵢ qᵢqᵢᵀ (long-double reference)", "[mean][long_double_reference]", float, double) {
  using T = TestType;
  quatkit_test::rng g(23);
  LD worst = 0, worst_separated = 0;
  int used = 0;
  for (int i = 0; i < 2000; ++i) {
    const int n = 1 + static_cast<int>(g.uniform() * 12);
    std::vector<quaternion<T>> q;
    std::vector<T> w;
    std::array<LD, 16> m{};
    for (int k = 0; k < n; ++k) {
      q.push_back(g.any_quaternion<T>());
      w.push_back(static_cast<T>(g.uniform(0, 2)));
      const LD nq = std::sqrt(LD(q[k].w) * q[k].w + LD(q[k].x) * q[k].x + LD(q[k].y) * q[k].y + LD(q[k].z) * q[k].z);
      const LD c[4] = {q[k].w / nq, q[k].x / nq, q[k].y / nq, q[k].z / nq};
      for (int r = 0; r < 4; ++r)
        for (int s = 0; s < 4; ++s) m[r * 4 + s] += LD(w[k]) * c[r] * c[s];
    }
    const quaternion<T> got = mean(q, w);
    // Only compare where the answer is well determined (gap of M at least 1e-3 of the total weight).
    const std::array<LD, 4> p = power_iteration(m);
    const auto ev = detail::symmetric_eigen4(m);  // long double: only to pick the well-conditioned cases
    LD total = 0;
    for (const T x : w) total += x;
    if (!(ev.values[0] - ev.values[1] > LD(1e-3) * total)) continue;
    ++used;
    const LD g4[4] = {got.w, got.x, got.y, got.z};
    LD dp = 0, dm = 0;
    for (int k = 0; k < 4; ++k) {
      dp = std::fmax(dp, std::fabs(g4[k] - p[k]));
      dm = std::fmax(dm, std::fabs(g4[k] + p[k]));
    }
    const LD relative_gap = (ev.values[0] - ev.values[1]) / total;
    worst = std::fmax(worst, std::fmin(dp, dm) * std::fmin(LD(1), relative_gap));  // error ≈ ε / relative gap
    if (relative_gap > LD(0.2)) worst_separated = std::fmax(worst_separated, std::fmin(dp, dm));
  }
  REQUIRE(used > 500);
  std::printf("accuracy mean_align mean-vs-reference(gap>0.2) %s: %.3g\n", type_name<T>(), double(worst_separated));
  std::printf("accuracy mean_align mean-vs-reference(error*gap) %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst_separated <= eps<T>(4));
  CHECK(worst <= eps<T>(4));
}

TEMPLATE_TEST_CASE("mean of a noisy cluster is near its centre and near the normalized sum", "[mean]", float, double) {
  using T = TestType;
  quatkit_test::rng g(24);
  LD worst_centre = 0, worst_sum = 0;
  for (int i = 0; i < 500; ++i) {
    const quaternion<T> q0 = g.unit_quaternion<T>();
    const double sigma = 1e-3;  // radians
    std::vector<quaternion<T>> q;
    quaternion<LD> sum = quaternion<LD>::zero();
    for (int k = 0; k < 50; ++k) {
      const quaternion<T> d = from_axis_angle(g.unit_vector<T>(), static_cast<T>(sigma * g.normal()));
      const quaternion<T> qi = q0 * d;
      q.push_back(qi);
      sum += quaternion<LD>{qi.w, qi.x, qi.y, qi.z} * (dot(qi, q0) < 0 ? LD(-1) : LD(1));  // signs aligned first
    }
    const quaternion<T> m = mean(q);
    worst_centre = std::fmax(worst_centre, rotation_angle_between(m, q0));
    const quaternion<LD> ns = normalized(sum);
    worst_sum = std::fmax(worst_sum, sign_free_distance(m, quaternion<T>{T(ns.w), T(ns.x), T(ns.y), T(ns.z)}));
  }
  std::printf("accuracy mean_align mean-vs-normalized-sum(sigma=1e-3) %s: %.3g\n", type_name<T>(), double(worst_sum));
  CHECK(worst_centre <= 1e-3);  // the centre is known only to the cluster's own spread, ≈ σ·√(3/50)
  // agreement with the sign-aligned normalized sum to third order in σ (σ³ = 1e-9)
  CHECK(worst_sum <= 1e-9 + eps<T>(4));
}

TEMPLATE_TEST_CASE("weighted mean of two rotations about one axis: closed form", "[mean]", float, double) {
  using T = TestType;
  quatkit_test::rng g(25);
  LD worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const vec3<T> axis = g.unit_vector<T>();
    const LD a = g.uniform(-3, 3), b = a + g.uniform(-2.5, 2.5);
    const LD w1 = g.uniform(0.05, 2), w2 = g.uniform(0.05, 2);
    const quaternion<T> q[2] = {from_axis_angle(axis, static_cast<T>(a)), from_axis_angle(axis, static_cast<T>(b))};
    const T w[2] = {static_cast<T>(w1), static_cast<T>(w2)};
    // maximize w₁cos²ψ + w₂cos²(ψ − φ), φ = (b − a)/2: 2ψ = arg(w₁ + w₂ e^{2iφ})
    const LD phi = (b - a) / 2;
    const LD psi = std::atan2(LD(w[1]) * std::sin(2 * phi), LD(w[0]) + LD(w[1]) * std::cos(2 * phi)) / 2;
    const LD ang = a + 2 * psi;
    const quaternion<T> expected = from_axis_angle(axis, static_cast<T>(ang));
    const quaternion<T> got = mean(q, w, 2);
    worst = std::fmax(worst, sign_free_distance(got, expected));
  }
  std::printf("accuracy mean_align mean-two-closed-form %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(16));
  // Equal weights: the slerp midpoint, exactly the normalized sum.
  const quaternion<T> p = from_axis_angle(vec3<T>{0, 0, 1}, T(0.2)), r = from_axis_angle(vec3<T>{0, 0, 1}, T(1.0));
  const quaternion<T> pr[2] = {p, r};
  CHECK(sign_free_distance(mean(pr, nullptr, 2), from_axis_angle(vec3<T>{0, 0, 1}, T(0.6))) <= eps<T>(4));
}

TEMPLATE_TEST_CASE("mean weights: integer weights = duplicates, zero weight = absent", "[mean]", float, double) {
  using T = TestType;
  quatkit_test::rng g(26);
  for (int i = 0; i < 500; ++i) {
    const quaternion<T> a = g.unit_quaternion<T>(), b = g.unit_quaternion<T>(), c = g.unit_quaternion<T>();
    const std::vector<quaternion<T>> q{a, b, c};
    const std::vector<T> w{2, 1, 3};
    const std::vector<quaternion<T>> dup{a, a, b, c, c, c};
    CHECK(sign_free_distance(mean(q, w), mean(dup)) <= eps<T>(64));  // not bitwise: different summation
    // a zero weight skips the element entirely (the largest weight unchanged): bit-identical
    const std::vector<quaternion<T>> q4{a, g.unit_quaternion<T>(), b, c};
    const std::vector<T> w4{2, 0, 1, 3};
    CHECK(mean(q4, w4) == mean(q, w));
    // scaling all weights changes nothing beyond rounding
    const std::vector<T> wbig{T(2e30), T(1e30), T(3e30)};
    CHECK(sign_free_distance(mean(q, wbig), mean(q, w)) <= eps<T>(4));
  }
}

TEMPLATE_TEST_CASE("mean: ties give a deterministic element of the top eigenspace", "[mean][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  // 0° and 180° about x, equal weights: every rotation about x by any angle is a mean.
  const Q q[2] = {Q::identity(), Q::from_wxyz(0, 1, 0, 0)};
  const Q m1 = mean(q, nullptr, 2), m2 = mean(q, nullptr, 2);
  CHECK(m1 == m2);
  CHECK(std::fabs(m1.w * m1.w + m1.x * m1.x - 1) <= eps<T>(4));  // in the span of q₀ and q₁
}

TEMPLATE_TEST_CASE("try_mean reports each error; mean falls back", "[mean][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Q good[3] = {Q::identity(), Q::from_wxyz(0.8, 0.6, 0, 0), Q::from_wxyz(0, 0, 1, 0)};
  const auto err = [](const result<Q>& r) { return r.has_value() ? errc::invalid_argument : r.error().code; };
  CHECK(try_mean(good, nullptr, 0).error().code == errc::empty_input);
  CHECK(try_mean(static_cast<const Q*>(nullptr), nullptr, 3).error().code == errc::invalid_argument);
  CHECK(try_mean(std::vector<Q>{}).error().code == errc::empty_input);
  const Q with_nan[3] = {Q::identity(), Q::from_wxyz(nan, 0, 0, 0), Q::identity()};
  auto r = try_mean(with_nan, nullptr, 3);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().code == errc::non_finite);
  CHECK(r.error().position == 1);
  CHECK(std::string(r.error().message).find("`q`") != std::string::npos);
  const Q with_inf[2] = {Q::from_wxyz(0, inf, 0, 0), Q::identity()};
  CHECK(try_mean(with_inf, nullptr, 2).error().code == errc::non_finite);
  const Q with_zero[3] = {Q::identity(), Q::identity(), Q::zero()};
  r = try_mean(with_zero, nullptr, 3);
  CHECK(r.error().code == errc::zero_norm);
  CHECK(r.error().position == 2);
  const T neg[3] = {1, -1, 1}, nanw[3] = {1, 1, nan}, infw[3] = {inf, 1, 1}, zeros[3] = {0, 0, 0};
  r = try_mean(good, neg, 3);
  CHECK(r.error().code == errc::invalid_argument);
  CHECK(r.error().position == 1);
  CHECK(std::string(r.error().message).find("`weights`") != std::string::npos);
  CHECK(err(try_mean(good, nanw, 3)) == errc::non_finite);
  CHECK(err(try_mean(good, infw, 3)) == errc::non_finite);
  CHECK(err(try_mean(good, zeros, 3)) == errc::invalid_argument);
  CHECK(err(try_mean(std::vector<Q>(good, good + 3), std::vector<T>{1, 2})) == errc::invalid_argument);
  // success paths agree with the unchecked form
  const T w[3] = {1, 2, 0.5};
  CHECK(try_mean(good, w, 3).value() == mean(good, w, 3));
  CHECK(try_mean(std::vector<Q>(good, good + 3)).value() == mean(good, nullptr, 3));
  CHECK(try_mean(std::vector<Q>(good, good + 3), std::vector<T>(w, w + 3)).value() == mean(good, w, 3));
  // unchecked fallbacks
  CHECK(mean(good, nullptr, 0) == Q::identity());
  CHECK(mean(std::vector<Q>{}) == Q::identity());
  CHECK(mean(good, zeros, 3) == Q::identity());
  CHECK(mean(std::vector<Q>(good, good + 3), std::vector<T>{1}) == Q::identity());
  const Q good_and_zero[4] = {good[0], good[1], Q::zero(), good[2]};
  CHECK(mean(good_and_zero, nullptr, 4) == mean(good, nullptr, 3));  // zero skipped, bit-identical
  CHECK_FALSE(is_finite(mean(with_nan, nullptr, 3)));                // NaN propagates
  CHECK_FALSE(is_finite(mean(good, nanw, 3)));
}

// ============================ align (Wahba) ================================

TEMPLATE_TEST_CASE("align_vectors recovers a rotation exactly from noise-free data", "[align]", float, double) {
  using T = TestType;
  quatkit_test::rng g(31);
  LD worst = 0, worst_scaled = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q0 = g.unit_quaternion<T>();
    const int n = 2 + static_cast<int>(g.uniform() * 10);
    std::vector<vec3<T>> from, to;
    std::vector<T> w;
    for (int k = 0; k < n; ++k) {
      from.push_back(i % 4 < 2 ? g.unit_vector<T>() : g.vector<T>());
      to.push_back(rotate(q0, from.back()));
      w.push_back(static_cast<T>(g.uniform(0.1, 2)));
    }
    const quaternion<T> q = i % 2 ? align_vectors(from, to) : align_vectors(from, to, w);
    CHECK(q.w >= 0);
    // How well the data pins the rotation down: B = R F with F = Σ wᵢ fᵢfᵢᵀ, whose
    // eigenvalues are B's singular values; K's gap is 2(σ₂ + σ₃).
    mat3_ld f{};
    for (int k = 0; k < n; ++k) {
      const LD v[3] = {from[k].x, from[k].y, from[k].z};
      const LD wk = i % 2 ? LD(1) : LD(w[k]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) f.a[r][c] += wk * v[r] * v[c];
    }
    const std::array<LD, 3> sigma = sym3_eigenvalues(f);
    const LD condition = sigma[0] / (sigma[1] + sigma[2]);
    const LD e = sign_free_distance(q, q0);
    worst = std::fmax(worst, e / std::fmax(LD(1), condition));
    if (condition < 4) worst_scaled = std::fmax(worst_scaled, e);
  }
  std::printf("accuracy mean_align align-noise-free(condition<4) %s: %.3g\n", type_name<T>(), double(worst_scaled));
  std::printf("accuracy mean_align align-noise-free(error/condition) %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst_scaled <= eps<T>(8));
  CHECK(worst <= eps<T>(8));
}

TEMPLATE_TEST_CASE("align_vectors with noise: the polar factor of B, and a minimum of the cost", "[align][long_double_reference]", float, double) {
  using T = TestType;
  quatkit_test::rng g(32);
  LD worst_polar = 0;
  int used = 0;
  for (int i = 0; i < 1000; ++i) {
    const quaternion<T> q0 = g.unit_quaternion<T>();
    const int n = 3 + static_cast<int>(g.uniform() * 10);
    std::vector<vec3<T>> from, to;
    std::vector<T> w;
    for (int k = 0; k < n; ++k) {
      from.push_back(g.vector<T>(2));
      const vec3<T> noise{static_cast<T>(0.05 * g.normal()), static_cast<T>(0.05 * g.normal()), static_cast<T>(0.05 * g.normal())};
      to.push_back(rotate(q0, from.back()) + noise);
      w.push_back(static_cast<T>(g.uniform(0.1, 2)));
    }
    const quaternion<T> q = align_vectors(from, to, w);
    // independent: the rotation nearest to B (long double Newton polar iteration)
    const mat3_ld b = attitude_profile(from, to, w);
    if (det(b) > 0) {  // otherwise the polar factor is a reflection; the answer is U diag(1, 1, −1) Vᵀ
      const mat3_ld ref = polar(b);
      // error relative to what the data allows: ε·σ₁/(σ₂ + σ₃)
      worst_polar = std::fmax(worst_polar, max_abs_diff(matrix_ld(q), ref) / std::fmax(LD(1), condition_of(b, ref)));
      ++used;
    }
    // brute force: the truth and random nudges of the answer cost at least as much
    const LD c = wahba_cost(q, from, to, w);
    LD scale = 0;
    for (int k = 0; k < n; ++k) scale += LD(w[k]) * LD(squared_norm(from[k]));
    const LD slack = LD(1e-12) * scale;
    CHECK(c <= wahba_cost(q0, from, to, w) + slack);
    for (int k = 0; k < 6; ++k) {
      const quaternion<T> nudge = from_axis_angle(g.unit_vector<T>(), T(sizeof(T) == 4 ? 1e-3 : 1e-5));
      CHECK(c <= wahba_cost(nudge * q, from, to, w) + slack);
    }
  }
  REQUIRE(used > 900);
  std::printf("accuracy mean_align align-vs-polar(error/condition) %s: %.3g\n", type_name<T>(), double(worst_polar));
  CHECK(worst_polar <= eps<T>(8));
}

TEMPLATE_TEST_CASE("align_vectors maps `from` onto `to` (scipy's align_vectors(to, from))", "[align]", float, double) {
  using T = TestType;
  using V = vec3<T>;
  const std::vector<V> from{{1, 0, 0}, {0, 1, 0}}, to{{0, 1, 0}, {-1, 0, 0}};
  const quaternion<T> q = align_vectors(from, to);  // 90° about +z
  CHECK(approx_equal(q, quaternion<T>::from_wxyz(std::sqrt(T(0.5)), 0, 0, std::sqrt(T(0.5))), eps<T>(2)));
  const V r = rotate(q, from[0]);
  CHECK(std::fabs(r.y - 1) <= eps<T>(2));
}

TEMPLATE_TEST_CASE("align_vectors on one pair: the shortest arc", "[align][edge]", float, double) {
  using T = TestType;
  using V = vec3<T>;
  quatkit_test::rng g(33);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const V a = g.vector<T>(), b = g.vector<T>();
    const quaternion<T> q = align_vectors(&a, &b, nullptr, 1);
    // rotate(q, â) = b̂
    const LD na = std::sqrt(LD(a.x) * a.x + LD(a.y) * a.y + LD(a.z) * a.z), nb = std::sqrt(LD(b.x) * b.x + LD(b.y) * b.y + LD(b.z) * b.z);
    const mat3_ld r = matrix_ld(q);
    const LD ah[3] = {a.x / na, a.y / na, a.z / na}, bh[3] = {b.x / nb, b.y / nb, b.z / nb};
    for (int k = 0; k < 3; ++k) worst = std::fmax(worst, std::fabs(r.a[k][0] * ah[0] + r.a[k][1] * ah[1] + r.a[k][2] * ah[2] - bh[k]));
    // shortest: the angle is the angle between a and b, and the axis is along a × b
    const LD cx = ah[1] * bh[2] - ah[2] * bh[1], cy = ah[2] * bh[0] - ah[0] * bh[2], cz = ah[0] * bh[1] - ah[1] * bh[0];
    const LD between = std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), ah[0] * bh[0] + ah[1] * bh[1] + ah[2] * bh[2]);
    CHECK(std::fabs(2 * std::atan2(std::sqrt(LD(q.x) * q.x + LD(q.y) * q.y + LD(q.z) * q.z), LD(q.w)) - between) <= eps<T>(64));
  }
  std::printf("accuracy mean_align align-one-pair %s: %.3g\n", type_name<T>(), double(worst));
  CHECK(worst <= eps<T>(8));
  // parallel: the identity
  const V u{T(0.3), T(-0.4), T(1.2)};
  const V u3 = T(3) * u;
  CHECK(same_rotation(align_vectors(&u, &u3, nullptr, 1), quaternion<T>::identity(), eps<T>(2)));
  // anti-parallel: a 180° turn about an axis perpendicular to u (documented choice)
  const V mu = T(-2) * u;
  const quaternion<T> h = align_vectors(&u, &mu, nullptr, 1);
  CHECK(std::fabs(h.w) <= eps<T>(4));
  CHECK(std::fabs(dot(h.vector(), u)) <= eps<T>(8));
  const V back = rotate(h, u);
  CHECK(std::fabs(back.x + u.x) <= eps<T>(8));
  CHECK(std::fabs(back.z + u.z) <= eps<T>(8));
  const V ex{1, 0, 0}, mex{-1, 0, 0};
  CHECK(align_vectors(&ex, &mex, nullptr, 1) == quaternion<T>::from_wxyz(0, 0, 0, 1));  // about x × ŷ = ẑ
}

TEMPLATE_TEST_CASE("align_vectors on parallel sets and cancelling pairs", "[align][edge]", float, double) {
  using T = TestType;
  using V = vec3<T>;
  const V u{T(0.6), T(0), T(0.8)}, v{T(0), T(1), T(0)};
  const quaternion<T> single = align_vectors(&u, &v, nullptr, 1);
  // all parallel: only u → v is determined; the shortest arc, as for one pair
  const std::vector<V> from{u, T(2) * u, -u}, to{v, T(3) * v, T(-2) * v};
  CHECK(sign_free_distance(align_vectors(from, to), single) <= eps<T>(4));
  // mixed signs: net B = (1 − 3)·v uᵀ, so −u → v
  const std::vector<V> f2{u, T(-3) * u}, t2{v, v};
  const quaternion<T> q2 = align_vectors(f2, t2);
  const V r2 = rotate(q2, -u);
  CHECK(std::fabs(r2.y - 1) <= eps<T>(4));
  CHECK(sign_free_distance(q2, align_vectors(std::vector<V>{-u}, std::vector<V>{v})) <= eps<T>(4));
  // cancelling: u → v and −u → v, equal weights: every rotation costs the same; identity
  CHECK(align_vectors(std::vector<V>{u, -u}, std::vector<V>{v, v}) == quaternion<T>::identity());
  REQUIRE(try_align_vectors(std::vector<V>{u, -u}, std::vector<V>{v, v}).has_value());
}

TEMPLATE_TEST_CASE("align_vectors weights, zero vectors, scale", "[align]", float, double) {
  using T = TestType;
  using V = vec3<T>;
  quatkit_test::rng g(34);
  for (int i = 0; i < 500; ++i) {
    const quaternion<T> q0 = g.unit_quaternion<T>(), q1 = g.unit_quaternion<T>();
    // two inconsistent groups: weights decide
    std::vector<V> from, to;
    for (int k = 0; k < 4; ++k) {
      from.push_back(g.vector<T>());
      to.push_back(rotate(k < 3 ? q0 : q1, from.back()));
    }
    const std::vector<T> only_first{1, 1, 1, 0};
    CHECK(sign_free_distance(align_vectors(from, to, only_first), q0) <= eps<T>(16));
    CHECK(align_vectors(from, to, only_first) ==
          align_vectors(std::vector<V>(from.begin(), from.begin() + 3), std::vector<V>(to.begin(), to.begin() + 3)));
    // a general weighting matches the long-double polar factor of the weighted B
    const std::vector<T> w{T(0.2), T(3), T(1), T(0.7)};
    const mat3_ld bw = attitude_profile(from, to, w);
    const quaternion<T> qw = align_vectors(from, to, w);
    if (det(bw) > 0) {
      const mat3_ld ref = polar(bw);
      CHECK(max_abs_diff(matrix_ld(qw), ref) <= eps<T>(8) * std::fmax(LD(1), condition_of(bw, ref)));
    }
    // det B < 0 happens often here; the answer is then not the polar factor, but still
    // the maximum of qᵀKq on the sphere — and every local maximum of that quadratic
    // form is global, so beating all nearby rotations proves it.
    const LD cw = wahba_cost(qw, from, to, w);
    LD sw = 0;
    for (std::size_t k = 0; k < from.size(); ++k) sw += LD(w[k]) * LD(squared_norm(from[k]));
    for (int k = 0; k < 4; ++k) {
      const quaternion<T> nudge = from_axis_angle(g.unit_vector<T>(), T(sizeof(T) == 4 ? 1e-3 : 1e-5));
      CHECK(cw <= wahba_cost(nudge * qw, from, to, w) + LD(1e-12) * sw);
    }
    // zero vectors are ignored: bit-identical
    std::vector<V> fz = from, tz = to;
    fz.push_back(V{0, 0, 0});
    tz.push_back(g.vector<T>());
    fz.insert(fz.begin(), g.vector<T>());
    tz.insert(tz.begin(), V{0, 0, 0});
    CHECK(align_vectors(fz, tz) == align_vectors(from, to));
    // power-of-two scales of either set: bit-identical; huge and tiny: same rotation
    std::vector<V> f2 = from, thuge = to, ttiny = to;
    for (auto& x : f2) x = T(4) * x;
    const T big = std::ldexp(T(1), std::numeric_limits<T>::max_exponent - 8);
    const T small = std::ldexp(T(1), std::numeric_limits<T>::min_exponent + 30);
    for (auto& x : thuge) x = big * x;
    for (auto& x : ttiny) x = small * x;
    CHECK(align_vectors(f2, to) == align_vectors(from, to));
    CHECK(align_vectors(from, thuge) == align_vectors(from, to));
    CHECK(align_vectors(from, ttiny) == align_vectors(from, to));
  }
}

TEMPLATE_TEST_CASE("try_align_vectors reports each error; align_vectors falls back", "[align][edge]", float, double) {
  using T = TestType;
  using V = vec3<T>;
  using Q = quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const V from[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, to[3] = {{0, 1, 0}, {-1, 0, 0}, {0, 0, 1}};
  CHECK(try_align_vectors(from, to, nullptr, 0).error().code == errc::empty_input);
  CHECK(try_align_vectors(static_cast<const V*>(nullptr), to, nullptr, 3).error().code == errc::invalid_argument);
  CHECK(try_align_vectors(from, static_cast<const V*>(nullptr), nullptr, 3).error().code == errc::invalid_argument);
  const V bad[3] = {{1, 0, 0}, {0, nan, 0}, {0, 0, 1}};
  auto r = try_align_vectors(bad, to, nullptr, 3);
  REQUIRE_FALSE(r.has_value());
  CHECK(r.error().code == errc::non_finite);
  CHECK(r.error().position == 1);
  CHECK(std::string(r.error().message).find("`from`") != std::string::npos);
  const V bad_to[3] = {{1, 0, 0}, {0, 1, 0}, {inf, 0, 1}};
  r = try_align_vectors(from, bad_to, nullptr, 3);
  CHECK(r.error().code == errc::non_finite);
  CHECK(r.error().position == 2);
  CHECK(std::string(r.error().message).find("`to`") != std::string::npos);
  const T neg[3] = {1, 1, -0.5}, nanw[3] = {nan, 1, 1}, zeros[3] = {0, 0, 0};
  r = try_align_vectors(from, to, neg, 3);
  CHECK(r.error().code == errc::invalid_argument);
  CHECK(r.error().position == 2);
  CHECK(try_align_vectors(from, to, nanw, 3).error().code == errc::non_finite);
  CHECK(try_align_vectors(from, to, zeros, 3).error().code == errc::invalid_argument);
  const V z[2] = {{0, 0, 0}, {1, 2, 3}}, z2[2] = {{4, 5, 6}, {0, 0, 0}};
  CHECK(try_align_vectors(z, z2, nullptr, 2).error().code == errc::zero_norm);  // every pair has a zero vector
  CHECK(try_align_vectors(std::vector<V>(from, from + 3), std::vector<V>(to, to + 2)).error().code == errc::invalid_argument);
  CHECK(try_align_vectors(std::vector<V>(from, from + 3), std::vector<V>(to, to + 3), std::vector<T>{1, 1}).error().code ==
        errc::invalid_argument);
  // success: the same as unchecked
  const T w[3] = {1, 2, 3};
  CHECK(try_align_vectors(from, to, w, 3).value() == align_vectors(from, to, w, 3));
  CHECK(try_align_vectors(std::vector<V>(from, from + 3), std::vector<V>(to, to + 3)).value() == align_vectors(from, to, nullptr, 3));
  // fallbacks
  CHECK(align_vectors(from, to, nullptr, 0) == Q::identity());
  CHECK(align_vectors(z, z2, nullptr, 2) == Q::identity());
  CHECK(align_vectors(from, to, zeros, 3) == Q::identity());
  CHECK(align_vectors(std::vector<V>(from, from + 3), std::vector<V>(to, to + 2)) == Q::identity());
  CHECK_FALSE(is_finite(align_vectors(bad, to, nullptr, 3)));  // NaN propagates
}

TEMPLATE_TEST_CASE("align_vectors: the scale comes from the pairs that take part", "[align][edge]", float, double) {
  // Found by tests/fuzz/fuzz_mean_align.  (1) A skipped pair (zero weight,
  // or negative in the unchecked form) with huge vectors set the prescaling
  // and flushed the used tiny pair to zero.  (2) A large `from` meeting only small `to`s made B so small
  // that the rank-one branch's squared norms underflowed to 0 (NaN result).
  using T = TestType;
  using V = vec3<T>;
  const T big = std::numeric_limits<T>::max() / 4, small = std::numeric_limits<T>::min() * 64;
  const quaternion<T> quarter_z = quaternion<T>::from_wxyz(std::sqrt(T(0.5)), 0, 0, std::sqrt(T(0.5)));  // x → y
  {
    const V from[2] = {{big, big, 0}, {small, 0, 0}};
    const V to[2] = {{0, 0, big}, {0, small, 0}};
    const T zero_weight[2] = {0, 1}, negative_weight[2] = {-1, 1};
    const auto r = try_align_vectors(from, to, zero_weight, 2);
    REQUIRE(r.has_value());
    CHECK(sign_free_distance(*r, quarter_z) <= eps<T>(4));
    CHECK(sign_free_distance(align_vectors(from, to, negative_weight, 2), quarter_z) <= eps<T>(4));
  }
  {
    const V from[2] = {{1, 0, 0}, {small, 0, 0}};
    const V to[2] = {{0, small, 0}, {0, 1, 0}};
    const quaternion<T> q = align_vectors(from, to, static_cast<const T*>(nullptr), 2);
    CHECK(is_unit(q));
    CHECK(sign_free_distance(q, quarter_z) <= eps<T>(4));
  }
}
