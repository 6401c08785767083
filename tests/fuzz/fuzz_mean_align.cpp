// Fuzz target: mean (Markley) and align_vectors (Wahba, Davenport's q-method)
// on arbitrary sets: sizes 0..16, with or without weights, float and double.
// Invariants: the checked forms give the documented error (with the index of
// the offending element) or a finite unit quaternion; the unchecked forms give
// a finite unit quaternion for finite input; the mean does not change, bit
// for bit, when an input is negated; both results are optimal: no fuzzed
// candidate (nor the identity, nor any input) does better on the objective.
#include <vector>

#include "fuzz_bytes.hpp"

namespace {

using quatkit::errc;

/// Markley's objective Σ wᵢ (q · q̂ᵢ)², which the mean maximizes, computed in long double.
template <class T>
long double mean_objective(const quatkit::quaternion<T>& q, const std::vector<quatkit::quaternion<T>>& qs, const T* w) {
  long double s = 0;
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const quatkit::quaternion<long double> u =
        quatkit::normalized(quatkit::quaternion<long double>::from_wxyz(qs[i].w, qs[i].x, qs[i].y, qs[i].z));
    const long double d = q.w * u.w + q.x * u.x + q.y * u.y + q.z * u.z;
    s += (w ? w[i] : 1) * d * d;
  }
  return s;
}

/// Wahba's cost Σ wᵢ ‖toᵢ − R fromᵢ‖², which the alignment minimizes, in long double.
template <class T>
long double align_cost(const quatkit::quaternion<T>& q, const std::vector<quatkit::vec3<T>>& from,
                       const std::vector<quatkit::vec3<T>>& to, const T* w) {
  const quatkit::quaternion<long double> r = quatkit::quaternion<long double>::from_wxyz(q.w, q.x, q.y, q.z);
  long double s = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const quatkit::vec3<long double> f{from[i].x, from[i].y, from[i].z}, t{to[i].x, to[i].y, to[i].z};
    const quatkit::vec3<long double> d = t - quatkit::rotate(r, f);
    s += (w ? w[i] : 1) * quatkit::dot(d, d);
  }
  return s;
}

template <class T> void check(fuzz::fuzz_reader& in) {
  const T eps = std::numeric_limits<T>::epsilon();
  const std::size_t n = in.below(17);
  const bool weighted = in.byte() & 1;
  std::vector<quatkit::quaternion<T>> qs(n);
  std::vector<quatkit::vec3<T>> from(n), to(n);
  std::vector<T> weights(n);
  for (std::size_t i = 0; i < n; ++i) {
    qs[i] = in.scaled_quat<T>();  // any magnitude: each is normalized first
    from[i] = in.vec<T>();
    to[i] = in.vec<T>();
    weights[i] = in.number<T>();
  }
  const T* w = weighted ? weights.data() : nullptr;
  const quatkit::quaternion<T> fuzzed = quatkit::normalized(in.quat<T>());
  const quatkit::quaternion<T> candidate = quatkit::is_finite(fuzzed) ? fuzzed : quatkit::quaternion<T>::identity();
  const std::size_t flip = n == 0 ? 0 : in.below(n);

  bool quats_finite = true, vectors_finite = true, weights_finite = true, weights_ok = true, any_weight = !weighted;
  for (std::size_t i = 0; i < n; ++i) {
    quats_finite = quats_finite && quatkit::is_finite(qs[i]);
    vectors_finite = vectors_finite && quatkit::is_finite(from[i]) && quatkit::is_finite(to[i]);
    if (weighted) {
      weights_finite = weights_finite && std::isfinite(weights[i]);
      weights_ok = weights_ok && !(weights[i] < 0);
      any_weight = any_weight || weights[i] > 0;
    }
  }

  // mean
  const auto m = quatkit::try_mean(qs.data(), w, n);
  if (n == 0) FUZZ_CHECK(!m && m.error().code == errc::empty_input);
  if (!m) {
    FUZZ_CHECK(m.error().position < n || m.error().position == 0);
  } else {
    FUZZ_CHECK(quats_finite && weights_finite && weights_ok && any_weight);
    FUZZ_CHECK(fuzz::unit(*m, 16 * eps));
    std::vector<quatkit::quaternion<T>> flipped = qs;
    flipped[flip] = -flipped[flip];
    FUZZ_CHECK(fuzz::same_value(quatkit::mean(flipped.data(), w, n), *m));
    const long double best = mean_objective(*m, qs, w);
    long double total = 0;
    for (std::size_t i = 0; i < n; ++i) total += w ? w[i] : 1;
    const long double slack = 64 * static_cast<long double>(eps) * total;
    if (std::isfinite(static_cast<double>(total))) {
      FUZZ_CHECK(mean_objective(candidate, qs, w) <= best + slack);
      for (const auto& qi : qs) FUZZ_CHECK(mean_objective(quatkit::normalized(qi), qs, w) <= best + slack);
    }
  }
  if (quats_finite && weights_finite) FUZZ_CHECK(fuzz::unit(quatkit::mean(qs.data(), w, n), 16 * eps));

  // align
  const auto a = quatkit::try_align_vectors(from.data(), to.data(), w, n);
  if (n == 0) FUZZ_CHECK(!a && a.error().code == errc::empty_input);
  if (!a) {
    FUZZ_CHECK(a.error().position < n || a.error().position == 0);
  } else {
    FUZZ_CHECK(vectors_finite && weights_finite && weights_ok && any_weight);
    FUZZ_CHECK(fuzz::unit(*a, 16 * eps));
    // Optimality, relative to the scale of the data; skipped when that overflows.
    long double scale = 0;
    for (std::size_t i = 0; i < n; ++i)
      scale += (w ? w[i] : 1) * (quatkit::dot(quatkit::vec3<long double>{from[i].x, from[i].y, from[i].z},
                                              quatkit::vec3<long double>{from[i].x, from[i].y, from[i].z}) +
                                 quatkit::dot(quatkit::vec3<long double>{to[i].x, to[i].y, to[i].z},
                                              quatkit::vec3<long double>{to[i].x, to[i].y, to[i].z}));
    if (std::isfinite(static_cast<double>(scale)) && scale > 0) {
      const long double best = align_cost(*a, from, to, w), slack = 256 * static_cast<long double>(eps) * scale;
      const long double other = std::fmin(align_cost(candidate, from, to, w),
                                          align_cost(quatkit::quaternion<T>::identity(), from, to, w));
      if (!(best <= other + slack))
        std::fprintf(stderr, "align cost %Lg > %Lg + %Lg\n", best, other, slack);
      FUZZ_CHECK(best <= other + slack);
    }
  }
  if (vectors_finite && weights_finite) FUZZ_CHECK(fuzz::unit(quatkit::align_vectors(from.data(), to.data(), w, n), 16 * eps));
}

}  // namespace

FUZZ_DOUBLE_THEN_FLOAT(check)
