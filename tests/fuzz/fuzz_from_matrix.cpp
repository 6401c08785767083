// Fuzz target: matrix → quaternion from 9 arbitrary numbers, float and double.
// Invariants (from_matrix.hpp): for finite M, from_mat3 and
// from_mat3_orthogonalized give a finite unit quaternion in canonical form
// (w ≥ 0); try_from_mat3 either reports not_a_rotation or gives q with
// to_mat3(q) within a small multiple of the tolerance of M; NaN/inf entries
// are errc::non_finite in every checked form.
#include "fuzz_bytes.hpp"

namespace {

template <class T> void check(fuzz::fuzz_reader& in) {
  quatkit::mat3<T> m;
  for (T& e : m.m) e = in.number<T>();
  bool finite = true;
  for (T e : m.m) finite = finite && std::isfinite(e);
  const T eps = std::numeric_limits<T>::epsilon();

  const auto checked = quatkit::try_from_mat3(m);
  const auto ortho = quatkit::try_from_mat3_orthogonalized(m);
  if (!finite) {
    FUZZ_CHECK(!checked && checked.error().code == quatkit::errc::non_finite);
    FUZZ_CHECK(!ortho && ortho.error().code == quatkit::errc::non_finite);
    return;
  }
  const quatkit::quaternion<T> q = quatkit::from_mat3(m);
  FUZZ_CHECK(fuzz::unit(q, 8 * eps));
  FUZZ_CHECK(q.w >= 0);
  const quatkit::quaternion<T> qo = quatkit::from_mat3_orthogonalized(m);
  FUZZ_CHECK(fuzz::unit(qo, 8 * eps));
  FUZZ_CHECK(qo.w >= 0);
  if (ortho) FUZZ_CHECK(fuzz::unit(*ortho, 8 * eps));
  if (checked) {
    FUZZ_CHECK(fuzz::unit(*checked, 8 * eps));
    const quatkit::mat3<T> back = quatkit::to_mat3(*checked);
    const T tol = quatkit::detail::from_matrix_default_tolerance<T>();
    for (int k = 0; k < 9; ++k) FUZZ_CHECK(std::fabs(back.m[k] - m.m[k]) <= 8 * tol);
  } else {
    FUZZ_CHECK(checked.error().code == quatkit::errc::not_a_rotation);
  }
}

}  // namespace

FUZZ_DOUBLE_THEN_FLOAT(check)
