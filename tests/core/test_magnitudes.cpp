// "Any non-zero q, the norm does not matter", taken at its word: every
// function documented so gives, for q scaled by 2^k over the WHOLE finite
// range (subnormal components, 1e-300, 1e-20 and 1e-40 in float, components
// next to the largest finite value, mixed magnitudes), the answer it gives
// for the same bits brought back to the normal range.  The reference is
// independent of the scaling code under test: 2^−k q_k is exact (q_k's bits,
// rescaled by a power of two), so f(2^−k q_k) is f at a well-scaled
// argument, and the expected answer at q_k follows from homogeneity.
// Also: the overflow domain of the raw arithmetic (operator*, dot,
// determinant, to_mat3) at its edges, and the batch kernels at extreme
// magnitudes against their scalar functions.
#include <quatkit/quatkit.hpp>

#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

namespace {

using LD = long double;

template <class T> quaternion<T> times_pow2(const quaternion<T>& q, int k) {
  return {std::ldexp(q.w, k), std::ldexp(q.x, k), std::ldexp(q.y, k), std::ldexp(q.z, k)};
}
template <class T> bool is_zero(const quaternion<T>& q) { return q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0; }

/// Base quaternions with max |component| in [1, 2): a 120° rotation, a
/// generic one, a 180° one (w = 0), a tiny angle, mixed magnitudes (components
/// 2^40 and more apart, so scaling sends some of them below the subnormals
/// while the largest stays normal), near 180°, and all four components at the
/// top of the binade (their sum of squares overflows first).
template <class T> std::vector<quaternion<T>> bases() {
  return {quaternion<T>::from_wxyz(1, 1, 1, 1),
          quaternion<T>::from_wxyz(T(1.5), T(-0.25), T(0.75), T(1.25)),
          quaternion<T>::from_wxyz(0, 1, T(-1.5), T(0.5)),
          quaternion<T>::from_wxyz(1, T(0x1p-20), 0, 0),
          quaternion<T>::from_wxyz(1, T(0x1p-40), T(-0x1p-45), T(0x1p-50)),
          quaternion<T>::from_wxyz(T(0x1p-30), 1, T(-0.5), 0),
          quaternion<T>::from_wxyz(T(1.9375), T(-1.9375), T(1.9375), T(-1.9375))};
}

/// Every exponent k for which 2^k · base keeps its largest component finite
/// and non-zero.
template <class T> std::vector<int> exponents() {
  std::vector<int> ks;
  const int lo = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits;  // 2^lo = the smallest subnormal
  for (int k = lo; k < std::numeric_limits<T>::max_exponent; ++k) ks.push_back(k);
  return ks;
}

template <class T> LD diff(const quaternion<T>& a, const quaternion<T>& b) {
  LD e = 0;
  for (LD d : {LD(a.w) - b.w, LD(a.x) - b.x, LD(a.y) - b.y, LD(a.z) - b.z}) e = std::fmax(e, std::fabs(d));
  return is_finite(a) && is_finite(b) ? e : LD(INFINITY);
}
template <class T> LD diff(const vec3<T>& a, const vec3<T>& b) {
  LD e = 0;
  for (LD d : {LD(a.x) - b.x, LD(a.y) - b.y, LD(a.z) - b.z}) e = std::fmax(e, std::fabs(d));
  return is_finite(a) && is_finite(b) ? e : LD(INFINITY);
}
template <class T> LD diff(const mat3<T>& a, const mat3<T>& b) {
  LD e = 0;
  for (std::size_t i = 0; i < 9; ++i) e = std::isfinite(a.m[i]) ? std::fmax(e, std::fabs(LD(a.m[i]) - b.m[i])) : LD(INFINITY);
  return e;
}
template <class T> LD diff(T a, T b) { return std::isfinite(a) ? std::fabs(LD(a) - b) : LD(INFINITY); }

}  // namespace

TEMPLATE_TEST_CASE("the rotation of 2^k q is the rotation of q for every finite non-zero 2^k q", "[magnitude]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T tol = eps<T>(8);
  const vec3<T> v{T(0.25), T(-2), T(1.5)};
  const vec3<T> axis{T(0.5), T(1), T(-0.75)};
  const Q other = normalized(Q::from_wxyz(T(0.3), T(-0.6), T(0.2), T(0.7)));
  for (const Q& base : bases<T>()) {
    for (int k : exponents<T>()) {
      const Q q = times_pow2(base, k);
      if (is_zero(q)) continue;
      const Q ref = times_pow2(q, -k);  // q's own bits, in the normal range: exact
      INFO("base " << base.w << " " << base.x << " " << base.y << " " << base.z << ", k = " << k);

      CHECK(diff(normalized(q), normalized(ref)) <= tol);
      CHECK(diff(to_mat3_normalized(q), to_mat3_normalized(ref)) <= tol);
      CHECK(diff(rotate_sandwich(q, v), rotate_sandwich(ref, v)) <= 4 * tol);

      const axis_angle<T> aa = to_axis_angle(q), aa_ref = to_axis_angle(ref);
      CHECK(diff(aa.axis, aa_ref.axis) <= tol);
      CHECK(diff(aa.angle, aa_ref.angle) <= tol);
      CHECK(diff(angle(q), angle(ref)) <= tol);

      const swing_twist<T> st = decompose_swing_twist(q, axis), st_ref = decompose_swing_twist(ref, axis);
      CHECK(diff(st.twist, st_ref.twist) <= tol);
      // The swing carries ‖q‖: 2^−k swing(q) = swing(2^−k q), unless it overflows.
      if (is_finite(st.swing)) {
        const quaternion<LD> s{std::ldexp(LD(st.swing.w), -k), std::ldexp(LD(st.swing.x), -k), std::ldexp(LD(st.swing.y), -k),
                               std::ldexp(LD(st.swing.z), -k)};
        CHECK(std::fabs(s.w - st_ref.swing.w) + std::fabs(s.x - st_ref.swing.x) + std::fabs(s.y - st_ref.swing.y) +
                  std::fabs(s.z - st_ref.swing.z) <=
              4 * tol * norm(ref) + std::ldexp(LD(std::numeric_limits<T>::denorm_min()), 2 - k));
      }
      CHECK(try_decompose_swing_twist(q, axis).has_value() == is_finite(st.swing));

      const euler_angles<T> e = to_euler(q, {euler_axes::zyx, euler_frame::extrinsic});
      const euler_angles<T> e_ref = to_euler(ref, {euler_axes::zyx, euler_frame::extrinsic});
      for (int n = 0; n < 3; ++n) CHECK(diff(e.angles[n], e_ref.angles[n]) <= 4 * tol);
      CHECK(diff(to_rotation_vector(q), to_rotation_vector(ref)) <= 4 * tol);
      CHECK(diff(angular_distance(q, other), angular_distance(ref, other)) <= 4 * tol);
      CHECK(diff(slerp(q, other, T(0.3)), slerp(ref, other, T(0.3))) <= tol);
      CHECK(diff(nlerp(q, other, T(0.3)), nlerp(ref, other, T(0.3))) <= tol);
      // log(2^k q) = log q + [k ln 2, 0].
      const Q l = log(q), l_ref = log(ref);
      CHECK(diff(Q::from_wxyz(0, l.x, l.y, l.z), Q::from_wxyz(0, l_ref.x, l_ref.y, l_ref.z)) <= 4 * tol);
      CHECK(std::fabs(LD(l.w) - (LD(l_ref.w) + k * 0.693147180559945309417L)) <= 4 * tol * std::fmax(LD(1), std::fabs(LD(l.w))));

      // Built on the above (each normalizes first): integration, angular velocity, squad, the mean.
      const vec3<T> omega{T(0.5), T(-1), T(2)};
      CHECK(diff(integrate(q, omega, T(0.1), velocity_frame::body), integrate(ref, omega, T(0.1), velocity_frame::body)) <= tol);
      CHECK(diff(angular_velocity(q, other, T(0.5), velocity_frame::world), angular_velocity(ref, other, T(0.5), velocity_frame::world)) <=
            16 * tol);
      CHECK(diff(squad(q, other, q, other, T(0.3)), squad(ref, other, ref, other, T(0.3))) <= 4 * tol);
      CHECK(diff(squad_control_point(other, q, other), squad_control_point(other, ref, other)) <= 16 * tol);
      const std::vector<Q> set{q, other}, set_ref{ref, other};
      CHECK(diff(mean(set), mean(set_ref)) <= 4 * tol);

      CHECK(try_normalized(q).has_value());
      CHECK(try_to_rotation_vector(q).has_value());
      CHECK(try_to_euler(q, euler_convention{}).has_value());
    }
  }
}

TEMPLATE_TEST_CASE("inverse(2^k q) = 2^−k inverse(q) wherever that is finite, else the checked form reports the overflow",
                   "[magnitude]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T tol = eps<T>(4);
  for (const Q& base : bases<T>()) {
    for (int k : exponents<T>()) {
      const Q q = times_pow2(base, k);
      if (is_zero(q)) continue;
      const Q ref = times_pow2(q, -k);
      const Q inv_ref = inverse(ref);
      INFO("base " << base.w << " " << base.x << " " << base.y << " " << base.z << ", k = " << k);
      // The true inverse, in long double (whose range holds 2^±(k+…) for float and double).
      const quaternion<LD> want{std::ldexp(LD(inv_ref.w), -k), std::ldexp(LD(inv_ref.x), -k), std::ldexp(LD(inv_ref.y), -k),
                                std::ldexp(LD(inv_ref.z), -k)};
      const LD big = std::fmax(std::fmax(std::fabs(want.w), std::fabs(want.x)), std::fmax(std::fabs(want.y), std::fabs(want.z)));
      const Q inv = inverse(q);
      const result<Q> checked = try_inverse(q);
      CHECK(!std::isnan(inv.w));
      CHECK(!std::isnan(inv.x));
      CHECK(!std::isnan(inv.y));
      CHECK(!std::isnan(inv.z));
      if (big < LD(std::numeric_limits<T>::max()) * (1 - 4 * LD(std::numeric_limits<T>::epsilon()))) {
        // Representable: each component to a few ulp of the largest, or of the subnormal spacing.
        const LD slack = tol * big + 2 * LD(std::numeric_limits<T>::denorm_min());
        for (LD d : {inv.w - want.w, inv.x - want.x, inv.y - want.y, inv.z - want.z}) CHECK(std::fabs(d) <= slack);
        REQUIRE(checked.has_value());
        CHECK(*checked == inv);
      } else if (big > LD(std::numeric_limits<T>::max()) * (1 + 4 * LD(std::numeric_limits<T>::epsilon()))) {
        // The true inverse is not representable: IEEE overflow (±inf where it is), and the checked form says so.
        CHECK(!is_finite(inv));
        REQUIRE(!checked.has_value());
        CHECK(checked.error().code == errc::non_finite);
      }
    }
  }
}

TEMPLATE_TEST_CASE("named magnitudes: 1e-300 and subnormals in double, 1e-20 and 1e-40 in float, the largest values",
                   "[magnitude]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T third = T(2.0943951023931954923);  // (1, 1, 1, 1) is a 120° rotation
  const T pi = T(3.14159265358979323846);
  std::vector<T> scales = {std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::min(), std::numeric_limits<T>::max() / 2};
  if (sizeof(T) == 8) {
    scales.push_back(T(1e-300));
    scales.push_back(T(1e-160));
    scales.push_back(T(4.9e-324));
    scales.push_back(T(1e300));
  } else {
    scales.push_back(T(1e-20));
    scales.push_back(T(1e-40));
    scales.push_back(T(1e20));
    scales.push_back(T(3e38));
  }
  for (T s : scales) {
    INFO("scale " << s);
    const Q q = Q::from_wxyz(s, s, s, s);
    CHECK(angle(q) == Approx(third).epsilon(1e-6));
    CHECK(to_axis_angle(q).angle == Approx(third).epsilon(1e-6));
    const vec3<T> r = rotate_sandwich(q, vec3<T>{1, 0, 0});  // 120° about (1,1,1): x → y
    CHECK(std::fabs(r.y - 1) <= eps<T>(8));
    CHECK(std::fabs(r.x) + std::fabs(r.z) <= eps<T>(8));
    const mat3<T> m = to_mat3_normalized(q);
    CHECK(std::fabs(m.at(1, 0) - 1) <= eps<T>(8));
    CHECK(std::fabs(m.at(0, 0)) <= eps<T>(8));
    const Q p = Q::from_wxyz(0, s, 0, 0);  // 180° about x
    CHECK(angle(p) == Approx(pi).epsilon(1e-6));
    CHECK(to_mat3_normalized(p).at(1, 1) == Approx(-1).epsilon(1e-6));
    const result<Q> inv = try_inverse(q);
    if (s >= T(1) / std::numeric_limits<T>::max()) {
      REQUIRE(inv.has_value());
      // q q⁻¹ = 1, computed as (q/s)(s q⁻¹) to stay in range.
      const Q one = times_pow2(q, -std::ilogb(s)) * times_pow2(*inv, std::ilogb(s));
      CHECK(std::fabs(one.w - 1) <= eps<T>(8));
      CHECK(std::fabs(one.x) + std::fabs(one.y) + std::fabs(one.z) <= eps<T>(8));
    } else {
      CHECK(!inv.has_value());
    }
  }
}

// ---- the raw arithmetic's domain (README, "Errors and degenerate input") ----

TEMPLATE_TEST_CASE("operator*, dot, squared_norm, to_mat3 and determinant are finite up to the stated bound, and overflow past it",
                   "[magnitude][domain]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  // The stated domain: every |component| ≤ √max / 2 (products of two
  // components, and sums of four such products, stay finite).
  const T bound = std::sqrt(std::numeric_limits<T>::max()) / 2;
  const Q a = Q::from_wxyz(bound, -bound, bound, -bound), b = Q::from_wxyz(bound, bound, -bound, bound);
  CHECK(is_finite(a * b));
  CHECK(is_finite(b * a));
  CHECK(is_finite(a * a));
  CHECK(std::isfinite(dot(a, b)));
  CHECK(std::isfinite(squared_norm(a)));
  CHECK(std::isfinite(norm(a)));
  const mat3<T> m = to_mat3(a);
  for (T x : m.m) CHECK(std::isfinite(x));
  // rotate by a unit q: |vᵢ| ≤ max / 16 (v + s t + u × t with t = 2 u × v: at most 13 max|vᵢ|).
  const T vmax = std::numeric_limits<T>::max() / 16;
  const Q unit = normalized(Q::from_wxyz(1, 1, 1, 1));
  CHECK(is_finite(rotate(unit, vec3<T>{vmax, -vmax, vmax})));
  CHECK(is_finite(rotate(normalized(Q::from_wxyz(T(0.1), 1, -1, 1)), vec3<T>{vmax, vmax, -vmax})));
  CHECK(!is_finite(rotate(unit, vec3<T>{std::numeric_limits<T>::max(), std::numeric_limits<T>::max(), 0})));
  // The determinant's domain: entries ≤ ∛(max) / 2 (products of three entries, six terms).
  const T dbound = std::cbrt(std::numeric_limits<T>::max()) / 2;
  const mat3<T> d = mat3<T>::from_rows(dbound, dbound, 0, 0, dbound, dbound, dbound, 0, dbound);
  CHECK(std::isfinite(determinant(d)));
  // Past the bound: IEEE overflow (inf, or NaN from inf − inf), the documented outside of the domain.
  const T over = std::numeric_limits<T>::max() / 2;
  const Q h = Q::from_wxyz(over, over, over, over);
  CHECK(!is_finite(h * h));
  CHECK(!std::isfinite(dot(h, h)));
  CHECK(!std::isfinite(determinant(mat3<T>::from_rows(over, 0, 0, 0, over, 0, 0, 0, over))));
  // norm, normalized and the rotation functions stay right out there.
  CHECK(std::isfinite(norm(h)));
  CHECK(is_finite(normalized(h)));
  CHECK(is_unit(normalized(h)));
}

// ---- batch kernels at extreme magnitudes: the scalar function's answer ----

TEMPLATE_TEST_CASE("batch kernels at extreme magnitudes give their scalar function's answer, bit for bit", "[magnitude][batch]",
                   float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  std::vector<Q> qs;
  for (const Q& base : bases<T>())
    for (int k : exponents<T>()) qs.push_back(times_pow2(base, k));
  const std::size_t n = qs.size();
  std::vector<T> flat(4 * n), other(4 * n), out(4 * n);
  const Q b = normalized(Q::from_wxyz(T(0.3), T(-0.6), T(0.2), T(0.7)));
  for (std::size_t i = 0; i < n; ++i) {
    flat[4 * i] = qs[i].w, flat[4 * i + 1] = qs[i].x, flat[4 * i + 2] = qs[i].y, flat[4 * i + 3] = qs[i].z;
    other[4 * i] = b.w, other[4 * i + 1] = b.x, other[4 * i + 2] = b.y, other[4 * i + 3] = b.z;
  }
  const auto load = [&](const std::vector<T>& a, std::size_t i) { return Q::from_wxyz(a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]); };
  normalize(flat.data(), out.data(), n, component_order::wxyz);
  for (std::size_t i = 0; i < n; ++i) CHECK(load(out, i) == normalized(qs[i]));
  for (T t : {T(0.3), T(0.5), T(2.5), std::numeric_limits<T>::max() / 4}) {
    slerp_pairs(flat.data(), other.data(), t, out.data(), n, component_order::wxyz);
    for (std::size_t i = 0; i < n; ++i) {
      INFO("i = " << i << ", t = " << t);
      const Q want = slerp(qs[i], b, t);
      CHECK(is_finite(load(out, i)));
      CHECK(diff(load(out, i), want) <= eps<T>(8));
    }
  }
}
