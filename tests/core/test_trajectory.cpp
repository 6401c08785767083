// Trajectories (trajectory.hpp), float and double: the fourth-order Magnus
// integrator's order (error ratio ≈ 16 when the step halves) against an
// analytic trajectory, body and world frames; angular velocity along samples
// (exact for a constant rate, second order otherwise, ends included).
#include <quatkit/trajectory.hpp>

#include <quatkit/integrate.hpp>
#include <quatkit/keyframe_track.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/rotation_vector.hpp>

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
using quatkit_test::LD;
using quatkit_test::sign_free_distance;
using quatkit_test::type_name;

namespace {

// q(t) = q₀ · exp(a t) · exp(b t²) (rotation vectors a t and b t²): its body
// rate is ω_b(t) = rotate(exp(−b t²), a) + 2 t b, and ω_w = rotate(q(t), ω_b).
template <class T> struct analytic_motion {
  quaternion<T> q0;
  vec3<T> a, b;
  quaternion<T> at(T t) const { return normalized(q0 * from_rotation_vector(t * a) * from_rotation_vector((t * t) * b)); }
  vec3<T> body_rate(T t) const { return rotate(conjugate(from_rotation_vector((t * t) * b)), a) + (2 * t) * b; }
  vec3<T> world_rate(T t) const { return rotate(at(t), body_rate(t)); }
};

template <class T> LD vdiff(const vec3<T>& u, const vec3<T>& v) {
  return std::fmax(std::fabs(LD(u.x) - v.x), std::fmax(std::fabs(LD(u.y) - v.y), std::fabs(LD(u.z) - v.z)));
}

}  // namespace

TEST_CASE("Magnus integration of ω(t): fourth order (error ÷ 16 per halving), body and world", "[trajectory]") {
  quatkit_test::rng g(16);
  for (velocity_frame frame : {velocity_frame::body, velocity_frame::world}) {
    for (int c = 0; c < 5; ++c) {
      const analytic_motion<double> m{g.unit_quaternion<double>(), 1.5 * g.unit_vector<double>(), 0.8 * g.unit_vector<double>()};
      const auto omega = [&](double t) { return frame == velocity_frame::body ? m.body_rate(t) : m.world_rate(t); };
      const double t0 = 0.1, t1 = 2.1;
      const quatd exact = m.at(t1);
      double errors[4];
      for (int k = 0; k < 4; ++k) {
        const std::size_t steps = std::size_t(10) << k;
        errors[k] = static_cast<double>(sign_free_distance(integrate_angular_velocity(m.at(t0), omega, t0, t1, steps, frame), exact));
      }
      INFO((frame == velocity_frame::body ? "body" : "world") << " case " << c << ": errors " << errors[0] << " " << errors[1] << " "
                                                               << errors[2] << " " << errors[3]);
      for (int k = 0; k + 1 < 4; ++k) CHECK(errors[k] / errors[k + 1] == Approx(16).epsilon(0.15));
      if (c == 0)
        std::printf("magnus4 %s: error %.3g at 10 steps, ratio per halving %.2f %.2f %.2f\n",
                    frame == velocity_frame::body ? "body" : "world", errors[0], errors[0] / errors[1], errors[1] / errors[2],
                    errors[2] / errors[3]);
    }
  }
}

TEMPLATE_TEST_CASE("Magnus integration: a constant ω is integrated exactly (it is integrate's step)", "[trajectory]", float, double) {
  using T = TestType;
  quatkit_test::rng g(3);
  for (int c = 0; c < 100; ++c) {
    const quaternion<T> q0 = g.unit_quaternion<T>();
    const vec3<T> w = g.vector<T>(2.0);
    for (velocity_frame frame : {velocity_frame::body, velocity_frame::world}) {
      const quaternion<T> one = integrate_angular_velocity(q0, [&](T) { return w; }, T(0), T(1), 1, frame);
      CHECK(sign_free_distance(one, integrate(q0, w, T(1), frame)) <= eps<T>(8));
      const quaternion<T> many = integrate_angular_velocity(q0, [&](T) { return w; }, T(0), T(1), 50, frame);
      CHECK(sign_free_distance(many, integrate(q0, w, T(1), frame)) <= eps<T>(200));
    }
  }
}

TEMPLATE_TEST_CASE("Magnus integration: checked form", "[trajectory]", float, double) {
  using T = TestType;
  const auto w = [](T t) { return vec3<T>{t, 0, 0}; };
  const quaternion<T> q = quaternion<T>::identity();
  CHECK(try_integrate_angular_velocity(q, w, T(0), T(1), 0, velocity_frame::body).error().code == errc::invalid_argument);
  CHECK(try_integrate_angular_velocity(quaternion<T>::zero(), w, T(0), T(1), 4, velocity_frame::body).error().code == errc::zero_norm);
  CHECK(try_integrate_angular_velocity(q, w, T(0), std::numeric_limits<T>::infinity(), 4, velocity_frame::body).error().code ==
        errc::non_finite);
  const auto bad = [](T t) { return vec3<T>{t > T(0.5) ? std::numeric_limits<T>::quiet_NaN() : T(0), 0, 0}; };
  const auto r = try_integrate_angular_velocity(q, bad, T(0), T(1), 4, velocity_frame::world);
  CHECK(r.error().code == errc::non_finite);
  CHECK(r.error().position == 2);
  CHECK(try_integrate_angular_velocity(q, w, T(0), T(1), 4, velocity_frame::body).has_value());
  // ω·h overflowing from finite input: the checked form reports it, the step treats it as no rotation
  const auto huge = [](T) { return vec3<T>{std::numeric_limits<T>::max(), 0, 0}; };
  CHECK(try_integrate_angular_velocity(q, huge, T(0), T(8), 2, velocity_frame::body).error().code == errc::non_finite);
  const quaternion<T> step = magnus4_step(q, huge(T(0)), vec3<T>{0, std::numeric_limits<T>::max(), 0}, T(8), velocity_frame::world);
  CHECK(step == quaternion<T>::identity());
}

TEMPLATE_TEST_CASE("sampled angular velocity: exact for a constant rate, unequal spacing, both frames, ends included", "[trajectory]",
                   float, double) {
  using T = TestType;
  quatkit_test::rng g(21);
  LD worst = 0;
  for (int c = 0; c < 100; ++c) {
    const quaternion<T> q0 = g.unit_quaternion<T>();
    const vec3<T> w = g.vector<T>(1.0);
    std::vector<T> times;
    std::vector<quaternion<T>> samples;
    T t = 0;
    for (int i = 0; i < 2 + c % 7; ++i) {
      times.push_back(t);
      samples.push_back(g.uniform() < 0.5 ? -integrate_body(q0, w, t) : integrate_body(q0, w, t));  // signs do not matter
      t += static_cast<T>(g.uniform(0.05, 0.4));
    }
    const keyframe_track<T> track{times.data(), samples.data(), times.size()};
    std::vector<vec3<T>> body(times.size()), world(times.size());
    REQUIRE(try_sampled_angular_velocities(track, velocity_frame::body, body.data()).has_value());
    sampled_angular_velocities(track, velocity_frame::world, world.data());
    for (std::size_t i = 0; i < times.size(); ++i) {
      quatkit_test::keep_worst(worst, vdiff(body[i], w));
      CHECK(vdiff(world[i], rotate(normalized(samples[i]), w)) <= eps<T>(64) * 20);
    }
  }
  std::printf("accuracy sampled_angular_velocities constant rate %s: %.3g rad/s\n", type_name<T>(), static_cast<double>(worst));
  CHECK(worst <= eps<T>(64) * 20);  // differences of samples ~0.05 s apart: ε/h amplification
}

TEST_CASE("sampled angular velocity: second order (error ÷ 4 per halving of the spacing), interior and ends", "[trajectory]") {
  quatkit_test::rng g(22);
  const analytic_motion<double> m{g.unit_quaternion<double>(), 1.2 * g.unit_vector<double>(), 0.7 * g.unit_vector<double>()};
  double interior[3], ends[3];
  for (int k = 0; k < 3; ++k) {
    const double h = 0.04 / double(1 << k);
    std::vector<double> times;
    std::vector<quatd> samples;
    for (int i = 0; i <= 20 << k; ++i) {
      const double t = 0.3 + i * h + (i % 2 == 1 ? 0.3 * h : 0.0);  // unequal spacing: 1.3h, 0.7h, 1.3h, …
      times.push_back(t);
      samples.push_back(m.at(t));
    }
    std::vector<vec3d> w(times.size());
    sampled_angular_velocities(keyframe_track<double>{times.data(), samples.data(), times.size()}, velocity_frame::body, w.data());
    interior[k] = static_cast<double>(vdiff(w[w.size() / 2], m.body_rate(times[w.size() / 2])));
    ends[k] = static_cast<double>(std::fmax(vdiff(w.front(), m.body_rate(times.front())), vdiff(w.back(), m.body_rate(times.back()))));
  }
  std::printf("sampled_angular_velocities error ratios per halving: interior %.2f %.2f, ends %.2f %.2f\n", interior[0] / interior[1],
              interior[1] / interior[2], ends[0] / ends[1], ends[1] / ends[2]);
  CHECK(interior[0] / interior[1] == Approx(4).epsilon(0.25));
  CHECK(interior[1] / interior[2] == Approx(4).epsilon(0.25));
  CHECK(ends[0] / ends[1] == Approx(4).epsilon(0.25));
  CHECK(ends[1] / ends[2] == Approx(4).epsilon(0.25));
}

TEMPLATE_TEST_CASE("sampled angular velocity: checked form", "[trajectory]", float, double) {
  using T = TestType;
  const T times[2] = {0, 1};
  const quaternion<T> q[2] = {quaternion<T>::identity(), from_rotation_vector(vec3<T>{0, 0, 1})};
  vec3<T> out[2];
  CHECK(try_sampled_angular_velocities(keyframe_track<T>{times, q, 1}, velocity_frame::body, out).error().code == errc::invalid_argument);
  CHECK(try_sampled_angular_velocities(keyframe_track<T>{times, q, 2}, velocity_frame::body, static_cast<vec3<T>*>(nullptr)).error().code ==
        errc::invalid_argument);
  REQUIRE(try_sampled_angular_velocities(keyframe_track<T>{times, q, 2}, velocity_frame::body, out).has_value());
  CHECK(vdiff(out[0], vec3<T>{0, 0, 1}) <= eps<T>(4));
  CHECK(vdiff(out[1], vec3<T>{0, 0, 1}) <= eps<T>(4));
}
