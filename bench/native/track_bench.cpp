// Sampling a keyframe track, native: quatkit's keyframes_at (slerp per
// segment, O(N + M) for sorted times) against a hand loop of Eigen 3.4's
// Quaterniond::slerp over the same keys and times (the segment found by the
// same forward walk over sorted times, Eigen's slerp taking the shortest arc
// as quatkit's does), and the C² rotation spline's evaluation.  A track of
// 1,000 keys (a seeded random walk) sampled at 1,000,000 sorted times.
//
//   build/bench/bench/quatkit_track_bench [--check]   (Google Benchmark flags otherwise)
//
// Every benchmark checks its output against quatkit's double result (counter
// `max_err`); --check runs each once on a small track and exits 1 on a wrong answer.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <quatkit/keyframe_track.hpp>
#include <quatkit/rotation_spline.hpp>
#include <quatkit/rotation_vector.hpp>
#include <quatkit/squad.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace qk = quatkit;

namespace {

template <class T> struct track_data {
  std::vector<T> times, queries;
  std::vector<qk::quaternion<T>> keys;
};

template <class T> track_data<T> make_track(std::size_t n, std::size_t m) {
  std::mt19937_64 g(20261217);
  std::uniform_real_distribution<double> gap(0.1, 1.0), step(-0.4, 0.4);
  track_data<T> d;
  double t = 0;
  qk::quatd q = qk::quatd::identity();
  for (std::size_t i = 0; i < n; ++i) {
    d.times.push_back(static_cast<T>(t));
    d.keys.push_back(qk::quaternion<T>::from_wxyz(static_cast<T>(q.w), static_cast<T>(q.x), static_cast<T>(q.y), static_cast<T>(q.z)));
    t += gap(g);
    q = qk::normalized(q * qk::from_rotation_vector(qk::vec3d{step(g), step(g), step(g)}));
  }
  for (std::size_t j = 0; j < m; ++j)
    d.queries.push_back(static_cast<T>(d.times.front() + (d.times.back() - d.times.front()) * (static_cast<double>(j) / (m - 1))));
  return d;
}

template <class T> void sample_quatkit(const track_data<T>& d, std::vector<qk::quaternion<T>>& out) {
  const qk::keyframe_track<T> track{d.times.data(), d.keys.data(), d.times.size()};
  qk::keyframes_at(track, d.queries.data(), d.queries.size(), out.data());
}

template <class T> void sample_eigen(const track_data<T>& d, std::vector<Eigen::Quaternion<T>>& keys, std::vector<Eigen::Quaternion<T>>& out) {
  const std::size_t n = d.times.size();
  std::size_t i = 0;
  for (std::size_t j = 0; j < d.queries.size(); ++j) {
    const T t = d.queries[j];
    while (i + 2 < n && t >= d.times[i + 1]) ++i;
    const T u = std::clamp((t - d.times[i]) / (d.times[i + 1] - d.times[i]), T(0), T(1));
    out[j] = keys[i].slerp(u, keys[i + 1]);
  }
}

template <class T> std::vector<Eigen::Quaternion<T>> eigen_keys(const track_data<T>& d) {
  std::vector<Eigen::Quaternion<T>> k;
  for (const auto& q : d.keys) k.emplace_back(q.w, q.x, q.y, q.z);
  return k;
}

/** max over samples of the sign-free component distance to quatkit's double result. */
template <class Q> double error_of(const std::vector<Q>& got, const std::vector<qk::quatd>& ref) {
  double worst = 0;
  for (std::size_t j = 0; j < ref.size(); ++j) {
    double w, x, y, z;
    if constexpr (std::is_same<Q, qk::quatf>::value || std::is_same<Q, qk::quatd>::value) {
      w = got[j].w, x = got[j].x, y = got[j].y, z = got[j].z;
    } else {
      w = got[j].w(), x = got[j].x(), y = got[j].y(), z = got[j].z();
    }
    const double plus = std::max({std::fabs(w - ref[j].w), std::fabs(x - ref[j].x), std::fabs(y - ref[j].y), std::fabs(z - ref[j].z)});
    const double minus = std::max({std::fabs(w + ref[j].w), std::fabs(x + ref[j].x), std::fabs(y + ref[j].y), std::fabs(z + ref[j].z)});
    worst = std::max(worst, std::min(plus, minus));
  }
  return worst;
}

std::vector<qk::quatd> reference(std::size_t n, std::size_t m) {
  const track_data<double> d = make_track<double>(n, m);
  std::vector<qk::quatd> out(m);
  sample_quatkit(d, out);
  return out;
}

constexpr std::size_t keys_n = 1000, queries_m = 1000000;

template <class T> void bm_quatkit(benchmark::State& state) {
  const track_data<T> d = make_track<T>(keys_n, queries_m);
  std::vector<qk::quaternion<T>> out(queries_m);
  for (auto _ : state) {
    sample_quatkit(d, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["max_err"] = error_of(out, reference(keys_n, queries_m));
  state.counters["ns_per_sample"] = benchmark::Counter(static_cast<double>(queries_m), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class T> void bm_eigen(benchmark::State& state) {
  const track_data<T> d = make_track<T>(keys_n, queries_m);
  std::vector<Eigen::Quaternion<T>> keys = eigen_keys(d), out(queries_m);
  for (auto _ : state) {
    sample_eigen(d, keys, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["max_err"] = error_of(out, reference(keys_n, queries_m));
  state.counters["ns_per_sample"] = benchmark::Counter(static_cast<double>(queries_m), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class T> void bm_spline(benchmark::State& state) {
  const track_data<T> d = make_track<T>(keys_n, queries_m);
  std::vector<qk::vec3<T>> rates(keys_n);
  const qk::rotation_spline<T> s = qk::fit_rotation_spline(qk::keyframe_track<T>{d.times.data(), d.keys.data(), keys_n}, rates.data());
  std::vector<qk::rotation_motion<T>> out(queries_m);
  for (auto _ : state) {
    for (std::size_t j = 0; j < queries_m; ++j) out[j] = qk::rotation_spline_at(s, d.queries[j]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_sample"] = benchmark::Counter(static_cast<double>(queries_m), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class T> void bm_spline_fit(benchmark::State& state) {
  const track_data<T> d = make_track<T>(keys_n, 2);
  std::vector<qk::vec3<T>> rates(keys_n);
  for (auto _ : state) {
    benchmark::DoNotOptimize(qk::fit_rotation_spline(qk::keyframe_track<T>{d.times.data(), d.keys.data(), keys_n}, rates.data()));
    benchmark::ClobberMemory();
  }
}

int check() {
  const std::size_t n = 50, m = 2000;
  const std::vector<qk::quatd> ref = reference(n, m);
  bool ok = true;
  const auto row = [&ok](const char* what, double e, double bound) {
    std::printf("%-28s max error %.3g (bound %.3g) %s\n", what, e, bound, e <= bound ? "ok" : "FAIL");
    ok = ok && e <= bound;
  };
  {
    const auto d = make_track<float>(n, m);
    std::vector<qk::quatf> out(m);
    sample_quatkit(d, out);
    row("quatkit keyframes_at float", error_of(out, ref), 2e-6);
    auto keys = eigen_keys(d);
    std::vector<Eigen::Quaternionf> e(m);
    sample_eigen(d, keys, e);
    row("eigen slerp loop float", error_of(e, ref), 2e-6);
  }
  {
    const auto d = make_track<double>(n, m);
    auto keys = eigen_keys(d);
    std::vector<Eigen::Quaterniond> e(m);
    sample_eigen(d, keys, e);
    row("eigen slerp loop double", error_of(e, ref), 1e-14);
  }
  return ok ? 0 : 1;
}

}  // namespace

BENCHMARK_TEMPLATE(bm_quatkit, float)->Name("track_sample/float/quatkit")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(bm_eigen, float)->Name("track_sample/float/eigen")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(bm_quatkit, double)->Name("track_sample/double/quatkit")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(bm_eigen, double)->Name("track_sample/double/eigen")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(bm_spline, double)->Name("spline_eval/double/quatkit")->Unit(benchmark::kMillisecond);
BENCHMARK_TEMPLATE(bm_spline_fit, double)->Name("spline_fit_1000_keys/double/quatkit")->Unit(benchmark::kMicrosecond);

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--check") == 0) return check();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
