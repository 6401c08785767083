// The kernels of batch_algebra.hpp and batch_conversions.hpp: element i of
// each equals its scalar function on element i bit for bit — in both
// component orders, float and double, for n in {0, 1, 7, all}, aligned or
// one scalar off, in place where the shapes allow — on seeded random inputs
// and the named edge cases (identity, 180°, −q, non-unit, tiny, huge, zero,
// NaN, infinity; gimbal lock for Euler; 180°, scaled, zero, reflected and
// NaN matrices).  No kernel writes outside its output.
#include <quatkit/batch_algebra.hpp>
#include <quatkit/batch_conversions.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <quatkit/axis_angle.hpp>
#include <quatkit/to_matrix.hpp>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

namespace {

constexpr component_order orders[] = {component_order::wxyz, component_order::xyzw};

using quatkit_test::batch_bit_exact;

template <class T> bool same(T got, T want) {
  if (std::memcmp(&got, &want, sizeof(T)) == 0) return true;
  if (batch_bit_exact) return false;
  if (std::isnan(got) || std::isnan(want)) return std::isnan(got) && std::isnan(want);
  return std::fabs(got - want) <= eps<T>(16) * std::fmax(T(1), std::fabs(want));
}

constexpr double sentinel = -1234.5;
constexpr std::size_t guard = 4;

// Interleaved scalars, `offset` scalars past the start of the storage (0 or 1: aligned or not), guards after.
template <class T> struct flat {
  std::vector<T> storage;
  std::size_t offset;
  T* data() { return storage.data() + offset; }
  const T* data() const { return storage.data() + offset; }
  bool guards_intact(std::size_t used) const {
    for (std::size_t i = 0; i < storage.size(); ++i)
      if ((i < offset || i >= offset + used) && storage[i] != T(sentinel)) return false;
    return true;
  }
};
template <class T> flat<T> blank(std::size_t count, std::size_t offset) { return {std::vector<T>(offset + count + guard, T(sentinel)), offset}; }
template <class T> flat<T> of_quats(const std::vector<quaternion<T>>& qs, component_order o, std::size_t offset) {
  flat<T> f = blank<T>(4 * qs.size(), offset);
  for (std::size_t i = 0; i < qs.size(); ++i) {
    const std::array<T, 4> a = o == component_order::wxyz ? qs[i].to_wxyz() : qs[i].to_xyzw();
    for (std::size_t k = 0; k < 4; ++k) f.data()[4 * i + k] = a[k];
  }
  return f;
}
template <class T, std::size_t W> flat<T> of_rows(const std::vector<std::array<T, W>>& rows, std::size_t offset) {
  flat<T> f = blank<T>(W * rows.size(), offset);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < W; ++k) f.data()[W * i + k] = rows[i][k];
  return f;
}
template <class T> std::array<T, 4> in_order(const quaternion<T>& q, component_order o) { return o == component_order::wxyz ? q.to_wxyz() : q.to_xyzw(); }
template <class T> std::array<T, 3> row(const vec3<T>& v) { return {v.x, v.y, v.z}; }

/// Counts the output scalars of elements [0, n) that differ from want(i), and checks the guards.
template <class T, std::size_t W, class Want> void expect_elementwise(const flat<T>& out, std::size_t n, Want want) {
  std::size_t mismatches = 0, first = n;
  for (std::size_t i = 0; i < n; ++i) {
    const std::array<T, W> w = want(i);
    for (std::size_t k = 0; k < W; ++k)
      if (!same(out.data()[W * i + k], w[k])) {
        ++mismatches;
        if (first == n) first = i;
      }
  }
  CAPTURE(first);
  CHECK(mismatches == 0);
  CHECK(out.guards_intact(W * n));
}

// ---- inputs: the named edge cases first, then seeded random ones ----
template <class T> std::vector<quaternion<T>> quaternion_cases(std::uint64_t seed) {
  using Q = quaternion<T>;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const T tiny = std::numeric_limits<T>::min() * 4, huge = std::numeric_limits<T>::max() / 4;
  const Q q = from_axis_angle(vec3<T>{T(0.48), T(0.6), T(0.64)}, T(2));
  std::vector<Q> v = {Q::identity(), -Q::identity(), Q{0, 1, 0, 0}, Q{0, 0, -1, 0}, Q{0, 0, 0, -1}, Q{0, T(0.6), 0, T(-0.8)},
                      Q{-0.0f, -0.0f, T(0.6), T(0.8)}, Q{T(0.5), T(0.5), T(0.5), T(0.5)}, q, -q, T(3) * q, T(1e-3) * q,
                      tiny * q, huge * q, Q{tiny, 0, 0, 0}, Q::zero(), Q{-0.0f, -0.0f, -0.0f, -0.0f}, Q{nan, 0, 0, 0}, Q{1, 0, inf, 0},
                      Q{1, 0, 0, -inf}};
  quatkit_test::rng r(seed);
  for (int i = 0; i < 600; ++i) v.push_back(r.unit_quaternion<T>());
  for (int i = 0; i < 200; ++i) v.push_back(r.any_quaternion<T>(i % 2 == 0 ? 2.0 : 1e-3));
  return v;
}
template <class T> std::vector<vec3<T>> vector_cases(std::uint64_t seed, std::size_t count) {
  quatkit_test::rng r(seed);
  std::vector<vec3<T>> v;
  for (std::size_t i = 0; i < count; ++i) v.push_back(r.vector<T>());
  return v;
}

/// Runs `check(n, offset, order)` for every size (0, 1, 7 and all `total`), both offsets and both orders.
template <class Check> void for_each_shape(std::size_t total, Check check) {
  for (component_order o : orders)
    for (std::size_t offset : {0, 1})
      for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, total}) {
        CAPTURE(o == component_order::wxyz ? "wxyz" : "xyzw", offset, n);
        check(n, offset, o);
      }
}

/// A quaternion → quaternion kernel against its scalar function, out of place and in place.
template <class T, class Kernel, class Scalar> void check_quaternion_map(std::uint64_t seed, Kernel kernel, Scalar scalar) {
  const std::vector<quaternion<T>> qs = quaternion_cases<T>(seed);
  for_each_shape(qs.size(), [&](std::size_t n, std::size_t offset, component_order o) {
    const flat<T> in = of_quats(qs, o, offset);
    flat<T> out = blank<T>(4 * n, 1 - offset);
    kernel(in.data(), out.data(), n, o);
    expect_elementwise<T, 4>(out, n, [&](std::size_t i) { return in_order(scalar(qs[i]), o); });
    flat<T> io = of_quats(std::vector<quaternion<T>>(qs.begin(), qs.begin() + static_cast<std::ptrdiff_t>(n)), o, offset);
    kernel(io.data(), io.data(), n, o);
    expect_elementwise<T, 4>(io, n, [&](std::size_t i) { return in_order(scalar(qs[i]), o); });
  });
}

}  // namespace

// ---------------------------------------------------------------------------
// batch_algebra.hpp

TEMPLATE_TEST_CASE("conjugate, inverse and canonical over arrays equal the scalar functions element by element", "[batch]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  check_quaternion_map<T>(0xB47C5001, [](const T* in, T* out, std::size_t n, component_order o) { conjugate(in, out, n, o); },
                          [](const Q& q) { return conjugate(q); });
  check_quaternion_map<T>(0xB47C5002, [](const T* in, T* out, std::size_t n, component_order o) { inverse(in, out, n, o); },
                          [](const Q& q) { return inverse(q); });
  check_quaternion_map<T>(0xB47C5003, [](const T* in, T* out, std::size_t n, component_order o) { canonical(in, out, n, o); },
                          [](const Q& q) { return canonical(q); });
}

TEST_CASE("the array kernels keep the scalar fallbacks: the inverse of zero is zero, canonical clears −0", "[batch]") {
  const double in[8] = {0, 0, 0, 0, -0.0, -0.0, -1, -0.0};  // wxyz: zero; 180° about −y with signed zeros
  double out[8];
  inverse(in, out, 2, component_order::wxyz);
  CHECK((out[0] == 0 && out[1] == 0 && out[2] == 0 && out[3] == 0));
  canonical(in, out, 2, component_order::wxyz);
  const double want[4] = {0, 0, 1, 0};
  CHECK(std::memcmp(out + 4, want, sizeof want) == 0);  // +0, not −0
}

TEMPLATE_TEST_CASE("rotate_vectors_inverse equals rotate_inverse for each vector, by one quaternion or one each", "[batch]", float, double) {
  using T = TestType;
  const std::vector<quaternion<T>> qs = quaternion_cases<T>(0xB47C5004);
  std::vector<std::array<T, 3>> rows;
  for (const vec3<T>& v : vector_cases<T>(0xB47C5005, qs.size())) rows.push_back(row(v));
  for_each_shape(qs.size(), [&](std::size_t n, std::size_t offset, component_order o) {
    const flat<T> quats = of_quats(qs, o, offset), vin = of_rows(rows, 1 - offset);
    const auto v = [&](std::size_t i) { return vec3<T>{rows[i][0], rows[i][1], rows[i][2]}; };
    flat<T> out = blank<T>(3 * n, offset);
    rotate_vectors_inverse(quats.data(), vin.data(), out.data(), n, o);
    expect_elementwise<T, 3>(out, n, [&](std::size_t i) { return row(rotate_inverse(qs[i], v(i))); });
    for (const quaternion<T>& q : {qs[0], qs[3], qs[8], qs[40]}) {
      flat<T> one = blank<T>(3 * n, offset);
      rotate_vectors_inverse(q, vin.data(), one.data(), n);
      expect_elementwise<T, 3>(one, n, [&](std::size_t i) { return row(rotate_inverse(q, v(i))); });
      flat<T> io = of_rows(std::vector<std::array<T, 3>>(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(n)), offset);
      rotate_vectors_inverse(q, io.data(), io.data(), n);
      expect_elementwise<T, 3>(io, n, [&](std::size_t i) { return row(rotate_inverse(q, v(i))); });
    }
  });
}

TEMPLATE_TEST_CASE("angular_distance_pairs equals angular_distance for each pair", "[batch]", float, double) {
  using T = TestType;
  const std::vector<quaternion<T>> a = quaternion_cases<T>(0xB47C5006);
  std::vector<quaternion<T>> b = quaternion_cases<T>(0xB47C5007);
  std::rotate(b.begin(), b.begin() + 3, b.end());  // edge cases against other edge cases
  for (std::size_t i = 20; i < 40; ++i) b[i] = i % 2 == 0 ? -a[i] : a[i];  // −q and q itself: distance 0
  for_each_shape(a.size(), [&](std::size_t n, std::size_t offset, component_order o) {
    const flat<T> pa = of_quats(a, o, offset), pb = of_quats(b, o, 1 - offset);
    flat<T> out = blank<T>(n, offset);
    angular_distance_pairs(pa.data(), pb.data(), out.data(), n, o);
    expect_elementwise<T, 1>(out, n, [&](std::size_t i) { return std::array<T, 1>{angular_distance(a[i], b[i])}; });
  });
}

// ---------------------------------------------------------------------------
// batch_conversions.hpp

TEMPLATE_TEST_CASE("from_rotation_vector and to_rotation_vector over arrays equal the scalar functions", "[batch]", float, double) {
  using T = TestType;
  const std::vector<quaternion<T>> qs = quaternion_cases<T>(0xB47C5008);
  const T pi = T(3.14159265358979323846L), inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  std::vector<vec3<T>> rs = {{0, 0, 0}, {pi, 0, 0}, {0, -pi, 0}, {T(1e-20), 0, T(-1e-20)}, {T(1e3), T(-2e3), T(5)},
                             {std::numeric_limits<T>::max(), 0, std::numeric_limits<T>::max()}, {nan, 0, 0}, {0, inf, 0}};
  for (const vec3<T>& v : vector_cases<T>(0xB47C5009, qs.size() - rs.size())) rs.push_back(v / T(2));
  std::vector<std::array<T, 3>> rows;
  for (const vec3<T>& r : rs) rows.push_back(row(r));
  for_each_shape(qs.size(), [&](std::size_t n, std::size_t offset, component_order o) {
    const flat<T> quats = of_quats(qs, o, offset), vecs = of_rows(rows, offset);
    flat<T> r_out = blank<T>(3 * n, 1 - offset), q_out = blank<T>(4 * n, 1 - offset);
    to_rotation_vector(quats.data(), r_out.data(), n, o);
    expect_elementwise<T, 3>(r_out, n, [&](std::size_t i) { return row(to_rotation_vector(qs[i])); });
    from_rotation_vector(vecs.data(), q_out.data(), n, o);
    expect_elementwise<T, 4>(q_out, n, [&](std::size_t i) { return in_order(from_rotation_vector(rs[i]), o); });
  });
}

TEMPLATE_TEST_CASE("from_mat3 over arrays equals from_mat3 for each column-major matrix", "[batch]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  std::vector<mat3<T>> ms = {mat3<T>::identity(), mat3<T>::from_rows(1, 0, 0, 0, -1, 0, 0, 0, -1),  // 180° about x
                             mat3<T>::from_rows(-1, 0, 0, 0, -1, 0, 0, 0, 1), mat3<T>::from_rows(0, -1, 0, 1, 0, 0, 0, 0, 1),
                             mat3<T>::from_rows(2, 0, 0, 0, 0, -2, 0, 2, 0),  // scaled
                             mat3<T>::from_rows(-1, 0, 0, 0, 1, 0, 0, 0, 1),  // a reflection
                             mat3<T>::from_column_major({}),                 // zero
                             mat3<T>::from_rows(nan, 0, 0, 0, 1, 0, 0, 0, 1)};
  quatkit_test::rng r(0xB47C500A);
  for (int i = 0; i < 600; ++i) ms.push_back(to_mat3(r.unit_quaternion<T>()));
  for (int i = 0; i < 100; ++i) {  // sheared, noisy: not rotations
    mat3<T> m;
    for (T& x : m.m) x = static_cast<T>(r.uniform(-1, 1));
    ms.push_back(m);
  }
  std::vector<std::array<T, 9>> rows;
  for (const mat3<T>& m : ms) rows.push_back(m.m);
  for_each_shape(ms.size(), [&](std::size_t n, std::size_t offset, component_order o) {
    const flat<T> mats = of_rows(rows, offset);
    flat<T> out = blank<T>(4 * n, 1 - offset);
    from_mat3(mats.data(), out.data(), n, o);
    expect_elementwise<T, 4>(out, n, [&](std::size_t i) { return in_order(from_mat3(ms[i]), o); });
  });
}

TEMPLATE_TEST_CASE("from_euler and to_euler over arrays equal the scalar functions in all 24 conventions", "[batch]", float, double) {
  using T = TestType;
  const T pi = T(3.14159265358979323846L), nan = std::numeric_limits<T>::quiet_NaN();
  const std::vector<quaternion<T>> random_qs = quaternion_cases<T>(0xB47C500B);
  quatkit_test::rng r(0xB47C500C);
  for (const euler_convention conv : all_euler_conventions) {
    CAPTURE(to_string(conv));
    // Angles: random, then at gimbal lock (middle angle ±π/2, or 0 and π), then NaN.
    const bool proper = is_proper_euler(conv.axes);
    std::vector<std::array<T, 3>> angles;
    for (const T middle : proper ? std::array<T, 2>{0, pi} : std::array<T, 2>{pi / 2, -pi / 2})
      for (int k = 0; k < 4; ++k) angles.push_back({static_cast<T>(r.uniform(-3, 3)), middle, static_cast<T>(r.uniform(-3, 3))});
    angles.push_back({nan, 0, 0});
    while (angles.size() < random_qs.size())
      angles.push_back({static_cast<T>(r.uniform(-4, 4)), static_cast<T>(r.uniform(-2, 2)), static_cast<T>(r.uniform(-4, 4))});
    // Quaternions: the edge cases and random ones, with the gimbal-lock ones built from the angles above in front.
    std::vector<quaternion<T>> qs = random_qs;
    for (std::size_t i = 0; i < 8; ++i) qs[20 + i] = from_euler(angles[i], conv);
    for_each_shape(qs.size(), [&](std::size_t n, std::size_t offset, component_order o) {
      const flat<T> ain = of_rows(angles, offset), qin = of_quats(qs, o, 1 - offset);
      flat<T> q_out = blank<T>(4 * n, offset), a_out = blank<T>(3 * n, offset);
      from_euler(ain.data(), conv, q_out.data(), n, o);
      expect_elementwise<T, 4>(q_out, n, [&](std::size_t i) { return in_order(from_euler(angles[i], conv), o); });
      to_euler(qin.data(), conv, a_out.data(), n, o);
      expect_elementwise<T, 3>(a_out, n, [&](std::size_t i) { return to_euler(qs[i], conv).angles; });
    });
    // The gimbal-lock quaternions are reported as such by the scalar function: the batch saw that case.
    for (std::size_t i = 0; i < 8; ++i) CHECK(to_euler(qs[20 + i], conv).gimbal_lock);
  }
}

TEST_CASE("an out-of-range component order or Euler convention: the outputs untouched, or the scalar fallback", "[batch]") {
  const double q[4] = {1, 0, 0, 0};
  double out[4] = {7, 7, 7, 7};
  conjugate(q, out, 1, static_cast<component_order>(5));
  CHECK((out[0] == 7 && out[3] == 7));
  euler_convention bad;
  bad.axes = static_cast<euler_axes>(40);
  const double angles[3] = {1, 2, 3};
  from_euler(angles, bad, out, 1, component_order::wxyz);
  CHECK((out[0] == 1 && out[1] == 0 && out[2] == 0 && out[3] == 0));  // from_euler's fallback: the identity
  double a[3] = {7, 7, 7};
  to_euler(q, bad, a, 1, component_order::wxyz);
  CHECK((a[0] == 0 && a[1] == 0 && a[2] == 0));
}
