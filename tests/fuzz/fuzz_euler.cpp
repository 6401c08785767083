// Fuzz target: Euler angles both ways, for each of the 24 conventions (the
// first byte picks one), float and double.
// Invariants (euler.hpp): finite angles give a unit quaternion; a finite
// non-zero q gives angles within scipy's ranges, and from_euler of them is
// the rotation of q (to a few ε away from gimbal lock, to the gimbal
// tolerance at it); q and −q give bit-identical angles; NaN/inf is
// errc::non_finite and the zero quaternion errc::zero_norm.  The quaternion
// is scaled by 2^k for a fuzzed k (fuzz_reader::scaled_quat).
#include <array>

#include "fuzz_bytes.hpp"

namespace {

template <class T> void check(fuzz::fuzz_reader& in, quatkit::euler_convention conv) {
  const T eps = std::numeric_limits<T>::epsilon();
  const T pi = T(3.14159265358979323846L);

  // Angles → quaternion → angles → quaternion.
  const std::array<T, 3> angles{in.number<T>(), in.number<T>(), in.number<T>()};
  const auto q = quatkit::try_from_euler(angles, conv);
  const bool finite = std::isfinite(angles[0]) && std::isfinite(angles[1]) && std::isfinite(angles[2]);
  FUZZ_CHECK(q.has_value() == finite);
  if (!finite) FUZZ_CHECK(q.error().code == quatkit::errc::non_finite);
  if (finite) FUZZ_CHECK(fuzz::unit(*q, 16 * eps));

  // Arbitrary quaternion → angles → quaternion.
  const quatkit::quaternion<T> p = in.scaled_quat<T>();  // any magnitude: the norm does not matter
  const auto e = quatkit::try_to_euler(p, conv);
  if (!quatkit::is_finite(p)) {
    FUZZ_CHECK(!e && e.error().code == quatkit::errc::non_finite);
    return;
  }
  if (p.w == 0 && p.x == 0 && p.y == 0 && p.z == 0) {
    FUZZ_CHECK(!e && e.error().code == quatkit::errc::zero_norm);
    return;
  }
  FUZZ_CHECK(e.has_value());
  const std::array<T, 3>& a = e->angles;
  for (T x : a) FUZZ_CHECK(std::isfinite(x) && std::fabs(x) <= pi);
  if (quatkit::is_proper_euler(conv.axes))
    FUZZ_CHECK(a[1] >= 0 && a[1] <= pi);
  else
    FUZZ_CHECK(std::fabs(a[1]) <= pi / 2);
  if (e->gimbal_lock) FUZZ_CHECK(a[2] == 0);
  const auto minus = quatkit::to_euler(-p, conv);
  for (int k = 0; k < 3; ++k) FUZZ_CHECK(fuzz::same_bits(minus.angles[k], a[k]));
  FUZZ_CHECK(minus.gimbal_lock == e->gimbal_lock);

  const quatkit::quaternion<T> back = quatkit::from_euler(a, conv);
  const T tol = e->gimbal_lock ? 2 * quatkit::euler_gimbal_tolerance<T>() : 64 * eps;
  const T d = fuzz::rotation_distance(back, quatkit::normalized(p));
  if (!(d <= tol)) std::fprintf(stderr, "distance %g > %g\n", static_cast<double>(d), static_cast<double>(tol));
  FUZZ_CHECK(d <= tol);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::fuzz_reader in(data, size);
  const quatkit::euler_convention conv = quatkit::all_euler_conventions[in.below(24)];
  check<double>(in, conv);
  check<float>(in, conv);
  return 0;
}
