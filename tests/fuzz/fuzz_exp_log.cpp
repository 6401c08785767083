// Fuzz target: slerp, nlerp, pow, log, exp and the rotation vector on
// arbitrary bit patterns, float and double.
// Invariants: every checked form either reports the documented error or
// returns a finite value; slerp/nlerp/from_rotation_vector give unit
// quaternions; exp(log q) = q and the rotation vector round-trips to the
// same rotation; pow(q, 1) = q and pow(q, 0) = 1 exactly; the unchecked
// forms stay finite for finite input.
#include "fuzz_bytes.hpp"

namespace {

using quatkit::errc;

template <class T> bool is_zero(const quatkit::quaternion<T>& q) { return q.w == 0 && q.x == 0 && q.y == 0 && q.z == 0; }

template <class T> void check(fuzz::fuzz_reader& in) {
  const T eps = std::numeric_limits<T>::epsilon();
  const quatkit::quaternion<T> a = in.scaled_quat<T>(), b = in.scaled_quat<T>();  // each times 2^k, k fuzzed
  const T t = in.number<T>();
  const quatkit::vec3<T> r = in.vec<T>();
  const quatkit::arc which = static_cast<quatkit::arc>(in.below(3));
  const bool finite = quatkit::is_finite(a) && quatkit::is_finite(b) && std::isfinite(t);
  const bool nonzero = !is_zero(a) && !is_zero(b);

  for (const auto& s : {quatkit::try_slerp(a, b, t, which), quatkit::try_nlerp(a, b, t, which)}) {
    if (!finite) {
      FUZZ_CHECK(!s && s.error().code == errc::non_finite);
    } else if (!nonzero) {
      FUZZ_CHECK(!s && s.error().code == errc::zero_norm);
    } else {
      FUZZ_CHECK(s.has_value());
      FUZZ_CHECK(fuzz::unit(*s, 16 * eps));
    }
  }
  if (finite) {  // unchecked: zero inputs are the identity, still unit
    FUZZ_CHECK(fuzz::unit(quatkit::slerp(a, b, t, which), 16 * eps));
    FUZZ_CHECK(fuzz::unit(quatkit::nlerp(a, b, t, which), 16 * eps));
  }

  // log / exp
  const auto l = quatkit::try_log(a);
  if (!quatkit::is_finite(a)) {
    FUZZ_CHECK(!l && l.error().code == errc::non_finite);
  } else if (is_zero(a)) {
    FUZZ_CHECK(!l && l.error().code == errc::zero_norm);
    FUZZ_CHECK(quatkit::is_finite(quatkit::log(a)));  // documented finite fallback
  } else {
    FUZZ_CHECK(l.has_value() && quatkit::is_finite(*l));
    FUZZ_CHECK(std::fabs(quatkit::norm(l->vector())) <= T(3.14159265358979323846L) * (1 + 4 * eps));
    // exp(log a) = a, relative to ‖a‖ (ln ‖a‖ carries an absolute error, hence
    // the factor for huge or tiny ‖a‖); subnormal components lose bits.
    const quatkit::quaternion<T> e = quatkit::exp(*l);
    const T n = quatkit::norm(a);
    if (n > std::numeric_limits<T>::min() / eps && std::isfinite(quatkit::norm(e))) {
      const T d = quatkit::norm(e - a) / n;
      const T tol = 64 * eps * (1 + std::fabs(l->w));
      if (!(d <= tol)) std::fprintf(stderr, "exp(log q) off by %g (tol %g)\n", double(d), double(tol));
      FUZZ_CHECK(d <= tol);
    }
  }
  const auto x = quatkit::try_exp(a);
  if (!quatkit::is_finite(a)) FUZZ_CHECK(!x && x.error().code == errc::non_finite);
  if (x) FUZZ_CHECK(quatkit::is_finite(*x));
  if (!x && quatkit::is_finite(a)) FUZZ_CHECK(x.error().code == errc::non_finite || x.error().code == errc::invalid_argument);

  // pow
  const auto p = quatkit::try_pow(a, t);
  if (!quatkit::is_finite(a) || !std::isfinite(t)) {
    FUZZ_CHECK(!p && p.error().code == errc::non_finite);
  } else if (is_zero(a)) {
    FUZZ_CHECK(!p && p.error().code == errc::zero_norm);
  } else if (p) {
    FUZZ_CHECK(quatkit::is_finite(*p));
  } else {
    FUZZ_CHECK(p.error().code == errc::non_finite || p.error().code == errc::invalid_argument);
  }
  if (quatkit::is_finite(a)) {
    FUZZ_CHECK(fuzz::same_value(quatkit::pow(a, T(1)), a));
    FUZZ_CHECK(quatkit::pow(a, T(0)) == quatkit::quaternion<T>::identity());
  }

  // rotation vector
  const auto fr = quatkit::try_from_rotation_vector(r);
  FUZZ_CHECK(fr.has_value() == quatkit::is_finite(r));
  if (fr) FUZZ_CHECK(fuzz::unit(*fr, 8 * eps));
  const auto tr = quatkit::try_to_rotation_vector(a);
  if (!quatkit::is_finite(a)) {
    FUZZ_CHECK(!tr && tr.error().code == errc::non_finite);
  } else if (is_zero(a)) {
    FUZZ_CHECK(!tr && tr.error().code == errc::zero_norm);
  } else {
    FUZZ_CHECK(tr.has_value() && quatkit::is_finite(*tr));
    FUZZ_CHECK(quatkit::norm(*tr) <= T(3.14159265358979323846L) * (1 + 4 * eps));
    const T d = fuzz::rotation_distance(quatkit::from_rotation_vector(*tr), quatkit::normalized(a));
    if (!(d <= 16 * eps)) std::fprintf(stderr, "rotation vector round trip off by %g\n", double(d));
    FUZZ_CHECK(d <= 16 * eps);
  }
}

}  // namespace

FUZZ_DOUBLE_THEN_FLOAT(check)
