// The native batch benchmarks: quatkit's kernels (quatkit/batch.hpp) against
// Eigen 3.4 and GLM on the same arrays, with a memory-bandwidth floor that
// moves the same bytes, timed by Google Benchmark.
//
// All data is interleaved in the layout the peers store natively: quaternions
// x y z w (Eigen's coeffs(), GLM's storage; quatkit's component_order::xyzw),
// vectors x y z, matrices 3×3 column-major.  Inputs are seeded random unit
// quaternions (normalize: random norms in [0.5, 2]) and vectors in [−1, 1]³.
//
// Every benchmark checks its own output: after timing, the maximum absolute
// component error against a reference computed in long double from the same
// (rounded) inputs is reported as the counter `max_err`.  With `--check=N`
// the program times nothing: it runs every kernel once on N elements and
// exits 1 if an error exceeds its bound (what `npm test` runs).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <quatkit/batch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace qk = quatkit;

namespace {

enum class op { rotate, multiply, slerp, normalize, to_mat3 };
enum class lib { quatkit, eigen, glm, floor };

const char* op_name(op o) {
  switch (o) {
    case op::rotate: return "rotate";
    case op::multiply: return "multiply";
    case op::slerp: return "slerp";
    case op::normalize: return "normalize";
    case op::to_mat3: return "to_mat3";
  }
  return "?";
}
const char* lib_name(lib l) {
  switch (l) {
    case lib::quatkit: return "quatkit";
    case lib::eigen: return "eigen";
    case lib::glm: return "glm";
    case lib::floor: return "floor";
  }
  return "?";
}

constexpr double slerp_t = 0.3;

/// Scalars per element: first input, second input (0: none), output.
struct shape {
  std::size_t a, b, out;
};
constexpr shape shape_of(op o) {
  switch (o) {
    case op::rotate: return {3, 0, 3};
    case op::multiply:
    case op::slerp: return {4, 4, 4};
    case op::normalize: return {4, 0, 4};
    case op::to_mat3: return {4, 0, 9};
  }
  return {0, 0, 0};
}

using ld = long double;

/// The reference: plain formulas in long double, written from the
/// definitions (not quatkit's code), rounded to double when stored.
struct ref {
  static void mul(const ld* a, const ld* b, ld* o) {  // xyzw Hamilton product
    o[3] = a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2];
    o[0] = a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1];
    o[1] = a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0];
    o[2] = a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3];
  }
  static void unit(ld* q) {
    const ld n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    for (int k = 0; k < 4; ++k) q[k] /= n;
  }
  /// v' = q v q*, as two Hamilton products.
  static void rotate(const ld* q, const ld* v, ld* o) {
    const ld p[4] = {v[0], v[1], v[2], 0}, c[4] = {-q[0], -q[1], -q[2], q[3]};
    ld t[4], r[4];
    mul(q, p, t);
    mul(t, c, r);
    for (int k = 0; k < 3; ++k) o[k] = r[k];
  }
  /// The textbook slerp on the shortest arc, θ from atan2 (accurate at every angle).
  static void slerp(const ld* a0, const ld* b0, ld t, ld* o) {
    ld a[4], b[4];
    std::copy(a0, a0 + 4, a);
    std::copy(b0, b0 + 4, b);
    unit(a);
    unit(b);
    ld d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (d < 0)
      for (ld& x : b) x = -x;
    ld s2 = 0, d2 = 0;
    for (int k = 0; k < 4; ++k) {
      s2 += (a[k] + b[k]) * (a[k] + b[k]);
      d2 += (a[k] - b[k]) * (a[k] - b[k]);
    }
    const ld theta = 2 * std::atan2(std::sqrt(d2), std::sqrt(s2));
    if (theta < 1e-9L) {
      for (int k = 0; k < 4; ++k) o[k] = (1 - t) * a[k] + t * b[k];
      unit(o);
      return;
    }
    const ld ka = std::sin((1 - t) * theta) / std::sin(theta), kb = std::sin(t * theta) / std::sin(theta);
    for (int k = 0; k < 4; ++k) o[k] = ka * a[k] + kb * b[k];
  }
  /// M_q, column-major (m[col*3 + row]), of q normalized.
  static void to_mat3(const ld* q0, ld* m) {
    ld q[4] = {q0[0], q0[1], q0[2], q0[3]};
    unit(q);
    const ld x = q[0], y = q[1], z = q[2], w = q[3];
    m[0] = 1 - 2 * (y * y + z * z);
    m[1] = 2 * (x * y + w * z);
    m[2] = 2 * (x * z - w * y);
    m[3] = 2 * (x * y - w * z);
    m[4] = 1 - 2 * (x * x + z * z);
    m[5] = 2 * (y * z + w * x);
    m[6] = 2 * (x * z + w * y);
    m[7] = 2 * (y * z - w * x);
    m[8] = 1 - 2 * (x * x + y * y);
  }
};

/// The inputs, output buffer and reference of one (operation, scalar type).
template <class T> struct dataset {
  op o;
  std::size_t capacity;
  T q[4];  // rotate's one quaternion, xyzw
  std::vector<T> a, b, out;
  std::vector<double> expected;

  dataset(op o_, std::size_t n) : o(o_), capacity(n) {
    const shape s = shape_of(o);
    std::mt19937_64 rng(20261216u + static_cast<unsigned>(o));
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> uni(-1, 1), scale(0.5, 2);
    auto random_quat = [&](T* p, double k) {
      double c[4], n2 = 0;
      for (double& x : c) {
        x = gauss(rng);
        n2 += x * x;
      }
      for (int i = 0; i < 4; ++i) p[i] = static_cast<T>(k * c[i] / std::sqrt(n2));
    };
    random_quat(q, 1);
    a.resize(s.a * n);
    b.resize(s.b * n);
    out.assign(s.out * n, T(0));
    for (std::size_t i = 0; i < n; ++i) {
      if (s.a == 3) {
        for (int k = 0; k < 3; ++k) a[3 * i + k] = static_cast<T>(uni(rng));
      } else {
        random_quat(&a[4 * i], o == op::normalize ? scale(rng) : 1);
      }
      if (s.b == 4) random_quat(&b[4 * i], 1);
    }
    expected.resize(s.out * n);
    ld ra[4], rb[4], ro[9], rq[4];
    for (int k = 0; k < 4; ++k) rq[k] = q[k];
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t k = 0; k < s.a; ++k) ra[k] = a[s.a * i + k];
      for (std::size_t k = 0; k < s.b; ++k) rb[k] = b[s.b * i + k];
      switch (o) {
        case op::rotate: ref::rotate(rq, ra, ro); break;
        case op::multiply: ref::mul(ra, rb, ro); break;
        case op::slerp: ref::slerp(ra, rb, static_cast<ld>(static_cast<T>(slerp_t)), ro); break;
        case op::normalize:
          std::copy(ra, ra + 4, ro);
          ref::unit(ro);
          break;
        case op::to_mat3: ref::to_mat3(ra, ro); break;
      }
      for (std::size_t k = 0; k < s.out; ++k) expected[s.out * i + k] = static_cast<double>(ro[k]);
    }
  }

  /// Max |out − expected| over the first n elements (NaN counts as infinite).
  double max_error(std::size_t n) const {
    double e = 0;
    const std::size_t m = shape_of(o).out * n;
    for (std::size_t k = 0; k < m; ++k) {
      const double d = std::fabs(static_cast<double>(out[k]) - expected[k]);
      if (!(d <= e)) e = std::isnan(d) ? INFINITY : d;
    }
    return e;
  }
};

template <class T> using equat = Eigen::Quaternion<T>;
template <class T> using evec3 = Eigen::Matrix<T, 3, 1>;
template <class T> using emat3 = Eigen::Matrix<T, 3, 3>;

template <class T> glm::qua<T> gload(const T* p) {
  glm::qua<T> q;
  static_assert(sizeof q == 4 * sizeof(T), "GLM quaternion is 4 packed scalars, x y z w");
  std::memcpy(static_cast<void*>(&q), p, sizeof q);
  return q;
}
template <class T> void gstore(T* p, const glm::qua<T>& q) { std::memcpy(p, static_cast<const void*>(&q), sizeof q); }

/// One call of the kernel of library L for operation O on the first n elements.
template <lib L, op O, class T> void kernel(dataset<T>& d, std::size_t n) {
  const T* a = d.a.data();
  const T* b = d.b.data();
  T* out = d.out.data();
  constexpr T t = static_cast<T>(slerp_t);
  if constexpr (L == lib::quatkit) {
    constexpr auto xyzw = qk::component_order::xyzw;
    if constexpr (O == op::rotate) qk::rotate_vectors(qk::quaternion<T>::from_xyzw(d.q[0], d.q[1], d.q[2], d.q[3]), a, out, n);
    if constexpr (O == op::multiply) qk::multiply_pairs(a, b, out, n, xyzw);
    if constexpr (O == op::slerp) qk::slerp_pairs(a, b, t, out, n, xyzw);
    if constexpr (O == op::normalize) qk::normalize(a, out, n, xyzw);
    if constexpr (O == op::to_mat3) qk::to_mat3(a, out, n, xyzw);
  } else if constexpr (L == lib::eigen) {
    using Q = Eigen::Map<const equat<T>>;
    using QO = Eigen::Map<equat<T>>;
    if constexpr (O == op::rotate) {
      const equat<T> q(Q{d.q});
      for (std::size_t i = 0; i < n; ++i) Eigen::Map<evec3<T>>(out + 3 * i) = q * Eigen::Map<const evec3<T>>(a + 3 * i);
    }
    if constexpr (O == op::multiply)
      for (std::size_t i = 0; i < n; ++i) QO(out + 4 * i) = Q(a + 4 * i) * Q(b + 4 * i);
    if constexpr (O == op::slerp)
      for (std::size_t i = 0; i < n; ++i) QO(out + 4 * i) = Q(a + 4 * i).slerp(t, Q(b + 4 * i));
    if constexpr (O == op::normalize)
      for (std::size_t i = 0; i < n; ++i) QO(out + 4 * i) = Q(a + 4 * i).normalized();
    if constexpr (O == op::to_mat3)
      for (std::size_t i = 0; i < n; ++i) Eigen::Map<emat3<T>>(out + 9 * i) = Q(a + 4 * i).toRotationMatrix();
  } else if constexpr (L == lib::glm) {
    if constexpr (O == op::rotate) {
      const glm::qua<T> q = gload(d.q);
      for (std::size_t i = 0; i < n; ++i) {
        const glm::vec<3, T> v(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
        const glm::vec<3, T> r = q * v;
        out[3 * i] = r.x;
        out[3 * i + 1] = r.y;
        out[3 * i + 2] = r.z;
      }
    }
    if constexpr (O == op::multiply)
      for (std::size_t i = 0; i < n; ++i) gstore(out + 4 * i, gload(a + 4 * i) * gload(b + 4 * i));
    if constexpr (O == op::slerp)
      for (std::size_t i = 0; i < n; ++i) gstore(out + 4 * i, glm::slerp(gload(a + 4 * i), gload(b + 4 * i), t));
    if constexpr (O == op::normalize)
      for (std::size_t i = 0; i < n; ++i) gstore(out + 4 * i, glm::normalize(gload(a + 4 * i)));
    if constexpr (O == op::to_mat3)
      for (std::size_t i = 0; i < n; ++i) {
        const glm::mat<3, 3, T> m = glm::mat3_cast(gload(a + 4 * i));
        std::memcpy(out + 9 * i, &m[0][0], 9 * sizeof(T));
      }
  } else {
    // The floor: the same bytes read and written, with no arithmetic to speak of.
    if constexpr (O == op::rotate || O == op::normalize) std::memcpy(out, a, shape_of(O).a * n * sizeof(T));
    if constexpr (O == op::multiply || O == op::slerp)
      for (std::size_t k = 0; k < 4 * n; ++k) out[k] = a[k] + b[k];
    if constexpr (O == op::to_mat3)
      for (std::size_t i = 0; i < n; ++i)
        for (std::size_t k = 0; k < 9; ++k) out[9 * i + k] = a[4 * i + (k & 3)];
  }
  benchmark::ClobberMemory();
}

/// The error bound `--check` enforces: quatkit's stated accuracy, and a
/// looser bound for the peers (their slerp uses acos: ~1e-5 in float near 0°),
/// which still catches a wrong convention or layout (errors of order 1).
template <class T> double bound(lib l) {
  const bool f = sizeof(T) == 4;
  if (l == lib::quatkit) return f ? 1e-6 : 1e-14;
  return f ? 1e-4 : 1e-10;
}

struct entry {
  std::string name;
  lib l;
  op o;
  bool is_float;
  std::function<void(std::size_t)> run;
  std::function<double(std::size_t)> error;
  double bound;
};

std::vector<entry>& registry() {
  static std::vector<entry> r;
  return r;
}

template <class T> dataset<T>& data_for(op o, std::size_t n) {
  static std::map<int, std::unique_ptr<dataset<T>>> sets;
  auto& p = sets[static_cast<int>(o)];
  if (!p || p->capacity < n) p = std::make_unique<dataset<T>>(o, n);
  return *p;
}

// The largest N of the run per dataset: each is made once, at that size.
std::size_t max_n = 0;        // every (operation, type)
std::size_t max_n_sweep = 0;  // the swept one, float rotate
std::size_t capacity(op o, bool is_float) { return o == op::rotate && is_float ? std::max(max_n, max_n_sweep) : max_n; }

template <lib L, op O, class T> void add(const char* type) {
  entry e;
  e.name = std::string(op_name(O)) + "/" + type + "/" + lib_name(L);
  e.l = L;
  e.o = O;
  e.is_float = sizeof(T) == 4;
  e.run = [](std::size_t n) { kernel<L, O, T>(data_for<T>(O, std::max(n, capacity(O, sizeof(T) == 4))), n); };
  e.error = [](std::size_t n) { return data_for<T>(O, std::max(n, capacity(O, sizeof(T) == 4))).max_error(n); };
  e.bound = bound<T>(L);
  registry().push_back(std::move(e));
}

template <op O, class T> void add_all(const char* type) {
  add<lib::quatkit, O, T>(type);
  add<lib::eigen, O, T>(type);
  add<lib::glm, O, T>(type);
  add<lib::floor, O, T>(type);
}

template <class T> void add_type(const char* type) {
  add_all<op::rotate, T>(type);
  add_all<op::multiply, T>(type);
  add_all<op::slerp, T>(type);
  add_all<op::normalize, T>(type);
  add_all<op::to_mat3, T>(type);
}

int check(std::size_t n) {
  max_n = n;
  int failures = 0;
  std::printf("%-26s %12s %12s\n", "kernel", "max error", "bound");
  for (const entry& e : registry()) {
    if (e.l == lib::floor) continue;
    e.run(n);
    const double err = e.error(n);
    const bool ok = err <= e.bound;
    failures += !ok;
    std::printf("%-26s %12.3g %12.3g %s\n", e.name.c_str(), err, e.bound, ok ? "ok" : "FAIL");
  }
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  add_type<float>("f32");
  add_type<double>("f64");
  std::vector<std::size_t> sizes = {1000, 1000000};
  std::vector<std::size_t> sweep = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000};
  bool do_sweep = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--check=", 0) == 0) return check(std::stoul(a.substr(8)));
    if (a == "--no-sweep") do_sweep = false;
  }
  max_n = sizes.back();
  max_n_sweep = do_sweep ? sweep.back() : 0;
  for (const entry& e : registry()) {
    // The sweep: float rotate only (the cheapest kernel shows the growth most clearly).
    const bool swept = do_sweep && e.o == op::rotate && e.is_float;
    for (std::size_t n : swept ? sweep : sizes) {
      const std::string name = e.name + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(name.c_str(), [&e, n](benchmark::State& state) {
        e.error(0);  // makes the dataset (and its reference) before the timing starts
        for (auto _ : state) e.run(n);
        state.counters["n"] = static_cast<double>(n);
        state.counters["max_err"] = e.l == lib::floor ? -1 : e.error(n);
      });
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
