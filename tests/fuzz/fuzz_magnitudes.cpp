// Fuzz target: "any non-zero q, the norm does not matter", at every
// magnitude.  A decoded quaternion is scaled by 2^k for a fuzzed k (over
// the whole exponent range and past it), float and double.
// Invariants, for every finite non-zero scaled q:
//   - no unchecked function documented for any non-zero q returns NaN, and
//     their checked forms succeed (try_inverse: unless q⁻¹ overflows);
//   - each gives what it gives for r = 2^−e q (max |rᵢ| in [1, 2)), to a few
//     ulp, wherever that scaling is exact (the rotation is the same;
//     inverse and swing scale back by 2^−e and 2^e, log's w by e ln 2);
//   - the batch normalize and slerp_pairs give the scalar results.
#include <vector>

#include "fuzz_bytes.hpp"

namespace {

using LD = long double;

template <class T> quatkit::quaternion<T> times_pow2(const quatkit::quaternion<T>& q, int k) {
  return {std::ldexp(q.w, k), std::ldexp(q.x, k), std::ldexp(q.y, k), std::ldexp(q.z, k)};
}
template <class T> bool is_zero(const quatkit::quaternion<T>& q) { return q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0; }
template <class T> bool no_nan(const quatkit::quaternion<T>& q) {
  return !std::isnan(q.w) && !std::isnan(q.x) && !std::isnan(q.y) && !std::isnan(q.z);
}
template <class T> LD dist(const quatkit::quaternion<T>& a, const quatkit::quaternion<T>& b) {
  if (!quatkit::is_finite(a) || !quatkit::is_finite(b)) return LD(INFINITY);
  return std::fmax(std::fmax(std::fabs(LD(a.w) - b.w), std::fabs(LD(a.x) - b.x)), std::fmax(std::fabs(LD(a.y) - b.y), std::fabs(LD(a.z) - b.z)));
}
template <class T> LD dist(const quatkit::vec3<T>& a, const quatkit::vec3<T>& b) {
  if (!quatkit::is_finite(a) || !quatkit::is_finite(b)) return LD(INFINITY);
  return std::fmax(std::fmax(std::fabs(LD(a.x) - b.x), std::fabs(LD(a.y) - b.y)), std::fabs(LD(a.z) - b.z));
}
template <class T> LD dist(const quatkit::mat3<T>& a, const quatkit::mat3<T>& b) {
  LD e = 0;
  for (std::size_t i = 0; i < 9; ++i) e = std::isfinite(a.m[i]) && std::isfinite(b.m[i]) ? std::fmax(e, std::fabs(LD(a.m[i]) - b.m[i])) : LD(INFINITY);
  return e;
}

/// `got` is slerp(x, b, 0.3) on the shortest arc, to tol — or on the other arc where dot(x̂, b)
/// is within rounding of 0: both are then 180°, and which one a sign test picks depends on
/// rounding (documented for slerp_pairs in batch.hpp; also 2^k x against x).
template <class T>
bool slerp_matches(const quatkit::quaternion<T>& got, const quatkit::quaternion<T>& x, const quatkit::quaternion<T>& b, T tol) {
  if (dist(got, quatkit::slerp(x, b, T(0.3))) <= tol) return true;
  if (!(std::fabs(quatkit::dot(quatkit::normalized(x), b)) <= 4 * tol)) return false;
  return std::fmin(dist(got, quatkit::slerp(x, b, T(0.3), quatkit::arc::as_given)),
                   dist(got, quatkit::slerp(x, -b, T(0.3), quatkit::arc::as_given))) <= tol;
}

template <class T> void check(fuzz::fuzz_reader& in) {
  using Q = quatkit::quaternion<T>;
  const Q q = in.scaled_quat<T>();
  if (!quatkit::is_finite(q) || is_zero(q)) return;
  const int e = quatkit::detail::binade_exponent(q);
  const Q r = times_pow2(q, -e);
  const bool exact = times_pow2(r, e) == q;  // no component of q below r's subnormals
  const T tol = 16 * std::numeric_limits<T>::epsilon();
  const quatkit::vec3<T> v{T(0.6), T(-0.8), 0}, axis{T(0.5), T(1), T(-0.75)};
  const Q other = quatkit::normalized(Q::from_wxyz(T(0.3), T(-0.6), T(0.2), T(0.7)));

  const Q n = quatkit::normalized(q);
  FUZZ_CHECK(fuzz::unit(n, tol));
  FUZZ_CHECK(quatkit::try_normalized(q).has_value());
  const quatkit::mat3<T> m = quatkit::to_mat3_normalized(q);
  FUZZ_CHECK(quatkit::is_rotation(m, T(8) * tol));
  const quatkit::vec3<T> rv = quatkit::rotate_sandwich(q, v);
  FUZZ_CHECK(quatkit::is_finite(rv) && std::fabs(quatkit::norm(rv) - 1) <= tol);
  const quatkit::axis_angle<T> aa = quatkit::to_axis_angle(q);
  FUZZ_CHECK(quatkit::is_finite(aa.axis) && std::isfinite(aa.angle));
  FUZZ_CHECK(std::isfinite(quatkit::angle(q)));
  const quatkit::swing_twist<T> st = quatkit::decompose_swing_twist(q, axis);
  FUZZ_CHECK(no_nan(st.swing) && fuzz::unit(st.twist, tol));
  FUZZ_CHECK(quatkit::try_decompose_swing_twist(q, axis).has_value() == quatkit::is_finite(st.swing));
  const Q inv = quatkit::inverse(q);
  FUZZ_CHECK(no_nan(inv));
  const quatkit::result<Q> try_inv = quatkit::try_inverse(q);
  FUZZ_CHECK(try_inv.has_value() == quatkit::is_finite(inv));
  if (try_inv) FUZZ_CHECK(*try_inv == inv);
  const quatkit::euler_angles<T> eu = quatkit::to_euler(q, {quatkit::euler_axes::zyx, quatkit::euler_frame::extrinsic});
  FUZZ_CHECK(std::isfinite(eu.angles[0]) && std::isfinite(eu.angles[1]) && std::isfinite(eu.angles[2]));
  FUZZ_CHECK(quatkit::is_finite(quatkit::to_rotation_vector(q)));
  FUZZ_CHECK(quatkit::is_finite(quatkit::log(q)));

  // The batch kernels: the scalar answers.
  std::vector<T> a{q.w, q.x, q.y, q.z}, b{other.w, other.x, other.y, other.z}, out(4);
  quatkit::normalize(a.data(), out.data(), 1, quatkit::component_order::wxyz);
  FUZZ_CHECK(fuzz::same_value(Q::from_wxyz(out[0], out[1], out[2], out[3]), n));
  quatkit::slerp_pairs(a.data(), b.data(), T(0.3), out.data(), 1, quatkit::component_order::wxyz);
  FUZZ_CHECK(slerp_matches(Q::from_wxyz(out[0], out[1], out[2], out[3]), q, other, tol));

  if (!exact) return;
  // The same rotation as r: to a few ulp.
  FUZZ_CHECK(dist(m, quatkit::to_mat3_normalized(r)) <= tol);
  FUZZ_CHECK(dist(rv, quatkit::rotate_sandwich(r, v)) <= tol);
  const quatkit::axis_angle<T> aa_r = quatkit::to_axis_angle(r);
  FUZZ_CHECK(dist(aa.axis, aa_r.axis) <= tol && std::fabs(LD(aa.angle) - aa_r.angle) <= tol);
  FUZZ_CHECK(std::fabs(LD(quatkit::angle(q)) - quatkit::angle(r)) <= tol);
  FUZZ_CHECK(dist(st.twist, quatkit::decompose_swing_twist(r, axis).twist) <= tol);
  FUZZ_CHECK(std::fabs(LD(quatkit::angular_distance(q, other)) - quatkit::angular_distance(r, other)) <= 4 * tol);
  // At θ = π, r and −r are the same rotation, and the sign follows w's (canonical form): a w
  // that is tiny next to the other components may round to 0 in one scaling and not the other.
  const quatkit::vec3<T> rq = quatkit::to_rotation_vector(q), rr = quatkit::to_rotation_vector(r);
  FUZZ_CHECK(std::fmin(dist(rq, rr), dist(rq, -rr)) <= 4 * tol);
  FUZZ_CHECK(slerp_matches(quatkit::slerp(q, other, T(0.3)), r, other, tol));
  const Q l = quatkit::log(q), l_r = quatkit::log(r);
  FUZZ_CHECK(std::fabs(LD(l.w) - (LD(l_r.w) + e * 0.693147180559945309417L)) <= tol * std::fmax(LD(1), std::fabs(LD(l.w))));
  // q⁻¹ = 2^−e r⁻¹, where representable (a few ulp of its largest component, or the subnormal spacing).
  const Q inv_r = quatkit::inverse(r);
  const LD want[4] = {std::ldexp(LD(inv_r.w), -e), std::ldexp(LD(inv_r.x), -e), std::ldexp(LD(inv_r.y), -e), std::ldexp(LD(inv_r.z), -e)};
  const LD big = std::fmax(std::fmax(std::fabs(want[0]), std::fabs(want[1])), std::fmax(std::fabs(want[2]), std::fabs(want[3])));
  if (big < LD(std::numeric_limits<T>::max()) / 2) {
    const LD slack = tol * big + 2 * LD(std::numeric_limits<T>::denorm_min());
    const T got[4] = {inv.w, inv.x, inv.y, inv.z};
    for (int i = 0; i < 4; ++i) FUZZ_CHECK(std::fabs(got[i] - want[i]) <= slack);
  }
}

}  // namespace

FUZZ_DOUBLE_THEN_FLOAT(check)
