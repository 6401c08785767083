// Exact integration of a constant angular velocity, body and world frames,
// and its inverse angular_velocity(q0, q1, dt, frame).
#include <quatkit/integrate.hpp>

#include <quatkit/axis_angle.hpp>
#include <quatkit/rotate.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::ld;
using quatkit_test::LD;
using quatkit_test::sign_free_distance;
using quatkit_test::type_name;

namespace {

// First-order (explicit Euler) integration of q̇ = ½ q [0, ω] (body) or
// ½ [0, ω] q (world) in long double, n steps over `duration`, no
// renormalization: converges to the exact solution as O(1/n).
template <class T>
quaternion<LD> euler_reference(const quaternion<T>& q0, const vec3<T>& omega, LD duration, long n, velocity_frame frame) {
  quaternion<LD> q = ld(q0);
  const quaternion<LD> w = quaternion<LD>::pure(ld(omega));
  const LD half_h = duration / static_cast<LD>(n) / 2;
  for (long i = 0; i < n; ++i) {
    const quaternion<LD> qdot = frame == velocity_frame::body ? q * w : w * q;
    q = q + half_h * qdot;
  }
  return q;
}

}  // namespace

TEMPLATE_TEST_CASE("integration is the limit of many tiny first-order Euler steps", "[integrate]", float, double) {
  using T = TestType;
  quatkit_test::rng g(314);
  for (int c = 0; c < 3; ++c) {
    const quaternion<T> q0 = g.unit_quaternion<T>();
    const vec3<T> omega = static_cast<T>(g.uniform(0.5, 2.0)) * g.unit_vector<T>();  // rad/s
    for (velocity_frame frame : {velocity_frame::body, velocity_frame::world}) {
      const quaternion<T> exact = integrate(q0, omega, T(1), frame);  // one exact step of 1 s
      const LD e4 = sign_free_distance(exact, euler_reference(q0, omega, 1, 10000, frame));
      const LD e5 = sign_free_distance(exact, euler_reference(q0, omega, 1, 100000, frame));
      const LD e6 = sign_free_distance(exact, euler_reference(q0, omega, 1, 1000000, frame));
      INFO("case " << c << (frame == velocity_frame::body ? " body" : " world") << ": errors " << static_cast<double>(e4)
                   << ", " << static_cast<double>(e5) << ", " << static_cast<double>(e6));
      // Euler's global error is ≈ ‖ω‖² h / 8 per unit time (the norm grows by
      // (1 + h²‖ω‖²/4)^(n/2)): at n = 1e6, ≤ 4/8e6 = 5e-7.
      CHECK(e6 <= 5.1e-7L + eps<T>(4));
      if (std::is_same<T, double>::value) {
        // first-order convergence TO OUR RESULT: each 10× more steps, 10× less
        // error (a wrong "exact" value would make the error plateau)
        CHECK(e4 / e5 == Approx(10).epsilon(0.02));
        CHECK(e5 / e6 == Approx(10).epsilon(0.02));
      }
    }
  }
}

TEMPLATE_TEST_CASE("body and world angular velocities: ω_world = rotate(q, ω_body)", "[integrate]", float, double) {
  using T = TestType;
  quatkit_test::rng g(2718);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q = g.unit_quaternion<T>();
    const vec3<T> wb = g.vector<T>(5.0);
    const T dt = static_cast<T>(g.uniform(-0.5, 0.5));
    const quaternion<T> via_body = integrate_body(q, wb, dt);
    const quaternion<T> via_world = integrate_world(q, rotate(q, wb), dt);
    worst = std::max(worst, sign_free_distance(via_body, via_world));
    // definitions: q·exp(ω dt) and exp(ω dt)·q
    CHECK(sign_free_distance(via_body, q * from_rotation_vector(dt * wb)) <= eps<T>(4));
    CHECK(sign_free_distance(integrate_world(q, wb, dt), from_rotation_vector(dt * wb) * q) <= eps<T>(4));
    // a body velocity that is not also the world velocity gives a different motion
    if (norm(cross(wb, rotate(q, wb))) > T(0.5) * squared_norm(wb) && std::fabs(dt) * norm(wb) > T(0.1)) {
      CHECK(sign_free_distance(via_body, integrate_world(q, wb, dt)) > T(1e-3));
    }
  }
  CHECK(worst <= eps<T>(16));
  std::printf("accuracy integrate body_vs_world %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("rotation about a fixed axis: the angle advances by ‖ω‖ dt exactly", "[integrate]", float, double) {
  using T = TestType;
  quatkit_test::rng g(161);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const vec3<T> axis = g.unit_vector<T>();
    const T alpha = static_cast<T>(g.uniform(-3, 3));
    const T rate = static_cast<T>(g.uniform(-10, 10));
    const T dt = static_cast<T>(g.uniform(0, 0.3));
    const quaternion<T> q0 = from_axis_angle(axis, alpha);
    for (velocity_frame frame : {velocity_frame::body, velocity_frame::world}) {
      const quaternion<T> q1 = integrate(q0, rate * axis, dt, frame);
      // rotations about one axis add their angles (the sheet's Rot_[θ, n])
      worst = std::max(worst, sign_free_distance(q1, from_axis_angle(axis, alpha + rate * dt)));
      // the relative rotation has angle |rate| dt (< π here)
      CHECK(angle(conjugate(q0) * q1) == Approx(std::fabs(rate * dt)).margin(eps<T>(16)));
    }
  }
  CHECK(worst <= eps<T>(8));
  std::printf("accuracy integrate fixed_axis %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
  // one long step: 1000 rad about z
  const quaternion<T> q = integrate_body(quaternion<T>::identity(), vec3<T>{0, 0, 100}, T(10));
  CHECK(sign_free_distance(q, from_axis_angle(vec3<T>{0, 0, 1}, T(1000))) <= eps<T>(1000));
}

TEMPLATE_TEST_CASE("1e6 steps: the norm stays 1, the orientation matches one exact step", "[integrate]", float, double) {
  using T = TestType;
  quatkit_test::rng g(42);
  const quaternion<T> q0 = g.unit_quaternion<T>();
  const vec3<T> omega = vec3<T>{T(0.3), T(-1.1), T(0.7)};  // rad/s
  const long n = 1000000;
  const T dt = T(1e-6);
  quaternion<T> q = q0, raw = q0;
  const quaternion<T> step = from_rotation_vector(dt * omega);
  T drift = 0, raw_drift = 0;
  for (long i = 0; i < n; ++i) {
    q = integrate_body(q, omega, dt);
    raw = raw * step;  // the same product without renormalization, for comparison
    drift = std::max(drift, std::fabs(norm(q) - 1));
  }
  raw_drift = std::fabs(norm(raw) - 1);
  // reference: q0 · Δⁿ with Δ the T-rounded step, in long double
  const quaternion<LD> ld_step = from_rotation_vector(
      vec3<LD>{static_cast<LD>(dt) * omega.x, static_cast<LD>(dt) * omega.y, static_cast<LD>(dt) * omega.z} *
      static_cast<LD>(n));
  const quaternion<LD> ref = ld(q0) * ld_step;
  const LD accumulated = sign_free_distance(q, ref);
  CHECK(drift <= eps<T>(2));
  // rounding accumulates over 1e6 steps (a random walk in double; a bias in
  // float, where the per-step increment ~5e-7 is near the ulp of 1)
  CHECK(accumulated <= (std::is_same<T, double>::value ? 1e-11L : 1e-2L));
  std::printf("accuracy integrate norm_drift_1e6_steps %s: %.3g\n", type_name<T>(), static_cast<double>(drift));
  std::printf("accuracy integrate norm_drift_1e6_steps_unnormalized %s: %.3g\n", type_name<T>(), static_cast<double>(raw_drift));
  std::printf("accuracy integrate accumulated_1e6_steps %s: %.3g\n", type_name<T>(), static_cast<double>(accumulated));
}

TEMPLATE_TEST_CASE("angular_velocity inverts integrate (shortest path)", "[integrate]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1729);
  LD worst = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const quaternion<T> q0 = g.unit_quaternion<T>();
    const T dt = static_cast<T>(g.uniform(1e-3, 1));
    // ‖ω‖ dt < π so that the shortest path is ω itself
    const vec3<T> omega = static_cast<T>(g.uniform(0, 3.1) / dt) * g.unit_vector<T>();
    for (velocity_frame frame : {velocity_frame::body, velocity_frame::world}) {
      const quaternion<T> q1 = integrate(q0, omega, dt, frame);
      const vec3<T> back = angular_velocity(q0, q1, dt, frame);
      worst = std::max(worst, static_cast<LD>(norm(back - omega) * dt));  // error in the angle ‖ω‖dt
      CHECK(angular_velocity(-q0, q1, dt, frame) == back);  // signs do not matter
      CHECK(norm(angular_velocity(q0, -q1, dt, frame) - back) * dt <= eps<T>(8));
      CHECK(norm(angular_velocity(T(3) * q0, T(0.5) * q1, dt, frame) - back) * dt <= eps<T>(16));  // nor norms
    }
    const quaternion<T> q1 = g.unit_quaternion<T>();
    const vec3<T> wb = angular_velocity(q0, q1, dt, velocity_frame::body);
    const vec3<T> ww = angular_velocity(q0, q1, dt, velocity_frame::world);
    CHECK(norm(rotate(q0, wb) - ww) * dt <= eps<T>(16));
    CHECK(norm(wb) * dt <= T(3.14159265358979323846L) * (1 + eps<T>(4)));  // shortest path
  }
  CHECK(worst <= eps<T>(16));
  std::printf("accuracy integrate angular_velocity_roundtrip %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("integrate: edge cases, fallbacks and checked forms", "[integrate][edge]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const Q q = normalized(Q::from_wxyz(1, 2, 3, 4));
  const vec3<T> w{1, -2, 3};
  // dt = 0 and ω = 0 leave q unchanged
  CHECK(integrate_body(q, w, T(0)) == normalized(q));
  CHECK(integrate_world(q, vec3<T>{0, 0, 0}, T(1)) == normalized(q));
  // backwards in time undoes forwards
  CHECK(sign_free_distance(integrate_body(integrate_body(q, w, T(0.25)), w, T(-0.25)), q) <= eps<T>(8));
  CHECK(sign_free_distance(integrate_world(integrate_world(q, w, T(0.25)), w, T(-0.25)), q) <= eps<T>(8));
  // a non-unit q is advanced as q/‖q‖ and the result is unit
  CHECK(sign_free_distance(integrate_body(T(5) * q, w, T(0.1)), integrate_body(q, w, T(0.1))) <= eps<T>(4));
  CHECK(is_unit(integrate_body(Q::from_wxyz(3, 0, 0, 0), w, T(0.1)), eps<T>(2)));
  // fallbacks: zero q → identity; ω·dt overflowing → no rotation
  CHECK(integrate_body(Q::zero(), w, T(1)) == Q::identity());
  const T big = std::numeric_limits<T>::max() / 2;
  CHECK(integrate_world(q, vec3<T>{big, 0, 0}, big) == normalized(q));
  CHECK(is_finite(integrate_body(q, vec3<T>{big, 0, 0}, T(1))));  // huge but finite: a valid rotation
  // NaN/inf propagate through the unchecked forms
  CHECK(std::isnan(integrate_body(q, vec3<T>{nan, 0, 0}, T(1)).w));
  CHECK(std::isnan(integrate_world(q, w, inf).w));
  // checked forms
  CHECK(try_integrate(q, w, T(0.1), velocity_frame::body).value() == integrate_body(q, w, T(0.1)));
  CHECK(try_integrate(q, w, T(0.1), velocity_frame::world).value() == integrate_world(q, w, T(0.1)));
  CHECK(try_integrate(Q::zero(), w, T(1), velocity_frame::body).error().code == errc::zero_norm);
  CHECK(try_integrate(Q::from_wxyz(nan, 0, 0, 0), w, T(1), velocity_frame::body).error().code == errc::non_finite);
  const auto e_omega = try_integrate(q, vec3<T>{0, inf, 0}, T(1), velocity_frame::world);
  CHECK(e_omega.error().code == errc::non_finite);
  CHECK(std::string(e_omega.error().message).find("`omega`") != std::string::npos);
  CHECK(try_integrate(q, w, nan, velocity_frame::body).error().code == errc::non_finite);
  CHECK(try_integrate(q, vec3<T>{big, 0, 0}, big, velocity_frame::body).error().code == errc::non_finite);
  // angular_velocity
  CHECK(angular_velocity(q, integrate_body(q, w, T(0.1)), T(0), velocity_frame::body) == vec3<T>{0, 0, 0});
  CHECK(norm(angular_velocity(q, q, T(1), velocity_frame::world)) <= eps<T>(4));
  CHECK(try_angular_velocity(q, q, T(0), velocity_frame::body).error().code == errc::invalid_argument);
  CHECK(try_angular_velocity(Q::zero(), q, T(1), velocity_frame::body).error().code == errc::zero_norm);
  const auto e_q1 = try_angular_velocity(q, Q::zero(), T(1), velocity_frame::body);
  CHECK(e_q1.error().code == errc::zero_norm);
  CHECK(std::string(e_q1.error().message).find("`q1`") != std::string::npos);
  CHECK(try_angular_velocity(q, Q::from_wxyz(inf, 0, 0, 0), T(1), velocity_frame::body).error().code == errc::non_finite);
  CHECK(try_angular_velocity(q, q, nan, velocity_frame::world).error().code == errc::non_finite);
  const Q q1 = integrate_world(q, w, T(0.1));
  CHECK(norm(try_angular_velocity(q, q1, T(0.1), velocity_frame::world).value() - w) <= eps<T>(64));
  // half turn in 1 s: ‖ω‖ = π
  CHECK(norm(angular_velocity(Q::identity(), Q::from_wxyz(0, 0, 1, 0), T(1), velocity_frame::body)) ==
        Approx(3.14159265358979323846).epsilon(eps<T>(4)));
}

TEMPLATE_TEST_CASE("integrate a q near the largest finite value or of subnormal size", "[integrate][edge]", float, double) {
  // Found by tests/wasm/hostile.test.js: q·step overflowed for q = (max,
  // −max, max, 1) and normalizing gave NaN; the result is q/‖q‖ advanced.
  using T = TestType;
  using Q = quaternion<T>;
  const T big = std::numeric_limits<T>::max(), d = std::numeric_limits<T>::denorm_min();
  const vec3<T> omega{T(0.25), T(-0.5), T(1)};
  for (const Q& q : {Q::from_wxyz(big, -big, big, 1), Q::from_wxyz(d, 0, -3 * d, d), Q::from_wxyz(0, big / 2, 0, big)}) {
    CAPTURE(q.w, q.x, q.y, q.z);
    for (velocity_frame f : {velocity_frame::body, velocity_frame::world}) {
      const auto r = try_integrate(q, omega, T(0.5), f);
      REQUIRE(r.has_value());
      CHECK(is_unit(*r));
      CHECK(sign_free_distance(*r, integrate(normalized(q), omega, T(0.5), f)) <= eps<T>(4));
    }
  }
}

TEMPLATE_TEST_CASE("a velocity_frame outside the enum is reported by try_integrate and try_angular_velocity", "[integrate][edge]",
                   float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const velocity_frame bad = static_cast<velocity_frame>(2);
  const result<Q> i = try_integrate(Q::identity(), vec3<T>{1, 0, 0}, T(0.1), bad);
  REQUIRE_FALSE(i.has_value());
  CHECK(i.error().code == errc::invalid_argument);
  CHECK(std::string(i.error().message).rfind("integrate: `frame`", 0) == 0);
  const result<vec3<T>> w = try_angular_velocity(Q::identity(), Q::from_wxyz(1, T(0.1), 0, 0), T(0.1), bad);
  REQUIRE_FALSE(w.has_value());
  CHECK(std::string(w.error().message).rfind("angular_velocity: `frame`", 0) == 0);
  // The unchecked forms treat it as world, documented.
  CHECK(integrate(Q::identity(), vec3<T>{1, 0, 0}, T(0.1), bad) == integrate(Q::identity(), vec3<T>{1, 0, 0}, T(0.1), velocity_frame::world));
}
