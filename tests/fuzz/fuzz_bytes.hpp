// tests/fuzz/fuzz_bytes.hpp — turns libFuzzer's byte string into numbers
// (fuzz_reader) and writes seed files in the same encoding (fuzz_writer, used
// by make_corpus.cpp), plus the invariant check every target reports through.
//
// Each number is a tag byte followed by its payload, so mutations explore
// both arbitrary bit patterns and the values where bugs live:
//   tag % 4 == 0  8 bytes: the double's raw bits (any NaN payload, subnormal, ±inf)
//   tag % 4 == 1  2 bytes: a small signed integer / 64 (angles, moderate values)
//   tag % 4 == 2  1 byte : an entry of `special_values` (0, −0, 1, ±π, max, denorm_min, ...)
//   tag % 4 == 3  4 bytes: the raw bits of a float, widened
// Past the end of the data every read gives 0, so any input decodes.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include <quatkit/quatkit.hpp>

namespace fuzz {

inline const double special_values[] = {
    0.0, -0.0, 1.0, -1.0, 0.5, -0.5, 2.0,
    3.14159265358979323846, -3.14159265358979323846, 1.57079632679489661923, 6.28318530717958647692,
    std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
    std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
    std::numeric_limits<double>::epsilon(), 1e-300, 1e300, 1e154, 1e-154, 709.8, 710.0, 88.7, 1e-8, 1e-7,
    std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
    std::numeric_limits<double>::quiet_NaN(), 0.7071067811865476, 1e16, 3.4028234663852886e38};
constexpr std::size_t special_count = sizeof(special_values) / sizeof(special_values[0]);

class fuzz_reader {
 public:
  fuzz_reader(const std::uint8_t* data, std::size_t size) noexcept : p_(data), end_(data + size) {}

  bool empty() const noexcept { return p_ == end_; }
  std::uint8_t byte() noexcept { return p_ < end_ ? *p_++ : 0; }
  /// An integer in [0, bound) (bound ≥ 1).
  std::size_t below(std::size_t bound) noexcept { return byte() % bound; }

  double real() noexcept {
    switch (byte() % 4) {
      case 0: {
        std::uint64_t bits = 0;
        for (int i = 0; i < 8; ++i) bits |= std::uint64_t{byte()} << (8 * i);
        double d;
        std::memcpy(&d, &bits, sizeof d);
        return d;
      }
      case 1: {
        const auto v = static_cast<std::int16_t>(byte() | (byte() << 8));
        return v / 64.0;
      }
      case 2: return special_values[byte() % special_count];
      default: {
        std::uint32_t bits = 0;
        for (int i = 0; i < 4; ++i) bits |= std::uint32_t{byte()} << (8 * i);
        float f;
        std::memcpy(&f, &bits, sizeof f);
        return f;
      }
    }
  }
  /// real() as T; a finite double beyond T's range becomes ±inf, as IEEE
  /// rounding does (a plain cast would be undefined behaviour there).
  template <class T> T number() noexcept {
    const double d = real();
    if (std::isfinite(d) && std::fabs(d) > static_cast<double>(std::numeric_limits<T>::max()))
      return d > 0 ? std::numeric_limits<T>::infinity() : -std::numeric_limits<T>::infinity();
    return static_cast<T>(d);
  }
  template <class T> quatkit::quaternion<T> quat() noexcept {
    const T w = number<T>(), x = number<T>(), y = number<T>(), z = number<T>();
    return quatkit::quaternion<T>::from_wxyz(w, x, y, z);
  }
  /// quat() scaled by 2^k, k from two more bytes (signed, little endian)
  /// over T's whole exponent range and past it: tiny, subnormal, huge, and
  /// overflowing or vanishing quaternions, where rescaling bugs live (k = 0
  /// past the end of the data).  The scaling is exact except where it
  /// leaves the range.
  template <class T> quatkit::quaternion<T> scaled_quat() noexcept {
    const quatkit::quaternion<T> q = quat<T>();
    constexpr int span = std::numeric_limits<T>::max_exponent - std::numeric_limits<T>::min_exponent +
                         std::numeric_limits<T>::digits + 8;
    const int k = static_cast<int>(static_cast<std::int16_t>(byte() | (byte() << 8))) % span;
    return {std::ldexp(q.w, k), std::ldexp(q.x, k), std::ldexp(q.y, k), std::ldexp(q.z, k)};
  }
  template <class T> quatkit::vec3<T> vec() noexcept {
    const T x = number<T>(), y = number<T>(), z = number<T>();
    return {x, y, z};
  }

 private:
  const std::uint8_t* p_;
  const std::uint8_t* end_;
};

/// Writes numbers as fuzz_reader reads them (raw double bits: exact).
class fuzz_writer {
 public:
  void byte(std::uint8_t b) { bytes_.push_back(b); }
  void real(double d) {
    byte(0);
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    for (int i = 0; i < 8; ++i) byte(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  void quat(const quatkit::quaternion<double>& q) {
    real(q.w), real(q.x), real(q.y), real(q.z);
  }
  void vec(const quatkit::vec3<double>& v) { real(v.x), real(v.y), real(v.z); }
  /// What fuzz_reader::scaled_quat reads: q, then the exponent k.
  void scaled_quat(const quatkit::quaternion<double>& q, int k = 0) {
    quat(q);
    const auto bits = static_cast<std::uint16_t>(static_cast<std::int16_t>(k));
    byte(static_cast<std::uint8_t>(bits & 0xFF)), byte(static_cast<std::uint8_t>(bits >> 8));
  }
  const std::vector<std::uint8_t>& bytes() const noexcept { return bytes_; }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// An invariant of the library that the input broke: print it and abort, so
/// libFuzzer keeps the input as a crash reproducer.
#define FUZZ_CHECK(condition)                                                                     \
  do {                                                                                            \
    if (!(condition)) {                                                                           \
      std::fprintf(stderr, "%s:%d: invariant failed: %s\n", __FILE__, __LINE__, #condition);     \
      std::abort();                                                                               \
    }                                                                                             \
  } while (0)

/// The entry point of a target whose `check<T>(fuzz_reader&)` reads its
/// numbers from the input, for double and then for float from what is left.
#define FUZZ_DOUBLE_THEN_FLOAT(check)                                                    \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    fuzz::fuzz_reader in(data, size);                                                  \
    check<double>(in);                                                                 \
    check<float>(in);                                                                  \
    return 0;                                                                          \
  }

template <class T> bool same_bits(T a, T b) noexcept { return std::memcmp(&a, &b, sizeof(T)) == 0; }
/// Equal bit for bit, or both NaN (NaN payloads are not part of any contract).
template <class T> bool same_value(T a, T b) noexcept { return same_bits(a, b) || (std::isnan(a) && std::isnan(b)); }
template <class T> bool same_value(const quatkit::quaternion<T>& a, const quatkit::quaternion<T>& b) noexcept {
  return same_value(a.w, b.w) && same_value(a.x, b.x) && same_value(a.y, b.y) && same_value(a.z, b.z);
}
/// ‖q‖ = 1 within tol.
template <class T> bool unit(const quatkit::quaternion<T>& q, T tol) noexcept {
  return quatkit::is_finite(q) && std::fabs(quatkit::norm(q) - T(1)) <= tol;
}
/// max |aᵢ − bᵢ| over the components, up to the sign of b (q and −q are one rotation).
template <class T> T rotation_distance(const quatkit::quaternion<T>& a, const quatkit::quaternion<T>& b) noexcept {
  const auto d = [](const quatkit::quaternion<T>& u, const quatkit::quaternion<T>& v) {
    return std::fmax(std::fmax(std::fabs(u.w - v.w), std::fabs(u.x - v.x)), std::fmax(std::fabs(u.y - v.y), std::fabs(u.z - v.z)));
  };
  return std::fmin(d(a, b), d(a, -b));
}

}  // namespace fuzz
