// Batch kernels over contiguous arrays (batch.hpp): each kernel equals its
// scalar function element by element, for every n in {0, 1, 2, 3, 7, 64,
// 1000, 4097}, in both component orders, aligned or one scalar off, in place
// or not; xyzw arrays hold exactly what gl-matrix and three.js would store.
#include <quatkit/batch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

#include <quatkit/algebra.hpp>
#include <quatkit/rotate.hpp>
#include <quatkit/slerp.hpp>
#include <quatkit/to_matrix.hpp>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;
using quatkit_test::type_name;

namespace {

constexpr std::size_t sizes[] = {0, 1, 2, 3, 7, 64, 1000, 4097};
constexpr component_order orders[] = {component_order::wxyz, component_order::xyzw};
constexpr std::size_t offsets[] = {0, 1};  // 1: one scalar into the buffer, not 16-byte aligned

// The kernels perform the scalar functions' operations in the same order, so
// the results must be the same bits: the suite is built with
// -ffp-contract=off (tests/CMakeLists.txt), so no FMA contraction can make
// the loop and the inlined scalar call round differently.  Exception: GCC's
// vectorizer forms fused multiply-adds (vfmaddsub, vfmsubadd) even under
// -ffp-contract=off when the target has FMA (seen with GCC 12, -O2 -mfma),
// so an optimized GCC build for such a target is held to a tolerance instead.
#if defined(__GNUC__) && !defined(__clang__) && defined(__OPTIMIZE__) && \
    (defined(__FP_FAST_FMA) || defined(__FP_FAST_FMAF))
constexpr bool bit_exact = false;
#else
constexpr bool bit_exact = true;
#endif

const char* order_name(component_order o) { return o == component_order::wxyz ? "wxyz" : "xyzw"; }

// Packing written independently of batch.hpp: through the quaternion's own
// to_wxyz / to_xyzw and from_wxyz / from_xyzw.
template <class T> void pack(component_order o, const quaternion<T>& q, T* p) {
  const std::array<T, 4> a = o == component_order::wxyz ? q.to_wxyz() : q.to_xyzw();
  std::copy(a.begin(), a.end(), p);
}
template <class T> quaternion<T> unpack(component_order o, const T* p) {
  return o == component_order::wxyz ? quaternion<T>::from_wxyz(p[0], p[1], p[2], p[3])
                                    : quaternion<T>::from_xyzw(p[0], p[1], p[2], p[3]);
}

template <class T> bool same_bits(T a, T b) { return std::memcmp(&a, &b, sizeof(T)) == 0; }

// A payload of `count` scalars, `offset` scalars past a 16-byte boundary,
// between guard scalars that a kernel writing out of bounds would change.
template <class T> class buffer {
 public:
  explicit buffer(std::size_t count, std::size_t offset = 0)
      : storage_(guard + offset + count + guard, sentinel), offset_(offset), count_(count) {}
  T* data() { return storage_.data() + guard + offset_; }
  const T* data() const { return storage_.data() + guard + offset_; }
  T& operator[](std::size_t i) { return data()[i]; }
  const T& operator[](std::size_t i) const { return data()[i]; }
  std::size_t size() const { return count_; }
  bool guards_intact() const {
    for (std::size_t i = 0; i < guard + offset_; ++i)
      if (!same_bits(storage_[i], sentinel)) return false;
    for (std::size_t i = guard + offset_ + count_; i < storage_.size(); ++i)
      if (!same_bits(storage_[i], sentinel)) return false;
    return true;
  }
  void copy_from(const buffer& other) { std::copy(other.data(), other.data() + count_, data()); }

 private:
  static constexpr std::size_t guard = 4;  // 4 scalars: the payload of offset 0 is 16-byte aligned
  static constexpr T sentinel = T(-1234.5);
  std::vector<T> storage_;
  std::size_t offset_, count_;
};

// Same bits, or within tol where bit_exact is off.  Equal values match
// there too: ±inf − ±inf is NaN, never ≤ tol (the scalar path's (0, inf, 0, 0)
// normalizes to (NaN, inf, NaN, NaN) in both, and failed here).
template <class T> bool matches(T got, T want, T tol) {
  return bit_exact ? same_bits(got, want) : got == want || std::fabs(got - want) <= tol;
}

// Element-by-element comparison with the scalar reference: counts the
// results that are not bit-identical (or, without bit_exact, farther than
// tol), keeps the worst absolute difference.
template <class T>
struct comparison {
  T tol;  // used only when !bit_exact: a few ulps of the largest intermediate
  T worst = 0;
  std::size_t mismatches = 0;
  void operator()(T got, T want) {
    const T d = std::fabs(got - want);
    if (d > worst || d != d) worst = d;
    if (!matches(got, want, tol)) ++mismatches;
  }
};

template <class T> void print_accuracy(const char* what, T worst) {
  std::printf("accuracy batch %s %s: %.3g\n", what, type_name<T>(), static_cast<double>(worst));
}

template <class T> buffer<T> random_quaternions(quatkit_test::rng& r, component_order o, std::size_t n, std::size_t offset,
                                                bool unit) {
  buffer<T> b(4 * n, offset);
  for (std::size_t i = 0; i < n; ++i) pack(o, unit ? r.unit_quaternion<T>() : r.any_quaternion<T>(), b.data() + 4 * i);
  return b;
}
template <class T> buffer<T> random_vectors(quatkit_test::rng& r, std::size_t n, std::size_t offset) {
  buffer<T> b(3 * n, offset);
  for (std::size_t i = 0; i < n; ++i) {
    const vec3<T> v = r.vector<T>();
    b[3 * i] = v.x;
    b[3 * i + 1] = v.y;
    b[3 * i + 2] = v.z;
  }
  return b;
}
template <class T> vec3<T> vec_at(const buffer<T>& b, std::size_t i) { return {b[3 * i], b[3 * i + 1], b[3 * i + 2]}; }

template <class T> bool same_payload(const buffer<T>& a, const buffer<T>& b, T tol) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!matches(a[i], b[i], tol)) return false;
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------
// Each kernel against its scalar function.

TEMPLATE_TEST_CASE("rotate_vectors by one quaternion equals rotate(q, v) for each vector", "[batch]", float, double) {
  using T = TestType;
  quatkit_test::rng r(0xB47C4001);
  comparison<T> cmp{eps<T>(64)};
  for (std::size_t offset : offsets)
    for (std::size_t n : sizes) {
      CAPTURE(n, offset);
      const quaternion<T> q = r.unit_quaternion<T>();
      const buffer<T> in = random_vectors<T>(r, n, offset);
      buffer<T> out(3 * n, 1 - offset);  // one of input and output is one scalar off
      rotate_vectors(q, in.data(), out.data(), n);
      const std::size_t before = cmp.mismatches;
      for (std::size_t i = 0; i < n; ++i) {
        const vec3<T> want = rotate(q, vec_at(in, i));
        cmp(out[3 * i], want.x);
        cmp(out[3 * i + 1], want.y);
        cmp(out[3 * i + 2], want.z);
      }
      CHECK(cmp.mismatches == before);
      CHECK(out.guards_intact());
      // In place: vectors_out == vectors_in.
      buffer<T> io(3 * n, offset);
      io.copy_from(in);
      rotate_vectors(q, io.data(), io.data(), n);
      CHECK(same_payload(io, out, cmp.tol));
      CHECK(io.guards_intact());
    }
  print_accuracy<T>("rotate_vectors_one_q", cmp.worst);
}

TEMPLATE_TEST_CASE("rotate_vectors by one quaternion past the raw arithmetic's domain (2w, 2u or 2(u x v) overflowing) is rotate's, infinities and NaN alike",
                   "[batch][edge]", float, double) {
  // The kernel once doubled w and u before its loop ((2w) c instead of
  // w (2c)): the same bits inside the domain, not where a doubling overflows
  // (found by tests/fuzz/fuzz_batch).  n = 37 covers the register blocks of
  // every width and a scalar tail.
  using T = TestType;
  const T big = std::numeric_limits<T>::max() / T(1.5);  // 2·big overflows, big does not
  const T tiny = std::numeric_limits<T>::min() * T(1 << 20);
  struct edge {
    quaternion<T> q;
    vec3<T> v;
  };
  const edge edges[] = {
      {quaternion<T>::from_wxyz(big, 0, 0, tiny), {1, 2, 3}},  // 2w overflows
      {quaternion<T>::from_wxyz(T(0.5), 0, 0, 1), {0, big, 0}},  // 2(u x v) overflows
      {quaternion<T>::from_wxyz(T(0.5), big, 0, 0), {0, tiny, 1}},  // 2u overflows
      {quaternion<T>::from_wxyz(0, big, big, 0), {1, -1, tiny}},
  };
  const std::size_t n = 37;
  for (const edge& e : edges) {
    CAPTURE(e.q.w, e.q.x, e.q.y, e.q.z, e.v.x, e.v.y, e.v.z);
    std::vector<T> in(3 * n), out(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
      in[3 * i] = e.v.x;
      in[3 * i + 1] = e.v.y;
      in[3 * i + 2] = e.v.z;
    }
    rotate_vectors(e.q, in.data(), out.data(), n);
    const vec3<T> want = rotate(e.q, e.v);
    const T w3[3] = {want.x, want.y, want.z};
    for (std::size_t i = 0; i < 3 * n; ++i) {
      const T got = out[i], expected = w3[i % 3];
      CAPTURE(i, got, expected);
      CHECK(std::isnan(got) == std::isnan(expected));
      CHECK(std::isinf(got) == std::isinf(expected));
      if (bit_exact && !std::isnan(got)) CHECK(same_bits(got, expected));
    }
  }
}

TEMPLATE_TEST_CASE("rotate_vectors with one quaternion per vector equals rotate(q_i, v_i)", "[batch]", float, double) {
  using T = TestType;
  quatkit_test::rng r(0xB47C4002);
  comparison<T> cmp{eps<T>(64)};
  for (component_order o : orders)
    for (std::size_t offset : offsets)
      for (std::size_t n : sizes) {
        CAPTURE(order_name(o), n, offset);
        const buffer<T> quats = random_quaternions<T>(r, o, n, offset, true);
        const buffer<T> in = random_vectors<T>(r, n, 1 - offset);
        buffer<T> out(3 * n, offset);
        rotate_vectors(quats.data(), in.data(), out.data(), n, o);
        const std::size_t before = cmp.mismatches;
        for (std::size_t i = 0; i < n; ++i) {
          const vec3<T> want = rotate(unpack(o, quats.data() + 4 * i), vec_at(in, i));
          cmp(out[3 * i], want.x);
          cmp(out[3 * i + 1], want.y);
          cmp(out[3 * i + 2], want.z);
        }
        CHECK(cmp.mismatches == before);
        CHECK(out.guards_intact());
        buffer<T> io(3 * n, offset);
        io.copy_from(in);
        rotate_vectors(quats.data(), io.data(), io.data(), n, o);
        CHECK(same_payload(io, out, cmp.tol));
        CHECK(io.guards_intact());
      }
  print_accuracy<T>("rotate_vectors_per_q", cmp.worst);
}

TEMPLATE_TEST_CASE("multiply_pairs equals the Hamilton product a_i * b_i", "[batch]", float, double) {
  using T = TestType;
  quatkit_test::rng r(0xB47C4003);
  comparison<T> cmp{eps<T>(32)};
  for (component_order o : orders)
    for (std::size_t offset : offsets)
      for (std::size_t n : sizes) {
        CAPTURE(order_name(o), n, offset);
        const buffer<T> a = random_quaternions<T>(r, o, n, offset, false);
        const buffer<T> b = random_quaternions<T>(r, o, n, 1 - offset, false);
        buffer<T> out(4 * n, offset);
        multiply_pairs(a.data(), b.data(), out.data(), n, o);
        const std::size_t before = cmp.mismatches;
        for (std::size_t i = 0; i < n; ++i) {
          const quaternion<T> want = unpack(o, a.data() + 4 * i) * unpack(o, b.data() + 4 * i);
          const quaternion<T> got = unpack(o, out.data() + 4 * i);
          cmp(got.w, want.w);
          cmp(got.x, want.x);
          cmp(got.y, want.y);
          cmp(got.z, want.z);
        }
        CHECK(cmp.mismatches == before);
        CHECK(out.guards_intact());
        // In place: out == a, out == b.
        buffer<T> io(4 * n, offset);
        io.copy_from(a);
        multiply_pairs(io.data(), b.data(), io.data(), n, o);
        CHECK(same_payload(io, out, cmp.tol));
        io.copy_from(b);
        multiply_pairs(a.data(), io.data(), io.data(), n, o);
        CHECK(same_payload(io, out, cmp.tol));
        CHECK(io.guards_intact());
        // a == b == out: squares each element.
        io.copy_from(a);
        multiply_pairs(io.data(), io.data(), io.data(), n, o);
        std::size_t bad = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const quaternion<T> qa = unpack(o, a.data() + 4 * i);
          const quaternion<T> sq = qa * qa;
          const quaternion<T> got = unpack(o, io.data() + 4 * i);
          if (!(matches(got.w, sq.w, cmp.tol) && matches(got.x, sq.x, cmp.tol) && matches(got.y, sq.y, cmp.tol) &&
                matches(got.z, sq.z, cmp.tol)))
            ++bad;
        }
        CHECK(bad == 0);
      }
  print_accuracy<T>("multiply_pairs", cmp.worst);
}

TEMPLATE_TEST_CASE("normalize equals normalized(q_i)", "[batch]", float, double) {
  using T = TestType;
  quatkit_test::rng r(0xB47C4004);
  comparison<T> cmp{eps<T>(4)};
  for (component_order o : orders)
    for (std::size_t offset : offsets)
      for (std::size_t n : sizes) {
        CAPTURE(order_name(o), n, offset);
        buffer<T> in = random_quaternions<T>(r, o, n, offset, false);
        if (n >= 7) {  // the scalar function's special paths, inside a batch
          pack(o, quaternion<T>::zero(), in.data() + 4 * 1);
          pack(o, quaternion<T>::from_wxyz(0, std::numeric_limits<T>::denorm_min(), 0, 0), in.data() + 4 * 3);
          const T big = std::numeric_limits<T>::max() / 2;
          pack(o, quaternion<T>::from_wxyz(big, -big, big, big), in.data() + 4 * 5);
          pack(o, quaternion<T>::from_wxyz(-T(0), T(0.5), -T(0), T(0)), in.data() + 4 * 6);  // signed zeros survive
        }
        buffer<T> out(4 * n, 1 - offset);
        normalize(in.data(), out.data(), n, o);
        const std::size_t before = cmp.mismatches;
        T worst_norm = 0;
        for (std::size_t i = 0; i < n; ++i) {
          const quaternion<T> want = normalized(unpack(o, in.data() + 4 * i));
          const quaternion<T> got = unpack(o, out.data() + 4 * i);
          cmp(got.w, want.w);
          cmp(got.x, want.x);
          cmp(got.y, want.y);
          cmp(got.z, want.z);
          worst_norm = std::max(worst_norm, std::fabs(norm(got) - 1));
        }
        CHECK(cmp.mismatches == before);
        CHECK(worst_norm <= eps<T>(2));  // independent: every result is a unit quaternion
        if (n >= 7) CHECK(unpack(o, out.data() + 4) == quaternion<T>::identity());
        CHECK(out.guards_intact());
        buffer<T> io(4 * n, offset);
        io.copy_from(in);
        normalize(io.data(), io.data(), n, o);
        CHECK(same_payload(io, out, cmp.tol));
        CHECK(io.guards_intact());
      }
  print_accuracy<T>("normalize", cmp.worst);
}

TEMPLATE_TEST_CASE("to_mat3 and to_mat4 equal the scalar M_q, column-major", "[batch]", float, double) {
  using T = TestType;
  quatkit_test::rng r(0xB47C4005);
  comparison<T> cmp{eps<T>(8)};
  for (component_order o : orders)
    for (std::size_t offset : offsets)
      for (std::size_t n : sizes) {
        CAPTURE(order_name(o), n, offset);
        const buffer<T> quats = random_quaternions<T>(r, o, n, offset, true);
        buffer<T> m3(9 * n, 1 - offset), m4(16 * n, offset);
        to_mat3(quats.data(), m3.data(), n, o);
        to_mat4(quats.data(), m4.data(), n, o);
        const std::size_t before = cmp.mismatches;
        for (std::size_t i = 0; i < n; ++i) {
          const quaternion<T> q = unpack(o, quats.data() + 4 * i);
          const mat3<T> want3 = to_mat3(q);
          const mat4<T> want4 = to_mat4(q);
          for (std::size_t k = 0; k < 9; ++k) cmp(m3[9 * i + k], want3.m[k]);
          for (std::size_t k = 0; k < 16; ++k) cmp(m4[16 * i + k], want4.m[k]);
        }
        CHECK(cmp.mismatches == before);
        CHECK(m3.guards_intact());
        CHECK(m4.guards_intact());
      }
  print_accuracy<T>("to_mat3_to_mat4", cmp.worst);
}

// slerp_pairs is the one kernel that is not bit-identical with its scalar
// function inside (0, 1) (a polynomial body, detail/slerp_block.hpp): there it
// is held to 8 ulp of 1 from the scalar slerp; its own accuracy against a
// long-double reference is the next test.  Everywhere else (t = 0, t = 1, t
// outside [0, 1]) it is the scalar slerp, so bitwise.
template <class T> struct slerp_comparison {
  T tol = eps<T>(8);
  T worst = 0;
  std::size_t mismatches = 0;
  void operator()(T got, T want, T t) {
    const T d = std::fabs(got - want);
    if (d > worst || d != d) worst = d;
    const bool scalar_path = !(t > 0 && t < 1);
    if (scalar_path ? !matches(got, want, tol) : !(d <= tol)) ++mismatches;
  }
};

TEMPLATE_TEST_CASE("slerp_pairs equals slerp(a_i, b_i, t, arc::shortest) to 8 ulp (bitwise outside (0, 1)), one t or one per pair", "[batch]", float,
                   double) {
  using T = TestType;
  quatkit_test::rng r(0xB47C4008);
  slerp_comparison<T> cmp;
  const T shared_ts[] = {T(0.5), T(0.3), 0, 1, T(-0.25), T(1.5), T(0.999), T(1e-3)};
  std::size_t which_t = 0;
  for (component_order o : orders)
    for (std::size_t offset : offsets)
      for (std::size_t n : sizes) {
        CAPTURE(order_name(o), n, offset);
        // Unit pairs of either sign (so half take the −b arc), and a few non-unit ones.
        buffer<T> a = random_quaternions<T>(r, o, n, offset, true);
        const buffer<T> b = random_quaternions<T>(r, o, n, 1 - offset, true);
        for (std::size_t i = 0; i < n; i += 5) pack(o, T(3) * unpack(o, a.data() + 4 * i), a.data() + 4 * i);
        buffer<T> ts(n, 1);
        for (std::size_t i = 0; i < n; ++i) ts[i] = i % 7 == 0 ? T(i % 2) : static_cast<T>(r.uniform(-0.25, 1.25));
        const T t = shared_ts[(which_t + which_t / 8) % 8];  // each n meets 4 different t
        ++which_t;
        CAPTURE(t);

        buffer<T> out(4 * n, offset), out_each(4 * n, 1 - offset);
        slerp_pairs(a.data(), b.data(), t, out.data(), n, o);
        slerp_pairs(a.data(), b.data(), ts.data(), out_each.data(), n, o);
        const std::size_t before = cmp.mismatches;
        for (std::size_t i = 0; i < n; ++i) {
          const quaternion<T> qa = unpack(o, a.data() + 4 * i), qb = unpack(o, b.data() + 4 * i);
          const quaternion<T> want = slerp(qa, qb, t, arc::shortest), want_each = slerp(qa, qb, ts[i], arc::shortest);
          const quaternion<T> got = unpack(o, out.data() + 4 * i), got_each = unpack(o, out_each.data() + 4 * i);
          cmp(got.w, want.w, t);
          cmp(got.x, want.x, t);
          cmp(got.y, want.y, t);
          cmp(got.z, want.z, t);
          cmp(got_each.w, want_each.w, ts[i]);
          cmp(got_each.x, want_each.x, ts[i]);
          cmp(got_each.y, want_each.y, ts[i]);
          cmp(got_each.z, want_each.z, ts[i]);
        }
        CHECK(cmp.mismatches == before);
        CHECK(out.guards_intact());
        CHECK(out_each.guards_intact());
        CHECK(ts.guards_intact());
        // In place: out == a, out == b, for both forms.
        buffer<T> io(4 * n, offset);
        io.copy_from(a);
        slerp_pairs(io.data(), b.data(), t, io.data(), n, o);
        CHECK(same_payload(io, out, cmp.tol));
        io.copy_from(b);
        slerp_pairs(a.data(), io.data(), t, io.data(), n, o);
        CHECK(same_payload(io, out, cmp.tol));
        io.copy_from(a);
        slerp_pairs(io.data(), b.data(), ts.data(), io.data(), n, o);
        CHECK(same_payload(io, out_each, cmp.tol));
        io.copy_from(b);
        slerp_pairs(a.data(), io.data(), ts.data(), io.data(), n, o);
        CHECK(same_payload(io, out_each, cmp.tol));
        CHECK(io.guards_intact());
      }
  print_accuracy<T>("slerp_pairs vs scalar slerp", cmp.worst);
}

namespace {

// The slerp from â to b̂ (flip: to −b̂) in long double, from the definition:
// θ by atan2 (accurate at every angle), sin((1−t)θ)/sin θ · â + sin(tθ)/sin θ · b̂,
// and the chord (error O(θ²) ≈ 1e-20) where θ is too small to divide by.
template <class T>
quaternion<quatkit_test::LD> slerp_reference(const quaternion<T>& a, const quaternion<T>& b, T t, bool flip) {
  using quatkit_test::LD;
  using quatkit_test::unit_ld;
  using quatkit_test::norm_ld;
  const quaternion<LD> x = unit_ld(quatkit_test::ld(a));
  quaternion<LD> y = unit_ld(quatkit_test::ld(b));
  if (flip) y = -y;
  const LD th = 2 * std::atan2(norm_ld(x - y), norm_ld(x + y)), lt = t;
  if (th < 1e-10L) return unit_ld((1 - lt) * x + lt * y);
  return (std::sin((1 - lt) * th) / std::sin(th)) * x + (std::sin(lt * th) / std::sin(th)) * y;
}

// The scalar path's result: the same bits (within 8 ulp where bit_exact is
// off), NaN where the scalar gives NaN.
template <class T> bool same_result(const quaternion<T>& got, const quaternion<T>& want) {
  const T g[4] = {got.w, got.x, got.y, got.z}, w[4] = {want.w, want.x, want.y, want.z};
  for (int k = 0; k < 4; ++k)
    if (!(std::isnan(g[k]) && std::isnan(w[k])) && !matches(g[k], w[k], eps<T>(8))) return false;
  return true;
}

}  // namespace

TEMPLATE_TEST_CASE("slerp_pairs: error at most 4 ulp of 1 (5e-7 float, 9e-16 double) on unit pairs, edge cases included", "[batch][accuracy]",
                   float, double) {
  using T = TestType;
  using quatkit_test::LD;
  quatkit_test::rng r(0x51E4B10C);
  // Pairs (a, b): random; b near a at θ from 1e-1 down to 1e-15 and 0
  // (identical); b near −a (the shortest arc flips it: the same small θ);
  // exactly −a; dot(a, b) = 0 exactly (θ = π/2, the largest angle on the
  // shortest arc: a 180° rotation) and just either side of it.
  std::vector<std::pair<quaternion<T>, quaternion<T>>> pairs;
  for (int i = 0; i < 2000; ++i) pairs.emplace_back(r.unit_quaternion<T>(), r.unit_quaternion<T>());
  for (int e = 1; e <= 15; ++e)
    for (int k = 0; k < 40; ++k) {
      const quaternion<T> a = r.unit_quaternion<T>();
      const quaternion<T> g = r.unit_quaternion<T>();
      const T s = static_cast<T>(std::pow(10.0, -e));
      const quaternion<T> b = normalized(a + s * g);
      pairs.emplace_back(a, b);
      pairs.emplace_back(a, -b);
    }
  for (int k = 0; k < 100; ++k) {
    const quaternion<T> a = r.unit_quaternion<T>();
    pairs.emplace_back(a, a);
    pairs.emplace_back(a, -a);
    // Gram–Schmidt in long double, then rounded: dot(a, b) ≈ 0 to an ulp, either sign.
    const quaternion<LD> la = quatkit_test::ld(a), lg = quatkit_test::ld(r.unit_quaternion<T>());
    const quaternion<LD> lp = quatkit_test::unit_ld(lg - dot(lg, la) * la);
    const quaternion<T> p = quaternion<T>::from_wxyz(static_cast<T>(lp.w), static_cast<T>(lp.x), static_cast<T>(lp.y), static_cast<T>(lp.z));
    pairs.emplace_back(a, p);
    pairs.emplace_back(a, normalized(p + T(1e-4) * a));
    pairs.emplace_back(a, normalized(p - T(1e-4) * a));
  }
  const T axis_pairs[][8] = {{1, 0, 0, 0, 0, 1, 0, 0}, {0, 0, 0, 1, 0, 0, 1, 0}, {1, 0, 0, 0, -1, 0, 0, 0}};
  for (const auto& p : axis_pairs)
    pairs.emplace_back(quaternion<T>::from_wxyz(p[0], p[1], p[2], p[3]), quaternion<T>::from_wxyz(p[4], p[5], p[6], p[7]));

  const std::size_t n = pairs.size();
  std::vector<T> a(4 * n), b(4 * n), out(4 * n), ts(n), out_each(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    pack(component_order::xyzw, pairs[i].first, &a[4 * i]);
    pack(component_order::xyzw, pairs[i].second, &b[4 * i]);
    ts[i] = static_cast<T>(r.uniform());
  }
  const T shared_ts[] = {T(0.3), T(0.5), T(1e-6), T(1) - T(1e-6), T(0.999), T(0.001), std::nextafter(T(0), T(1)),
                         std::nextafter(T(1), T(0))};
  const T bound = sizeof(T) == 4 ? T(1e-6) : T(1e-14);  // what the issue asks; the stated accuracy is tighter:
  const T stated = eps<T>(4);
  LD worst = 0, worst_unit = 0;
  auto check = [&](const std::vector<T>& got, std::size_t i, T t) {
    const quaternion<T> q = unpack(component_order::xyzw, &got[4 * i]);
    const quaternion<LD> lq = quatkit_test::ld(q);
    auto error_to = [&](bool flip) {
      const quaternion<LD> want = slerp_reference(pairs[i].first, pairs[i].second, t, flip);
      return std::fmax(std::fmax(std::fabs(lq.w - want.w), std::fabs(lq.x - want.x)),
                       std::fmax(std::fabs(lq.y - want.y), std::fabs(lq.z - want.z)));
    };
    // The shortest arc: −b̂ when dot(â, b̂) < 0.  Within rounding of 0 (both
    // arcs 90°, i.e. 180° rotations either way) T's dot may take the other sign: either arc is right.
    const LD d = dot(quatkit_test::unit_ld(quatkit_test::ld(pairs[i].first)), quatkit_test::unit_ld(quatkit_test::ld(pairs[i].second)));
    const LD e = std::fabs(d) <= 8 * std::numeric_limits<T>::epsilon() ? std::fmin(error_to(false), error_to(true)) : error_to(d < 0);
    if (!(e <= worst)) worst = std::isnan(static_cast<double>(e)) ? INFINITY : e;
    worst_unit = std::fmax(worst_unit, std::fabs(quatkit_test::norm_ld(lq) - 1));
  };
  for (const T t : shared_ts) {
    CAPTURE(t);
    slerp_pairs(a.data(), b.data(), t, out.data(), n, component_order::xyzw);
    for (std::size_t i = 0; i < n; ++i) check(out, i, t);
  }
  slerp_pairs(a.data(), b.data(), ts.data(), out_each.data(), n, component_order::xyzw);
  for (std::size_t i = 0; i < n; ++i) check(out_each, i, ts[i]);
  std::printf("accuracy batch slerp_pairs vs long double %s: %.3g (%.2f ulp of 1), unit to %.3g\n", type_name<T>(),
              static_cast<double>(worst), static_cast<double>(worst / std::numeric_limits<T>::epsilon()),
              static_cast<double>(worst_unit));
  CHECK(worst <= bound);
  CHECK(worst <= stated);
  CHECK(worst_unit <= eps<T>(2));
}

TEMPLATE_TEST_CASE("slerp_pairs outside its polynomial domain is the scalar slerp, bitwise", "[batch][edge]", float, double) {
  using T = TestType;
  quatkit_test::rng r(0x0DD5107);
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  const T tiny = std::numeric_limits<T>::denorm_min() * 8, big = std::numeric_limits<T>::max() / 4;
  // One unusual element (zero, tiny, huge, NaN, infinite input) among ordinary ones, and t outside (0, 1).
  const quaternion<T> odd[] = {quaternion<T>::zero(), quaternion<T>::from_wxyz(tiny, 0, tiny, 0),
                               quaternion<T>::from_wxyz(big, big, 0, -big), quaternion<T>::from_wxyz(nan, 0, 0, 1),
                               quaternion<T>::from_wxyz(0, inf, 0, 0)};
  const std::size_t n = 150;  // more than two blocks
  for (const quaternion<T>& q : odd)
    for (const std::size_t at : {std::size_t(0), std::size_t(63), std::size_t(64), std::size_t(149)})
      for (const bool in_b : {false, true}) {
        std::vector<T> a(4 * n), b(4 * n), out(4 * n), ts(n);
        for (std::size_t i = 0; i < n; ++i) {
          pack(component_order::wxyz, r.unit_quaternion<T>(), &a[4 * i]);
          pack(component_order::wxyz, r.unit_quaternion<T>(), &b[4 * i]);
          const T choices[] = {T(0), T(1), T(-0.5), T(1.75), static_cast<T>(r.uniform())};
          ts[i] = choices[i % 5];
        }
        pack(component_order::wxyz, q, (in_b ? b.data() : a.data()) + 4 * at);
        slerp_pairs(a.data(), b.data(), ts.data(), out.data(), n, component_order::wxyz);
        for (std::size_t i = 0; i < n; ++i) {
          const bool scalar_path = i == at || !(ts[i] > 0 && ts[i] < 1);
          if (!scalar_path) continue;
          const quaternion<T> want =
              slerp(unpack(component_order::wxyz, &a[4 * i]), unpack(component_order::wxyz, &b[4 * i]), ts[i], arc::shortest);
          const quaternion<T> got = unpack(component_order::wxyz, &out[4 * i]);
          CAPTURE(i, at, in_b, ts[i]);
          CHECK(same_result(got, want));
        }
      }
  // A shared t outside [0, 1] extrapolates exactly as the scalar slerp.
  std::vector<T> a(4 * 7), b(4 * 7), out(4 * 7);
  for (std::size_t i = 0; i < 7; ++i) {
    pack(component_order::xyzw, r.unit_quaternion<T>(), &a[4 * i]);
    pack(component_order::xyzw, r.unit_quaternion<T>(), &b[4 * i]);
  }
  for (const T t : {T(-1), T(2), T(1.5), T(0), T(1)}) {
    slerp_pairs(a.data(), b.data(), t, out.data(), 7, component_order::xyzw);
    for (std::size_t i = 0; i < 7; ++i) {
      const quaternion<T> want =
          slerp(unpack(component_order::xyzw, &a[4 * i]), unpack(component_order::xyzw, &b[4 * i]), t, arc::shortest);
      const quaternion<T> got = unpack(component_order::xyzw, &out[4 * i]);
      CHECK(same_result(got, want));
    }
  }
}

// ---------------------------------------------------------------------------
// Independent checks: hand-computed arrays, layouts, edge cases.

TEMPLATE_TEST_CASE("xyzw arrays hold what gl-matrix and three.js store", "[batch]", float, double) {
  using T = TestType;
  const component_order xyzw = component_order::xyzw;
  const T h = std::sqrt(T(0.5));  // cos 45° = sin 45°
  // gl-matrix quat.setAxisAngle(q, [0, 0, 1], π/2): [x, y, z, w] = [0, 0, sin 45°, cos 45°].
  const T rz90[4] = {0, 0, h, h};
  const T identity[4] = {0, 0, 0, 1};

  SECTION("90° about z takes x to y, y to −x and leaves z") {
    const T in[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const T want[9] = {0, 1, 0, -1, 0, 0, 0, 0, 1};
    T out[9];
    rotate_vectors(quaternion<T>::from_xyzw(rz90[0], rz90[1], rz90[2], rz90[3]), in, out, 3);
    for (int k = 0; k < 9; ++k) CHECK(std::fabs(out[k] - want[k]) <= eps<T>(2));
    const T quats[12] = {0, 0, h, h, 0, 0, h, h, 0, 0, 0, 1};  // rz90, rz90, identity
    const T in2[9] = {1, 0, 0, 0, 1, 0, 4, 5, 6};
    const T want2[9] = {0, 1, 0, -1, 0, 0, 4, 5, 6};
    rotate_vectors(quats, in2, out, 3, xyzw);
    for (int k = 0; k < 9; ++k) CHECK(std::fabs(out[k] - want2[k]) <= eps<T>(2));
    CHECK(out[6] == 4);  // the identity changes nothing, exactly
    CHECK(out[7] == 5);
    CHECK(out[8] == 6);
  }
  SECTION("the identity is [0, 0, 0, 1] and i j = k") {
    const T a[12] = {0, 0, 0, 1, 1, 0, 0, 0, 2, 3, 4, 1};  // identity, i, (1, 2, 3, 4) in wxyz
    const T b[12] = {0, 0, h, h, 0, 1, 0, 0, 6, 7, 8, 5};  // rz90, j, (5, 6, 7, 8) in wxyz
    const T want[12] = {0, 0, h, h, 0, 0, 1, 0, 12, 30, 24, -60};
    T out[12];
    multiply_pairs(a, b, out, 3, xyzw);
    for (int k = 0; k < 12; ++k) CHECK(out[k] == want[k]);
    // The same pairs in wxyz give the same products in wxyz.
    const T aw[12] = {1, 0, 0, 0, 0, 1, 0, 0, 1, 2, 3, 4};
    const T bw[12] = {h, 0, 0, h, 0, 0, 1, 0, 5, 6, 7, 8};
    const T ww[12] = {h, 0, 0, h, 0, 0, 0, 1, -60, 12, 30, 24};
    multiply_pairs(aw, bw, out, 3, component_order::wxyz);
    for (int k = 0; k < 12; ++k) CHECK(out[k] == ww[k]);
  }
  SECTION("normalize: zero becomes [0, 0, 0, 1], scaled quaternions become unit") {
    const T in[12] = {0, 0, 0, 0, 0, 0, 0, 2, 0, 3, 0, 4};
    const T want[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, T(0.6), 0, T(0.8)};
    T out[12];
    normalize(in, out, 3, xyzw);
    for (int k = 0; k < 12; ++k) CHECK(std::fabs(out[k] - want[k]) <= eps<T>(1));
    CHECK(out[3] == 1);
    normalize(in, out, 3, component_order::wxyz);  // wxyz: zero becomes [1, 0, 0, 0]
    CHECK(out[0] == 1);
    CHECK(out[1] == 0);
    CHECK(out[2] == 0);
    CHECK(out[3] == 0);
    CHECK(out[7] == 1);  // (w, x, y, z) = (0, 0, 0, 2) → k
  }
  SECTION("slerp from the identity to 90° about z, halfway, is 45° about z") {
    const T a[8] = {0, 0, 0, 1, 0, 0, 0, 1};
    const T b[8] = {0, 0, h, h, 0, 0, -h, -h};  // the second pair: −rz90, the same rotation
    const T s = std::sin(T(3.14159265358979323846) / 8), c = std::cos(T(3.14159265358979323846) / 8);
    const T want[8] = {0, 0, s, c, 0, 0, s, c};
    T out[8];
    slerp_pairs(a, b, T(0.5), out, 2, xyzw);
    for (int k = 0; k < 8; ++k) CHECK(std::fabs(out[k] - want[k]) <= eps<T>(2));
    const T ts[2] = {0, 1};  // the ends: the identity, and rz90 (the short way: +rz90)
    const T ends[8] = {0, 0, 0, 1, 0, 0, h, h};
    slerp_pairs(a, b, ts, out, 2, xyzw);
    for (int k = 0; k < 8; ++k) CHECK(std::fabs(out[k] - ends[k]) <= eps<T>(1));
  }
  SECTION("one scalar into a buffer (not 16-byte aligned) works") {
    std::vector<T> storage(1 + 12 + 1 + 9, T(-1));
    T* q = storage.data() + 1;  // quaternions at element 1
    T* v = q + 12 + 1;          // vectors at an odd offset too
    const T quats[12] = {0, 0, h, h, 0, 0, 0, 1, 1, 0, 0, 0};  // rz90, identity, 180° about x
    std::copy(quats, quats + 12, q);
    const T vs[9] = {1, 0, 0, 1, 2, 3, 0, 1, 0};
    std::copy(vs, vs + 9, v);
    rotate_vectors(q, v, v, 3, xyzw);
    const T want[9] = {0, 1, 0, 1, 2, 3, 0, -1, 0};
    for (int k = 0; k < 9; ++k) CHECK(std::fabs(v[k] - want[k]) <= eps<T>(2));
    normalize(q, q, 3, xyzw);
    for (int k = 0; k < 12; ++k) CHECK(std::fabs(q[k] - quats[k]) <= eps<T>(1));
    CHECK(storage[0] == T(-1));
    CHECK(storage[13] == T(-1));
  }
  SECTION("to_mat3 / to_mat4 as gl-matrix mat3.fromQuat / mat4.fromQuat") {
    T q[8];
    std::copy(rz90, rz90 + 4, q);
    std::copy(identity, identity + 4, q + 4);
    // Rz(90°) = [[0, −1, 0], [1, 0, 0], [0, 0, 1]], stored column by column.
    const T want3[18] = {0, 1, 0, -1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1};
    const T want4[32] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1,
                         1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    T m3[18], m4[32];
    to_mat3(q, m3, 2, xyzw);
    to_mat4(q, m4, 2, xyzw);
    for (int k = 0; k < 18; ++k) CHECK(std::fabs(m3[k] - want3[k]) <= eps<T>(2));
    for (int k = 0; k < 32; ++k) CHECK(std::fabs(m4[k] - want4[k]) <= eps<T>(2));
    for (int k = 9; k < 18; ++k) CHECK(m3[k] == want3[k]);  // the identity's matrix is exact
    for (int k = 16; k < 32; ++k) CHECK(m4[k] == want4[k]);
  }
}

TEMPLATE_TEST_CASE("to_mat3 is column-major: m[3] is row 0, column 1", "[batch]", float, double) {
  using T = TestType;
  quatkit_test::rng r(0xB47C4006);
  std::vector<T> quats(4 * 1000), m(9 * 1000);
  for (std::size_t i = 0; i < 1000; ++i) pack(component_order::xyzw, r.unit_quaternion<T>(), quats.data() + 4 * i);
  to_mat3(quats.data(), m.data(), 1000, component_order::xyzw);
  T worst = 0;
  for (std::size_t i = 0; i < 1000; ++i) {
    // The sheet's M_q written out here, row by row, from the xyzw components.
    const T x = quats[4 * i], y = quats[4 * i + 1], z = quats[4 * i + 2], s = quats[4 * i + 3];
    const T rows[3][3] = {{1 - 2 * y * y - 2 * z * z, 2 * x * y - 2 * s * z, 2 * x * z + 2 * s * y},
                          {2 * x * y + 2 * s * z, 1 - 2 * x * x - 2 * z * z, 2 * y * z - 2 * s * x},
                          {2 * x * z - 2 * s * y, 2 * y * z + 2 * s * x, 1 - 2 * x * x - 2 * y * y}};
    for (std::size_t row = 0; row < 3; ++row)
      for (std::size_t col = 0; col < 3; ++col) worst = std::max(worst, std::fabs(m[9 * i + col * 3 + row] - rows[row][col]));
  }
  CHECK(worst <= eps<T>(4));
  // Row 0, column 1 of a 90° rotation about z is −1, and it sits in m[3].
  const T h = std::sqrt(T(0.5));
  const T rz90[4] = {0, 0, h, h};
  T m1[9];
  to_mat3(rz90, m1, 1, component_order::xyzw);
  CHECK(std::fabs(m1[3] - T(-1)) <= eps<T>(2));
  CHECK(std::fabs(m1[1] - T(1)) <= eps<T>(2));
}

TEMPLATE_TEST_CASE("batch kernels agree with each other and with the matrix", "[batch]", float, double) {
  using T = TestType;
  quatkit_test::rng r(0xB47C4007);
  constexpr std::size_t n = 1000;
  const component_order o = component_order::xyzw;
  const buffer<T> a = random_quaternions<T>(r, o, n, 1, true), b = random_quaternions<T>(r, o, n, 0, true);
  const buffer<T> v = random_vectors<T>(r, n, 1);
  buffer<T> ab(4 * n), m(9 * n), rv(3 * n), rb(3 * n), rab(3 * n);
  multiply_pairs(a.data(), b.data(), ab.data(), n, o);
  to_mat3(a.data(), m.data(), n, o);
  rotate_vectors(a.data(), v.data(), rv.data(), n, o);
  rotate_vectors(b.data(), v.data(), rb.data(), n, o);
  rotate_vectors(a.data(), rb.data(), rb.data(), n, o);  // a(b v), in place
  rotate_vectors(ab.data(), v.data(), rab.data(), n, o);  // (ab) v
  T worst_matrix = 0, worst_compose = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t row = 0; row < 3; ++row) {
      // M_q v, with the matrix read column-major.
      T mv = 0;
      for (std::size_t col = 0; col < 3; ++col) mv += m[9 * i + col * 3 + row] * v[3 * i + col];
      worst_matrix = std::max(worst_matrix, std::fabs(rv[3 * i + row] - mv));
      worst_compose = std::max(worst_compose, std::fabs(rab[3 * i + row] - rb[3 * i + row]));
    }
  CHECK(worst_matrix <= eps<T>(64));  // |v| ≤ 10√3
  CHECK(worst_compose <= eps<T>(128));
  print_accuracy<T>("rotate_vectors_vs_matrix", worst_matrix);
}

TEMPLATE_TEST_CASE("slerp_pairs: antipodal, identical and tiny-angle pairs give unit results on the short arc", "[batch]",
                   float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng r(0xB47C4009);
  // Independent reference: for b = a·[cos(δ/2), sin(δ/2) u] with δ ≤ π (so the
  // short arc is b itself), slerp(a, b, t) = a·[cos(tδ/2), sin(tδ/2) u].
  const double deltas[] = {0, 1e-12, 1e-9, 1e-6, 1e-3, 0.5, 2, 3.14};
  constexpr std::size_t per_delta = 128;
  constexpr std::size_t n = per_delta * 8 + 2 * 64;
  T worst_all = 0;
  for (component_order o : orders) {
    CAPTURE(order_name(o));
    buffer<T> a(4 * n, 1), b(4 * n, 1), ts(n, 1), want(4 * n);
    std::size_t i = 0;
    for (double delta : deltas)
      for (std::size_t k = 0; k < per_delta; ++k, ++i) {
        const Q qa = r.unit_quaternion<T>();
        const vec3<T> u = r.unit_vector<T>();
        const double t = r.uniform(0, 1);
        const Q step = Q::from_scalar_vector(static_cast<T>(std::cos(delta / 2)), static_cast<T>(std::sin(delta / 2)) * u);
        const Q part = Q::from_scalar_vector(static_cast<T>(std::cos(t * delta / 2)), static_cast<T>(std::sin(t * delta / 2)) * u);
        const Q qb = k % 3 == 0 ? -(qa * step) : qa * step;  // −b: the same rotation, the short arc is still +b
        pack(o, qa, a.data() + 4 * i);
        pack(o, qb, b.data() + 4 * i);
        ts[i] = static_cast<T>(t);
        pack(o, qa * part, want.data() + 4 * i);
      }
    // Exactly identical (b = a) and exactly antipodal (b = −a) pairs: the same
    // rotation, so the shortest path stays at a for every t.
    for (std::size_t k = 0; k < 64; ++k, i += 2) {
      const Q qa = r.unit_quaternion<T>();
      const T t = static_cast<T>(r.uniform(-0.5, 1.5));
      pack(o, qa, a.data() + 4 * i);
      pack(o, qa, b.data() + 4 * i);
      pack(o, qa, a.data() + 4 * (i + 1));
      pack(o, -qa, b.data() + 4 * (i + 1));
      ts[i] = ts[i + 1] = t;
      pack(o, qa, want.data() + 4 * i);
      pack(o, qa, want.data() + 4 * (i + 1));
    }
    REQUIRE(i == n);
    buffer<T> out(4 * n, 0);
    slerp_pairs(a.data(), b.data(), ts.data(), out.data(), n, o);
    T worst_norm = 0, worst_ref = 0;
    bool finite = true;
    for (std::size_t j = 0; j < n; ++j) {
      const Q got = unpack(o, out.data() + 4 * j), ref = unpack(o, want.data() + 4 * j);
      finite = finite && is_finite(got);
      worst_norm = std::max(worst_norm, std::fabs(norm(got) - 1));
      // Up to sign: for exactly antipodal inputs slerp may land on −a (the same rotation).
      const T d = std::min(std::fabs(got.w - ref.w) + std::fabs(got.x - ref.x) + std::fabs(got.y - ref.y) + std::fabs(got.z - ref.z),
                           std::fabs(got.w + ref.w) + std::fabs(got.x + ref.x) + std::fabs(got.y + ref.y) + std::fabs(got.z + ref.z));
      worst_ref = std::max(worst_ref, d);
    }
    CHECK(finite);
    CHECK(worst_norm <= eps<T>(2));
    CHECK(worst_ref <= eps<T>(8));
    // Same through the one-t form, at t = ½.
    slerp_pairs(a.data(), a.data() + 4, T(0.5), out.data(), n - 1, o);
    bool unit = true;
    for (std::size_t j = 0; j + 1 < n; ++j) unit = unit && std::fabs(norm(unpack(o, out.data() + 4 * j)) - 1) <= eps<T>(2);
    CHECK(unit);
    worst_all = std::max(worst_all, worst_ref);
  }
  print_accuracy<T>("slerp_pairs_vs_closed_form", worst_all);
}

TEMPLATE_TEST_CASE("n = 0 is a no-op and accepts nullptr", "[batch]", float, double) {
  using T = TestType;
  const T* cnull = nullptr;
  T* null = nullptr;
  for (component_order o : orders) {
    rotate_vectors(quaternion<T>::identity(), cnull, null, 0);
    rotate_vectors(cnull, cnull, null, 0, o);
    multiply_pairs(cnull, cnull, null, 0, o);
    normalize(cnull, null, 0, o);
    to_mat3(cnull, null, 0, o);
    to_mat4(cnull, null, 0, o);
    slerp_pairs(cnull, cnull, T(0.5), null, 0, o);
    slerp_pairs(cnull, cnull, cnull, null, 0, o);
    // With real buffers, nothing is written.
    buffer<T> in(16, 1), out(16, 1);
    for (std::size_t k = 0; k < 16; ++k) in[k] = out[k] = T(7);
    rotate_vectors(quaternion<T>::identity(), in.data(), out.data(), 0);
    rotate_vectors(in.data(), in.data(), out.data(), 0, o);
    multiply_pairs(in.data(), in.data(), out.data(), 0, o);
    normalize(in.data(), out.data(), 0, o);
    to_mat3(in.data(), out.data(), 0, o);
    to_mat4(in.data(), out.data(), 0, o);
    slerp_pairs(in.data(), in.data(), T(0.5), out.data(), 0, o);
    slerp_pairs(in.data(), in.data(), in.data(), out.data(), 0, o);
    bool untouched = out.guards_intact();
    for (std::size_t k = 0; k < 16; ++k) untouched = untouched && out[k] == T(7);
    CHECK(untouched);
  }
}

TEMPLATE_TEST_CASE("NaN and infinity propagate as in the scalar functions", "[batch]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN(), inf = std::numeric_limits<T>::infinity();
  for (component_order o : orders) {
    CAPTURE(order_name(o));
    T q[8], out[8];
    pack(o, quaternion<T>::from_wxyz(nan, 0, 0, 0), q);
    pack(o, quaternion<T>::from_wxyz(1, inf, 0, 0), q + 4);
    normalize(q, out, 2, o);
    for (int k = 0; k < 2; ++k) {
      const quaternion<T> got = unpack(o, out + 4 * k), want = normalized(unpack(o, q + 4 * k));
      CHECK(!is_finite(got));
      const std::array<T, 4> g = got.to_wxyz(), w = want.to_wxyz();
      for (int c = 0; c < 4; ++c) CHECK((g[c] == w[c] || (std::isnan(g[c]) && std::isnan(w[c]))));
    }
    CHECK(std::isnan(out[0]));  // NaN in, NaN out: never a finite value
    const T v[6] = {1, 2, 3, 1, 2, 3};
    T rv[6];
    rotate_vectors(q, v, rv, 2, o);
    CHECK(std::isnan(rv[0]));
    CHECK(!is_finite(vec3<T>{rv[3], rv[4], rv[5]}));
  }
}
