// Rigid-motion benchmarks: quatkit's rigid_batch.hpp and skinning.hpp
// kernels against Eigen 3.4 and GLM on the same arrays, timed by Google
// Benchmark (the targets: native at least as fast as Eigen).
//
//   transform 10⁶ points by one pose: quatkit transform_points, Eigen
//     Isometry3 * Vector3 over Map'd points, a GLM mat4 * vec4 loop;
//   dual-quaternion skinning of 10⁵ vertices × 4 influences (glTF layout:
//     uint16 joints, float weights summing to 1): quatkit skin_dual_quaternion
//     against the same algorithm (Kavan et al. 2007) written by hand with
//     Eigen quaternions; and quatkit skin_linear.
//
// Each benchmark reports `max_err`: the largest difference of its output from
// quatkit's scalar functions (transform_point; blend_dual_quaternions then
// transform_point) on the same inputs, so a fast wrong loop shows.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <glm/glm.hpp>

#include <quatkit/dual_quaternion.hpp>
#include <quatkit/pose.hpp>
#include <quatkit/rigid_batch.hpp>
#include <quatkit/skinning.hpp>
#include <quatkit/trs.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace qk = quatkit;

namespace {

struct scene {
  std::vector<float> points, out;
  qk::pose<float> pose;
  // skinning
  std::vector<float> positions, weights, skinned;
  std::vector<std::uint16_t> joints;
  std::vector<qk::pose<float>> bones;
  std::vector<qk::dual_quaternion<float>> bone_dqs;
  std::vector<qk::mat4<float>> bone_mats;
};

qk::quaternion<float> random_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n;
  const double w = n(g), x = n(g), y = n(g), z = n(g), s = std::sqrt(w * w + x * x + y * y + z * z);
  return qk::quaternion<float>::from_wxyz(float(w / s), float(x / s), float(y / s), float(z / s));
}

scene& data() {
  static scene s = [] {
    scene d;
    std::mt19937_64 g(2026);
    std::uniform_real_distribution<float> u(-1, 1);
    const std::size_t n = 1000000, v = 100000, nb = 64;
    d.points.resize(3 * n);
    for (float& c : d.points) c = u(g);
    d.out.resize(3 * n);
    d.pose = {random_unit(g), {u(g), u(g), u(g)}};
    d.positions.resize(3 * v);
    for (float& c : d.positions) c = u(g);
    d.skinned.resize(3 * v);
    std::uniform_int_distribution<int> bone(0, int(nb) - 1);
    std::uniform_real_distribution<float> w01(0.05f, 1);
    for (std::size_t i = 0; i < v; ++i) {
      float w[4], total = 0;
      for (int k = 0; k < 4; ++k) {
        w[k] = w01(g);
        total += w[k];
        d.joints.push_back(static_cast<std::uint16_t>(bone(g)));
      }
      for (int k = 0; k < 4; ++k) d.weights.push_back(w[k] / total);
    }
    for (std::size_t b = 0; b < nb; ++b) {
      d.bones.push_back({random_unit(g), {u(g), u(g), u(g)}});
      d.bone_dqs.push_back(qk::from_pose(d.bones.back()));
      d.bone_mats.push_back(qk::to_mat4(d.bones.back()));
    }
    return d;
  }();
  return s;
}

double transform_error(const scene& d, const float* out) {
  double e = 0;
  for (std::size_t i = 0; i < d.points.size() / 3; i += 97) {
    const qk::vec3<float> y = qk::transform_point(d.pose, qk::vec3<float>{d.points[3 * i], d.points[3 * i + 1], d.points[3 * i + 2]});
    e = std::fmax(e, std::fabs(out[3 * i] - y.x));
    e = std::fmax(e, std::fabs(out[3 * i + 1] - y.y));
    e = std::fmax(e, std::fabs(out[3 * i + 2] - y.z));
  }
  return e;
}

double skin_error(const scene& d, const float* out) {
  double e = 0;
  for (std::size_t v = 0; v < d.positions.size() / 3; v += 31) {
    qk::dual_quaternion<float> infl[4];
    float w[4];
    for (int k = 0; k < 4; ++k) {
      infl[k] = d.bone_dqs[d.joints[4 * v + k]];
      w[k] = d.weights[4 * v + k];
    }
    const qk::pose<float> p = qk::to_pose(qk::blend_dual_quaternions(infl, w, 4));
    const qk::vec3<float> y = qk::transform_point(p, qk::vec3<float>{d.positions[3 * v], d.positions[3 * v + 1], d.positions[3 * v + 2]});
    e = std::fmax(e, std::fabs(out[3 * v] - y.x));
    e = std::fmax(e, std::fabs(out[3 * v + 1] - y.y));
    e = std::fmax(e, std::fabs(out[3 * v + 2] - y.z));
  }
  return e;
}

void transform_quatkit(benchmark::State& state) {
  scene& d = data();
  const std::size_t n = d.points.size() / 3;
  for (auto _ : state) {
    qk::transform_points(d.pose, d.points.data(), d.out.data(), n);
    benchmark::DoNotOptimize(d.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["max_err"] = transform_error(d, d.out.data());
}

void transform_eigen(benchmark::State& state) {
  scene& d = data();
  const std::size_t n = d.points.size() / 3;
  Eigen::Isometry3f iso = Eigen::Isometry3f::Identity();
  iso.linear() = Eigen::Quaternionf(d.pose.rotation.w, d.pose.rotation.x, d.pose.rotation.y, d.pose.rotation.z).toRotationMatrix();
  iso.translation() = Eigen::Vector3f(d.pose.translation.x, d.pose.translation.y, d.pose.translation.z);
  for (auto _ : state) {
    Eigen::Map<const Eigen::Matrix3Xf> in(d.points.data(), 3, static_cast<Eigen::Index>(n));
    Eigen::Map<Eigen::Matrix3Xf> out(d.out.data(), 3, static_cast<Eigen::Index>(n));
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(n); ++i) out.col(i) = iso * in.col(i);
    benchmark::DoNotOptimize(d.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["max_err"] = transform_error(d, d.out.data());
}

void transform_glm(benchmark::State& state) {
  scene& d = data();
  const std::size_t n = d.points.size() / 3;
  const qk::mat4<float> m = qk::to_mat4(d.pose);
  glm::mat4 gm;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) gm[c][r] = m.m[static_cast<std::size_t>(4 * c + r)];
  for (auto _ : state) {
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec4 y = gm * glm::vec4(d.points[3 * i], d.points[3 * i + 1], d.points[3 * i + 2], 1.0f);
      d.out[3 * i] = y.x;
      d.out[3 * i + 1] = y.y;
      d.out[3 * i + 2] = y.z;
    }
    benchmark::DoNotOptimize(d.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["max_err"] = transform_error(d, d.out.data());
}

void skin_dq_quatkit(benchmark::State& state) {
  scene& d = data();
  const std::size_t n = d.positions.size() / 3;
  for (auto _ : state) {
    qk::skin_dual_quaternion(d.positions.data(), d.joints.data(), d.weights.data(), n, d.bone_dqs.data(), d.skinned.data());
    benchmark::DoNotOptimize(d.skinned.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["max_err"] = skin_error(d, d.skinned.data());
}

/// DLB by hand with Eigen: blend real and dual quaternions (sign-aligned to
/// the first), normalize, rotate by the real part, add 2 d r*.
void skin_dq_eigen(benchmark::State& state) {
  scene& d = data();
  const std::size_t n = d.positions.size() / 3;
  std::vector<Eigen::Quaternionf> real, dual;
  for (const auto& b : d.bone_dqs) {
    real.emplace_back(b.real.w, b.real.x, b.real.y, b.real.z);
    dual.emplace_back(b.dual.w, b.dual.x, b.dual.y, b.dual.z);
  }
  for (auto _ : state) {
    for (std::size_t v = 0; v < n; ++v) {
      const std::uint16_t* j = &d.joints[4 * v];
      const float* w = &d.weights[4 * v];
      const Eigen::Quaternionf& pivot = real[j[0]];
      Eigen::Vector4f r = Eigen::Vector4f::Zero(), du = Eigen::Vector4f::Zero();
      for (int k = 0; k < 4; ++k) {
        const float wk = real[j[k]].coeffs().dot(pivot.coeffs()) < 0 ? -w[k] : w[k];
        r += wk * real[j[k]].coeffs();
        du += wk * dual[j[k]].coeffs();
      }
      const float inv = 1.0f / r.norm();
      const Eigen::Quaternionf rq(r * inv), dq(du * inv);
      const Eigen::Vector3f p(d.positions[3 * v], d.positions[3 * v + 1], d.positions[3 * v + 2]);
      const Eigen::Vector3f t = 2.0f * (dq * rq.conjugate()).vec();
      const Eigen::Vector3f y = rq * p + t;
      d.skinned[3 * v] = y.x();
      d.skinned[3 * v + 1] = y.y();
      d.skinned[3 * v + 2] = y.z();
    }
    benchmark::DoNotOptimize(d.skinned.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  state.counters["max_err"] = skin_error(d, d.skinned.data());
}

void skin_linear_quatkit(benchmark::State& state) {
  scene& d = data();
  const std::size_t n = d.positions.size() / 3;
  for (auto _ : state) {
    qk::skin_linear(d.positions.data(), d.joints.data(), d.weights.data(), n, d.bone_mats.data(), d.skinned.data());
    benchmark::DoNotOptimize(d.skinned.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

}  // namespace

BENCHMARK(transform_quatkit)->Unit(benchmark::kMillisecond);
BENCHMARK(transform_eigen)->Unit(benchmark::kMillisecond);
BENCHMARK(transform_glm)->Unit(benchmark::kMillisecond);
BENCHMARK(skin_dq_quatkit)->Unit(benchmark::kMillisecond);
BENCHMARK(skin_dq_eigen)->Unit(benchmark::kMillisecond);
BENCHMARK(skin_linear_quatkit)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
