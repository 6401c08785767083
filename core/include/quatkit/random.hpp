// quatkit/random.hpp — uniformly distributed random rotations (Haar measure
// on SO(3)), by Shoemake's method: K. Shoemake, "Uniform random rotations",
// Graphics Gems III (1992), pp. 124–132; also S. M. LaValle, Planning
// Algorithms (2006), §5.2.2, eq. (5.15).
//
// Uniform on SO(3) means the rotation angle θ ∈ [0, π] has density
// (1 − cos θ)/π and the axis is uniform on the sphere, independent of θ;
// every quaternion component then has E[c] = 0 and E[c²] = 1/4.  (Picking a
// uniform axis and a uniform angle is NOT uniform: it gives E[w²] = 1/2.)
#pragma once

#include <type_traits>
#include <utility>
#include <cmath>

#include "quaternion.hpp"

namespace quatkit {

/// The uniformly random rotation for three independent numbers u1, u2, u3
/// uniform in [0, 1), by Shoemake's subgroup algorithm.  Exact mapping:
///
///     a = √(1 − u1),  b = √u1,
///     w = a·sin(2π u2),  x = a·cos(2π u2),  y = b·sin(2π u3),  z = b·cos(2π u3).
///
/// This is the tuple of LaValle eq. (5.15) and of Eigen's
/// `Quaternion::UnitRandom`, read scalar first (some ports, e.g. three.js,
/// assign the same tuple to x, y, z, w instead — also uniform, but not the
/// same quaternion for the same u).  Both signs of every component occur.
/// Output: unit to within ~2 ulp and finite for every finite input; u1 is
/// clamped to [0, 1] (1 is allowed, as are u2, u3 = 1), u2 and u3 may be any
/// finite value (the map is 1-periodic in them).  NaN input propagates.
/// @code
/// std::cout << format(random_rotation(0.5, 0.25, 0.75), notation::array_wxyz, 6) << '\n';
/// std::mt19937_64 rng(42);
/// std::uniform_real_distribution<double> u01(0, 1);
/// std::cout << is_unit(random_rotation<double>([&] { return u01(rng); })) << '\n';
/// // → [0.707107, 4.32978e-17, -0.707107, -1.29893e-16]
/// // → 1
/// @endcode
template <class T> quaternion<T> random_rotation(T u1, T u2, T u3) noexcept {
  static_assert(std::is_floating_point<T>::value, "random_rotation: u1, u2, u3 must be floating-point");
  u1 = u1 < 0 ? T(0) : (u1 > 1 ? T(1) : u1);  // comparisons are false for NaN: it propagates
  const T two_pi = T(6.283185307179586476925286766559005768L);
  const T a = std::sqrt(T(1) - u1), b = std::sqrt(u1);
  // The period taken out first (fmod is exact): 2π·u overflows to inf, whose
  // sine is NaN, for |u| > max/2π (found by tests/wasm/hostile.test.js).
  if (!(std::fabs(u2) <= 1)) u2 = std::fmod(u2, T(1));
  if (!(std::fabs(u3) <= 1)) u3 = std::fmod(u3, T(1));
  const T t1 = two_pi * u2, t2 = two_pi * u3;
  return {a * std::sin(t1), a * std::cos(t1), b * std::sin(t2), b * std::cos(t2)};
}

/// A uniformly random rotation drawing three numbers from `next`, a callable
/// returning floating-point values uniform in [0, 1), called exactly three
/// times, in the order u1, u2, u3 of `random_rotation(u1, u2, u3)`.
///
/// quatkit takes the uniform numbers from the caller instead of taking a
/// std::*_engine and applying std::uniform_real_distribution because that
/// distribution's output is implementation-defined: the same seed gives
/// different rotations with libstdc++, libc++ and MSVC.  Map your
/// generator's bits yourself, e.g. for std::mt19937_64 g:
///     random_rotation<double>([&] { return static_cast<double>(g() >> 11) * 0x1.0p-53; })
/// and the sequence is reproducible everywhere.  (A callable returning
/// integers — a raw bit generator — is rejected at compile time.)
template <class T, class Uniform01>
quaternion<T> random_rotation(Uniform01&& next) noexcept(noexcept(static_cast<T>(next()))) {
  static_assert(std::is_floating_point<T>::value, "random_rotation<T>: T must be float, double or long double");
  static_assert(std::is_floating_point<std::decay_t<decltype(next())>>::value,
                "random_rotation<T>(next): next() must return a floating-point number uniform in [0, 1); wrap a bit "
                "generator g as [&] { return (g() >> 11) * 0x1.0p-53; }");
  const T u1 = static_cast<T>(next());  // three statements: the call order is fixed
  const T u2 = static_cast<T>(next());
  const T u3 = static_cast<T>(next());
  return random_rotation(u1, u2, u3);
}

}  // namespace quatkit
