// Uniform random rotations (Shoemake): the documented mapping, unit output,
// and statistical uniformity on SO(3) — with a check that the statistical
// test is strong enough to reject two plausible wrong samplers.
#include <quatkit/random.hpp>

#include <quatkit/algebra.hpp>
#include <quatkit/rotate.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::type_name;

namespace {

constexpr double pi = quatkit_test::pi<double>;
constexpr int samples = 200000;

// Kolmogorov–Smirnov statistic √N·D of the sample x against the CDF F.
template <class F> double ks_statistic(std::vector<double> x, F cdf) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, (static_cast<double>(i) + 1) / n - f, f - static_cast<double>(i) / n});
  }
  return std::sqrt(n) * d;
}

// Everything a Haar-uniform sampler must satisfy, measured on `samples`
// draws.  Thresholds, for N = 200000 (σ of a mean = sd/√N):
//  - E[c²] = 1/4 for each component: sd(c²) = 1/4 → 5σ = 2.8e-3;
//  - E[c] = 0: sd(c) = 1/2 → 5σ = 5.6e-3;
//  - E[cᵢcⱼ] = 0 (i ≠ j): sd = 1/√24 → 5σ = 2.3e-3;
//  - the angle θ = 2·atan2(‖v‖, |w|) has the Haar CDF (θ − sin θ)/π on [0, π];
//  - the axis is uniform: the z of the unit axis is uniform on [−1, 1]
//    (Archimedes), and so is the z of the rotated vector q·e_x·q⁻¹.
//  KS: √N·D < 1.95 is the 0.1 % critical value of the Kolmogorov distribution.
struct uniformity {
  double second_moment = 0, first_moment = 0, cross_moment = 0, ks_angle = 0, ks_axis = 0, ks_rotated = 0;
  bool haar() const {
    return second_moment < 2.8e-3 && first_moment < 5.6e-3 && cross_moment < 2.3e-3 && ks_angle < 1.95 &&
           ks_axis < 1.95 && ks_rotated < 1.95;
  }
};

template <class T, class Sampler> uniformity measure(Sampler&& draw) {
  double m1[4] = {0, 0, 0, 0}, m2[4] = {0, 0, 0, 0}, mx[6] = {0, 0, 0, 0, 0, 0};
  std::vector<double> angles, axis_z, rotated_z;
  angles.reserve(samples), axis_z.reserve(samples), rotated_z.reserve(samples);
  for (int i = 0; i < samples; ++i) {
    const quaternion<T> q = draw();
    const double c[4] = {q.w, q.x, q.y, q.z};
    for (int k = 0; k < 4; ++k) m1[k] += c[k], m2[k] += c[k] * c[k];
    int p = 0;
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) mx[p++] += c[a] * c[b];
    const double s = std::sqrt(c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
    angles.push_back(2 * std::atan2(s, std::fabs(c[0])));
    if (s > 0) axis_z.push_back((c[0] < 0 ? -c[3] : c[3]) / s);
    rotated_z.push_back(static_cast<double>(rotate(q, vec3<T>{1, 0, 0}).z));
  }
  uniformity u;
  for (int k = 0; k < 4; ++k) {
    u.first_moment = std::max(u.first_moment, std::fabs(m1[k] / samples));
    u.second_moment = std::max(u.second_moment, std::fabs(m2[k] / samples - 0.25));
  }
  for (double m : mx) u.cross_moment = std::max(u.cross_moment, std::fabs(m / samples));
  u.ks_angle = ks_statistic(angles, [](double t) { return (t - std::sin(t)) / pi; });
  u.ks_axis = ks_statistic(axis_z, [](double z) { return (z + 1) / 2; });
  u.ks_rotated = ks_statistic(rotated_z, [](double z) { return std::min(1.0, std::max(0.0, (z + 1) / 2)); });
  return u;
}

void print(const char* what, const char* type, const uniformity& u) {
  std::printf(
      "random %s %s: max|E[c^2]-1/4| = %.3g, max|E[c]| = %.3g, max|E[cc]| = %.3g, KS sqrt(N)D angle = %.3g, axis = %.3g, "
      "rotated = %.3g\n",
      what, type, u.second_moment, u.first_moment, u.cross_moment, u.ks_angle, u.ks_axis, u.ks_rotated);
}

}  // namespace

TEMPLATE_TEST_CASE("random_rotation: the documented mapping (Shoemake, LaValle eq. 5.15)", "[random]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  // u = (0, 0, 0): a = 1, b = 0 → [0, (1, 0, 0)]
  CHECK(approx_equal(random_rotation(T(0), T(0), T(0)), Q::from_wxyz(0, 1, 0, 0), eps<T>(1)));
  // u = (1, ¼, ½): a = 0, b = 1 → [0, (0, sin π, cos π)] = [0, (0, 0, −1)]
  CHECK(approx_equal(random_rotation(T(1), T(0.25), T(0.5)), Q::from_wxyz(0, 0, 0, -1), eps<T>(2)));
  // u = (½, ⅛, ⅜): a = b = √½ → w = x = y = ½, z = −½
  CHECK(approx_equal(random_rotation(T(0.5), T(0.125), T(0.375)), Q::from_wxyz(0.5, 0.5, 0.5, -0.5), eps<T>(2)));
  // u = (¼, ¾, 0): a = √¾, b = ½ → [−√¾, (0, 0, ½)]
  CHECK(approx_equal(random_rotation(T(0.25), T(0.75), T(0)), Q::from_wxyz(-std::sqrt(T(0.75)), 0, 0, 0.5), eps<T>(2)));
  // u1 is clamped, u2 and u3 are periodic; NaN propagates
  CHECK(random_rotation(T(-0.5), T(0.3), T(0.6)) == random_rotation(T(0), T(0.3), T(0.6)));
  CHECK(random_rotation(T(2), T(0.3), T(0.6)) == random_rotation(T(1), T(0.3), T(0.6)));
  CHECK(approx_equal(random_rotation(T(0.4), T(1.25), T(-0.5)), random_rotation(T(0.4), T(0.25), T(0.5)), eps<T>(8)));
  CHECK(std::isnan(random_rotation(std::numeric_limits<T>::quiet_NaN(), T(0), T(0)).y));
}

TEMPLATE_TEST_CASE("random_rotation: unit and finite for every u in [0, 1]", "[random][edge]", float, double) {
  using T = TestType;
  const T grid[] = {0, std::numeric_limits<T>::denorm_min(), T(1e-30), T(0.25), T(0.5), std::nextafter(T(1), T(0)), 1};
  for (T a : grid)
    for (T b : grid)
      for (T c : grid) {
        const quaternion<T> q = random_rotation(a, b, c);
        CHECK(is_finite(q));
        CHECK(is_unit(q, eps<T>(2)));
      }
  quatkit_test::rng g(3);
  T worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q = random_rotation<T>([&] { return g.uniform(); });
    worst = std::max(worst, std::fabs(norm(q) - 1));
  }
  CHECK(worst <= eps<T>(2));
  std::printf("accuracy random unit_norm %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("random_rotation: u2, u3 of any finite size (the map is 1-periodic in them)", "[random][edge]", float,
                   double) {
  // Found by tests/wasm/hostile.test.js: 2π·u overflowed to inf for u near
  // the largest finite value, and sin(inf) gave a NaN quaternion.
  using T = TestType;
  const T big = std::numeric_limits<T>::max();
  for (T u : {big, -big, big / 7, T(-1e30), T(2.25), T(-3.75)}) {
    CAPTURE(u);
    const quaternion<T> q = random_rotation(T(0.3), u, -u);
    CHECK(is_finite(q));
    CHECK(is_unit(q, eps<T>(2)));
    // Period 1: u and u − trunc(u) (exact) give the same rotation.
    const T frac = u - std::trunc(u);
    CHECK(q == random_rotation(T(0.3), frac, -frac));
  }
}

TEMPLATE_TEST_CASE("random_rotation(next) calls next exactly three times, in order u1, u2, u3", "[random]", float, double) {
  using T = TestType;
  const double values[] = {0.7, 0.1, 0.45, 0.99};
  int calls = 0;
  auto next = [&] { return values[calls++]; };
  const quaternion<T> q = random_rotation<T>(next);
  CHECK(calls == 3);
  CHECK(q == random_rotation(T(0.7), T(0.1), T(0.45)));
  // a generator object passed by value or as an rvalue works too
  struct fixed {
    float operator()() const { return 0.5f; }
  };
  CHECK(random_rotation<T>(fixed{}) == random_rotation(T(0.5), T(0.5), T(0.5)));
  const fixed f{};
  CHECK(random_rotation<T>(f) == random_rotation(T(0.5), T(0.5), T(0.5)));
}

TEMPLATE_TEST_CASE("random_rotation is uniform on SO(3) (Haar measure), 200000 samples", "[random][statistics]", float,
                   double) {
  using T = TestType;
  quatkit_test::rng g(20240601);
  const uniformity u = measure<T>([&] { return random_rotation<T>([&] { return g.uniform(); }); });
  print("shoemake", type_name<T>(), u);
  CHECK(u.second_moment < 2.8e-3);  // E[w²] = E[x²] = E[y²] = E[z²] = 1/4 (glam's sampler: E[w²] = 0.5)
  CHECK(u.first_moment < 5.6e-3);   // E[c] = 0
  CHECK(u.cross_moment < 2.3e-3);   // E[cᵢcⱼ] = 0
  CHECK(u.ks_angle < 1.95);         // θ ~ (1 − cos θ)/π
  CHECK(u.ks_axis < 1.95);          // axis uniform on S²
  CHECK(u.ks_rotated < 1.95);       // q e_x q⁻¹ uniform on S²
  CHECK(u.haar());
}

TEMPLATE_TEST_CASE("the uniformity test has power: it rejects two wrong samplers", "[random][statistics]", float, double) {
  using T = TestType;
  quatkit_test::rng g(20240601);
  // 1. normalize a uniform point of the cube [−1, 1]⁴: over-samples the
  //    directions of the cube's corners.  Its moments are right by symmetry
  //    (E[c²] = 1/4) — only the distribution tests catch it.
  const uniformity cube = measure<T>([&] {
    for (;;) {
      const double c[4] = {g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1), g.uniform(-1, 1)};
      const double n = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
      if (n > 1e-6)
        return quaternion<T>::from_wxyz(static_cast<T>(c[0] / n), static_cast<T>(c[1] / n), static_cast<T>(c[2] / n),
                                        static_cast<T>(c[3] / n));
    }
  });
  print("naive_cube", type_name<T>(), cube);
  CHECK_FALSE(cube.haar());
  CHECK(cube.ks_angle > 2 * 1.95);  // rejected by a wide margin, not by luck
  // 2. a uniform axis and a uniform angle in [0, π]: E[w²] = E[cos²(θ/2)] = 1/2
  const uniformity axis_angle = measure<T>([&] {
    const vec3<T> n = g.unit_vector<T>();
    const double h = pi * g.uniform() / 2;
    const T s = static_cast<T>(std::sin(h));
    return quaternion<T>::from_wxyz(static_cast<T>(std::cos(h)), s * n.x, s * n.y, s * n.z);
  });
  print("uniform_angle", type_name<T>(), axis_angle);
  CHECK_FALSE(axis_angle.haar());
  CHECK(axis_angle.second_moment > 0.2);  // E[w²] ≈ 0.5, not 0.25
  CHECK(axis_angle.ks_angle > 2 * 1.95);
}
