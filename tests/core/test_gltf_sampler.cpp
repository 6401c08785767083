// glTF 2.0 rotation samplers (gltf_sampler.hpp), float (what glTF stores) and
// double, against a direct long-double transcription of the formulas of the
// glTF 2.0 specification, Appendix C, evaluated on the same accessor data.
#include <quatkit/gltf_sampler.hpp>

#include <quatkit/rotation_vector.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"
#include "reference.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::LD;
using quatkit_test::type_name;

namespace {

// An animation sampler's accessors as glTF stores them: times, and x y z w per
// value (with in- and out-tangents around each value for CUBICSPLINE).
template <class T> struct accessors {
  std::vector<T> input, output;
};

template <class T> accessors<T> make_accessors(quatkit_test::rng& g, std::size_t n, gltf_interpolation mode) {
  accessors<T> a;
  double t = g.uniform(0, 1);
  quaternion<double> q = g.unit_quaternion<double>();
  const auto push = [&a](const quaternion<double>& v) {
    for (double c : {v.x, v.y, v.z, v.w}) a.output.push_back(static_cast<T>(c));
  };
  for (std::size_t k = 0; k < n; ++k) {
    a.input.push_back(static_cast<T>(t));
    t += g.uniform(0.05, 1.5);
    if (g.uniform() < 0.3) q = -q;  // sign flips between keys: LINEAR must take the short way anyway
    const quaternion<double> v = normalized(q);
    if (mode == gltf_interpolation::cubic_spline) push(g.any_quaternion<double>(1.0));  // in-tangent a_k
    push(v);
    if (mode == gltf_interpolation::cubic_spline) push(g.any_quaternion<double>(1.0));  // out-tangent b_k
    q = q * from_rotation_vector(g.vector<double>(0.9));
  }
  return a;
}

template <class T> quaternion<LD> quat_at(const std::vector<T>& out, std::size_t offset) {
  return quaternion<LD>::from_xyzw(out[offset], out[offset + 1], out[offset + 2], out[offset + 3]);
}

// The specification's formulas, transcribed, in long double (t_k < t_c < t_{k+1}).
template <class T> quaternion<LD> spec_value(const accessors<T>& a, gltf_interpolation mode, LD tc) {
  std::size_t k = 0;
  while (k + 2 < a.input.size() && !(tc < a.input[k + 1])) ++k;
  const LD td = static_cast<LD>(a.input[k + 1]) - a.input[k];
  const LD t = (tc - a.input[k]) / td;
  if (mode == gltf_interpolation::step) return quat_at(a.output, 4 * k);
  if (mode == gltf_interpolation::linear) {
    const quaternion<LD> vk = quat_at(a.output, 4 * k), vk1 = quat_at(a.output, 4 * (k + 1));
    const LD d = dot(vk, vk1);
    const LD angle = std::acos(std::fabs(d)), s = d / std::fabs(d);
    return (std::sin(angle * (1 - t)) / std::sin(angle)) * vk + (s * std::sin(angle * t) / std::sin(angle)) * vk1;
  }
  const quaternion<LD> vk = quat_at(a.output, 12 * k + 4), bk = quat_at(a.output, 12 * k + 8);
  const quaternion<LD> vk1 = quat_at(a.output, 12 * (k + 1) + 4), ak1 = quat_at(a.output, 12 * (k + 1));
  const LD t2 = t * t, t3 = t2 * t;
  const quaternion<LD> v = (2 * t3 - 3 * t2 + 1) * vk + td * (t3 - 2 * t2 + t) * bk + (-2 * t3 + 3 * t2) * vk1 + td * (t3 - t2) * ak1;
  return v / quatkit_test::norm_ld(v);  // "MUST be normalized"
}

const char* mode_name(gltf_interpolation m) {
  return m == gltf_interpolation::step ? "STEP" : m == gltf_interpolation::linear ? "LINEAR" : "CUBICSPLINE";
}

}  // namespace

TEMPLATE_TEST_CASE("glTF samplers: the specification's formulas, on the accessor data as stored", "[gltf]", float, double) {
  using T = TestType;
  quatkit_test::rng g(2017);
  for (gltf_interpolation mode : {gltf_interpolation::step, gltf_interpolation::linear, gltf_interpolation::cubic_spline}) {
    LD worst = 0;
    for (int c = 0; c < 300; ++c) {
      const accessors<T> a = make_accessors<T>(g, 2 + static_cast<std::size_t>(c % 8), mode);
      const auto s = try_make_gltf_rotation_sampler(a.input.data(), a.input.size(), a.output.data(), a.output.size(), mode);
      REQUIRE(s.has_value());
      for (int k = 0; k < 30; ++k) {
        const T tc = static_cast<T>(g.uniform(a.input.front(), a.input.back()));
        if (tc <= a.input.front() || tc >= a.input.back()) continue;
        bool at_key = false;
        for (const T ti : a.input) at_key = at_key || ti == tc;
        if (at_key) continue;
        // LINEAR: the spec's formula is the slerp (our result is compared as is, sign included:
        // the spec's s factor and our shortest arc pick the same representative)
        const LD e = quatkit_test::max_abs_diff(gltf_sample(*s, tc), spec_value(a, mode, tc));
        quatkit_test::keep_worst(worst, e);
      }
    }
    std::printf("accuracy gltf %s vs the spec's formula in long double %s: %.3g\n", mode_name(mode), type_name<T>(),
                static_cast<double>(worst));
    // STEP is a copy; LINEAR is slerp (a few ulp, plus the time's rounding to u);
    // CUBICSPLINE sums four terms of size up to ~t_d·|tangent| before normalizing
    CHECK(worst <= (mode == gltf_interpolation::step ? LD(0) : eps<T>(mode == gltf_interpolation::linear ? 16 : 64)));
  }
}

TEMPLATE_TEST_CASE("glTF samplers: keyframe values as stored at key times and outside the range", "[gltf]", float, double) {
  using T = TestType;
  quatkit_test::rng g(7);
  for (gltf_interpolation mode : {gltf_interpolation::step, gltf_interpolation::linear, gltf_interpolation::cubic_spline}) {
    const std::size_t stride = gltf_output_stride(mode), value = mode == gltf_interpolation::cubic_spline ? 4 : 0;
    for (int c = 0; c < 50; ++c) {
      const accessors<T> a = make_accessors<T>(g, 2 + static_cast<std::size_t>(c % 6), mode);
      const gltf_rotation_sampler<T> s = *try_make_gltf_rotation_sampler(a.input.data(), a.input.size(), a.output.data(),
                                                                         a.output.size(), mode);
      for (std::size_t k = 0; k < a.input.size(); ++k) {
        const quaternion<T> stored = quaternion<T>::from_xyzw(a.output[stride * k + value], a.output[stride * k + value + 1],
                                                              a.output[stride * k + value + 2], a.output[stride * k + value + 3]);
        const quaternion<T> expected = mode == gltf_interpolation::cubic_spline ? normalized(stored) : stored;
        CHECK(gltf_sample(s, a.input[k]) == expected);
        if (k == 0) CHECK(gltf_sample(s, a.input[k] - 1) == expected);
        if (k + 1 == a.input.size()) CHECK(gltf_sample(s, a.input[k] + 1) == expected);
      }
    }
  }
}

TEMPLATE_TEST_CASE("glTF samplers: one keyframe, and the checked forms", "[gltf]", float, double) {
  using T = TestType;
  const T in1[1] = {T(0.5)};
  const T q1[4] = {0, 0, 0, 1};
  const auto single = try_make_gltf_rotation_sampler(in1, 1, q1, 4, gltf_interpolation::linear);
  REQUIRE(single.has_value());
  CHECK(gltf_sample(*single, T(7)) == quaternion<T>::identity());
  const T q12[12] = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0};
  CHECK(try_make_gltf_rotation_sampler(in1, 1, q12, 12, gltf_interpolation::cubic_spline).error().code == errc::invalid_argument);

  const T in[3] = {0, 1, 2};
  const T out[12] = {0, 0, 0, 1, 0, 0, T(0.6), T(0.8), 1, 0, 0, 0};
  CHECK(try_make_gltf_rotation_sampler(in, 3, out, 12, gltf_interpolation::linear).has_value());
  const auto short_output = try_make_gltf_rotation_sampler(in, 3, out, 11, gltf_interpolation::linear);
  CHECK(short_output.error().code == errc::invalid_argument);
  CHECK(std::string(short_output.error().message).find("4 scalars") != std::string::npos);
  CHECK(try_make_gltf_rotation_sampler(in, 3, out, 12, gltf_interpolation::cubic_spline).error().code == errc::invalid_argument);
  CHECK(try_make_gltf_rotation_sampler<T>(in, 0, out, 0, gltf_interpolation::step).error().code == errc::empty_input);
  const T unsorted[3] = {0, 2, 1}, duplicate[3] = {0, 1, 1};
  CHECK(try_make_gltf_rotation_sampler(unsorted, 3, out, 12, gltf_interpolation::step).error().position == 2);
  CHECK(std::string(try_make_gltf_rotation_sampler(duplicate, 3, out, 12, gltf_interpolation::step).error().message).find("duplicate") !=
        std::string::npos);
  T bad[12];
  std::copy(out, out + 12, bad);
  bad[5] = std::numeric_limits<T>::quiet_NaN();
  CHECK(try_make_gltf_rotation_sampler(in, 3, bad, 12, gltf_interpolation::linear).error().code == errc::non_finite);
  std::copy(out, out + 12, bad);
  bad[4] = bad[5] = bad[6] = bad[7] = 0;
  CHECK(try_make_gltf_rotation_sampler(in, 3, bad, 12, gltf_interpolation::linear).error().code == errc::zero_norm);
  bad[7] = 2;
  const auto non_unit = try_make_gltf_rotation_sampler(in, 3, bad, 12, gltf_interpolation::linear);
  CHECK(non_unit.error().code == errc::invalid_argument);
  CHECK(non_unit.error().position == 1);

  // CUBICSPLINE with v_k = −v_{k+1} and zero tangents: zero at the middle (the spec tells exporters
  // not to write this); the checked form says so, the unchecked one falls back to the identity.
  const T cubic[24] = {0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0};
  const gltf_rotation_sampler<T> opposite = *try_make_gltf_rotation_sampler(in, 2, cubic, 24, gltf_interpolation::cubic_spline);
  CHECK(try_gltf_sample(opposite, T(0.5)).error().code == errc::zero_norm);
  CHECK(gltf_sample(opposite, T(0.5)) == quaternion<T>::identity());
  CHECK(try_gltf_sample(opposite, T(0.25)).has_value());
  CHECK(try_gltf_sample(opposite, std::numeric_limits<T>::infinity()).error().code == errc::non_finite);
  CHECK(std::isnan(gltf_sample(opposite, std::numeric_limits<T>::quiet_NaN()).w));
}

TEMPLATE_TEST_CASE("glTF samplers: what fuzz_motion found — CUBICSPLINE tangents times a huge interval overflow", "[gltf][fuzz]",
                   float, double) {
  using T = TestType;
  const T td = std::numeric_limits<T>::max() / 2;
  const T input[2] = {0, td};
  const T m = std::numeric_limits<T>::max() / 4;  // out-tangent: t_d · m overflows
  const T output[24] = {0, 0, 0, 0, 0, 0, 0, 1, m, m, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0};
  const auto cubic = try_make_gltf_rotation_sampler(input, 2, output, 24, gltf_interpolation::cubic_spline);
  REQUIRE(cubic.has_value());
  const T t = td / 3;
  CHECK(try_gltf_sample(*cubic, t).error().code == errc::non_finite);
  // the unchecked form: the LINEAR value there
  const T linear_data[8] = {0, 0, 0, 1, 1, 0, 0, 0};
  const gltf_rotation_sampler<T> linear = *try_make_gltf_rotation_sampler(input, 2, linear_data, 8, gltf_interpolation::linear);
  CHECK(gltf_sample(*cubic, t) == gltf_sample(linear, t));
}
