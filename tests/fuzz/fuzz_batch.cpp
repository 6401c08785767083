// Fuzz target: the batch kernels (batch.hpp) on arbitrary lengths, offsets
// (buffers one or more scalars off any SIMD alignment), both component
// orders, in place or not, float and double.
// Invariants: each kernel equals its scalar function element by element bit
// for bit (NaN as NaN), slerp_pairs within its documented 8 ulp of slerp; reads and writes stay within [0, n) (each buffer is
// its own heap block of exactly the size needed, so AddressSanitizer sees
// any overrun); an out-of-range component_order leaves the output untouched.
#include <vector>

#include "fuzz_bytes.hpp"

namespace {

using quatkit::component_order;

/// `count` scalars at `offset` scalars into their own heap block.
template <class T> struct buffer {
  std::vector<T> storage;
  T* p;
  buffer(std::size_t offset, std::size_t count) : storage(offset + count), p(storage.data() + offset) {}
};

template <class T> quatkit::quaternion<T> load(const T* p, component_order o) {
  return o == component_order::wxyz ? quatkit::quaternion<T>::from_wxyz(p[0], p[1], p[2], p[3])
                                    : quatkit::quaternion<T>::from_wxyz(p[3], p[0], p[1], p[2]);
}

template <class T> void check(fuzz::fuzz_reader& in) {
  const std::size_t n = in.below(40);
  const std::size_t offset = in.below(4);
  const std::uint8_t mode = in.byte();
  const bool in_place = mode & 1;
  // 2 is not a component_order: the kernels must leave the output untouched.
  const component_order order = static_cast<component_order>(mode >> 1 & 1 ? (mode >> 2 & 3) % 3 : 0);
  const bool valid = order == component_order::wxyz || order == component_order::xyzw;

  buffer<T> a(offset, 4 * n), b(offset + 1, 4 * n), vin(offset, 3 * n), ts(offset, n);
  for (std::size_t i = 0; i < 4 * n; ++i) a.p[i] = in.number<T>(), b.p[i] = in.number<T>();
  for (std::size_t i = 0; i < 3 * n; ++i) vin.p[i] = in.number<T>();
  for (std::size_t i = 0; i < n; ++i) ts.p[i] = in.number<T>();
  const T t = in.number<T>();
  const quatkit::quaternion<T> q = in.quat<T>();
  const std::vector<T> a0(a.p, a.p + 4 * n), v0(vin.p, vin.p + 3 * n);
  const T sentinel = T(12345);

  using Q = quatkit::quaternion<T>;
  const auto max_diff = [](const Q& u, const Q& v) {
    return std::fmax(std::fmax(std::fabs(u.w - v.w), std::fabs(u.x - v.x)), std::fmax(std::fabs(u.y - v.y), std::fabs(u.z - v.z)));
  };
  // Every kernel but slerp_pairs: bit for bit the scalar function.
  const auto exact = [](std::size_t, const Q& got, const Q& want) { return fuzz::same_value(got, want); };
  // slerp_pairs (batch.hpp): bitwise at t = 0 and 1 and wherever it takes the
  // scalar slerp; for t in (0, 1) its polynomial body is within 8 ulp of slerp,
  // on the other arc only where dot(â, b̂) is within rounding of 0.
  const auto slerp_close = [&](T ti, const Q& qa, const Q& qb, const Q& got, const Q& want) {
    if (fuzz::same_value(got, want)) return true;
    if (!(ti > 0 && ti < 1) || !quatkit::is_finite(got) || !quatkit::is_finite(want)) return false;
    const T tol = 8 * std::numeric_limits<T>::epsilon();
    if (max_diff(got, want) <= tol) return true;
    const T d = quatkit::dot(quatkit::normalized(qa), quatkit::normalized(qb));
    if (!(std::fabs(d) <= 16 * std::numeric_limits<T>::epsilon())) return false;
    // Both arcs are 180° rotations (at d = 0 exactly slerp keeps b as given): either sign of b.
    const T other = std::fmin(max_diff(got, quatkit::slerp(qa, qb, ti, quatkit::arc::as_given)),
                              max_diff(got, quatkit::slerp(qa, -qb, ti, quatkit::arc::as_given)));
    return other <= tol;
  };

  // Quaternion → quaternion kernels, out of place or in place (out == a).
  const auto quat_kernel = [&](auto kernel, auto scalar, auto close) {
    std::copy(a0.begin(), a0.end(), a.p);
    buffer<T> separate(offset + 2, 4 * n);
    std::fill(separate.p, separate.p + 4 * n, sentinel);
    T* out = in_place ? a.p : separate.p;
    kernel(out);
    for (std::size_t i = 0; i < n; ++i) {
      if (!valid) {
        for (int k = 0; k < 4; ++k) FUZZ_CHECK(fuzz::same_bits(out[4 * i + k], in_place ? a0[4 * i + k] : sentinel));
        continue;
      }
      const Q qa = load(a0.data() + 4 * i, order);
      FUZZ_CHECK(close(i, load(out + 4 * i, order), scalar(i, qa)));
    }
  };
  quat_kernel([&](T* out) { quatkit::multiply_pairs(a.p, b.p, out, n, order); },
              [&](std::size_t i, const Q& qa) { return qa * load(b.p + 4 * i, order); }, exact);
  quat_kernel([&](T* out) { quatkit::normalize(a.p, out, n, order); },
              [&](std::size_t, const Q& qa) { return quatkit::normalized(qa); }, exact);
  quat_kernel([&](T* out) { quatkit::slerp_pairs(a.p, b.p, t, out, n, order); },
              [&](std::size_t i, const Q& qa) { return quatkit::slerp(qa, load(b.p + 4 * i, order), t); },
              [&](std::size_t i, const Q& got, const Q& want) {
                return slerp_close(t, load(a0.data() + 4 * i, order), load(b.p + 4 * i, order), got, want);
              });
  quat_kernel([&](T* out) { quatkit::slerp_pairs(a.p, b.p, ts.p, out, n, order); },
              [&](std::size_t i, const Q& qa) { return quatkit::slerp(qa, load(b.p + 4 * i, order), ts.p[i]); },
              [&](std::size_t i, const Q& got, const Q& want) {
                return slerp_close(ts.p[i], load(a0.data() + 4 * i, order), load(b.p + 4 * i, order), got, want);
              });

  // Vector kernels, out of place or in place (vectors_out == vectors_in).
  std::copy(a0.begin(), a0.end(), a.p);
  for (int per_element = 0; per_element < 2; ++per_element) {
    std::copy(v0.begin(), v0.end(), vin.p);
    buffer<T> separate(offset + 3, 3 * n);
    T* out = in_place ? vin.p : separate.p;
    if (per_element)
      quatkit::rotate_vectors(a.p, vin.p, out, n, order);
    else
      quatkit::rotate_vectors(q, vin.p, out, n);
    if (per_element && !valid) continue;
    for (std::size_t i = 0; i < n; ++i) {
      const quatkit::vec3<T> v{v0[3 * i], v0[3 * i + 1], v0[3 * i + 2]};
      const quatkit::vec3<T> w = quatkit::rotate(per_element ? load(a.p + 4 * i, order) : q, v);
      FUZZ_CHECK(fuzz::same_value(out[3 * i], w.x) && fuzz::same_value(out[3 * i + 1], w.y) &&
                 fuzz::same_value(out[3 * i + 2], w.z));
    }
  }

  // Matrix kernels.
  buffer<T> m3(offset, 9 * n), m4(offset, 16 * n);
  quatkit::to_mat3(a.p, m3.p, n, order);
  quatkit::to_mat4(a.p, m4.p, n, order);
  if (!valid) return;
  for (std::size_t i = 0; i < n; ++i) {
    const quatkit::quaternion<T> qi = load(a.p + 4 * i, order);
    const quatkit::mat3<T> e3 = quatkit::to_mat3(qi);
    const quatkit::mat4<T> e4 = quatkit::to_mat4(qi);
    for (int k = 0; k < 9; ++k) FUZZ_CHECK(fuzz::same_value(m3.p[9 * i + k], e3.m[k]));
    for (int k = 0; k < 16; ++k) FUZZ_CHECK(fuzz::same_value(m4.p[16 * i + k], e4.m[k]));
  }
}

}  // namespace

FUZZ_DOUBLE_THEN_FLOAT(check)
