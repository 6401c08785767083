// Seeded random inputs for the property tests: the same values on every
// machine and standard library (no std::*_distribution, whose output is
// implementation-defined).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

#include <quatkit/quaternion.hpp>
#include <quatkit/vec3.hpp>

namespace quatkit_test {

/// splitmix64: tiny, fast, and identical everywhere.
class rng {
 public:
  explicit rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next_u64() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box–Muller).
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }

  /// A uniformly distributed unit quaternion (normalized 4-D Gaussian), either sign of w.
  template <class T> quatkit::quaternion<T> unit_quaternion() {
    for (;;) {
      const double w = normal(), x = normal(), y = normal(), z = normal();
      const double n = std::sqrt(w * w + x * x + y * y + z * z);
      if (n > 1e-3)
        return quatkit::quaternion<T>::from_wxyz(static_cast<T>(w / n), static_cast<T>(x / n), static_cast<T>(y / n),
                                                 static_cast<T>(z / n));
    }
  }
  /// A quaternion with components in [-range, range] (not unit).
  template <class T> quatkit::quaternion<T> any_quaternion(double range = 2.0) {
    return quatkit::quaternion<T>::from_wxyz(static_cast<T>(uniform(-range, range)), static_cast<T>(uniform(-range, range)),
                                             static_cast<T>(uniform(-range, range)), static_cast<T>(uniform(-range, range)));
  }
  template <class T> quatkit::vec3<T> vector(double range = 10.0) {
    return {static_cast<T>(uniform(-range, range)), static_cast<T>(uniform(-range, range)),
            static_cast<T>(uniform(-range, range))};
  }
  template <class T> quatkit::vec3<T> unit_vector() {
    for (;;) {
      const double x = normal(), y = normal(), z = normal();
      const double n = std::sqrt(x * x + y * y + z * z);
      if (n > 1e-3) return {static_cast<T>(x / n), static_cast<T>(y / n), static_cast<T>(z / n)};
    }
  }

 private:
  std::uint64_t state_;
};

/// Tolerances scaled to the scalar: k machine epsilons.
template <class T> constexpr T eps(T k = 1) { return k * std::numeric_limits<T>::epsilon(); }

/// Number of random cases for the sheet's property tests (the issue asks ≥ 10,000).
constexpr int property_cases = 10000;

}  // namespace quatkit_test
