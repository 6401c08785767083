// quatkit/detail/exact_decimal.hpp — decimal ↔ binary conversion of float
// and double in exact integer arithmetic, for text.hpp's `fallback` back end
// (where the standard library has no floating-point to_chars / from_chars:
// Emscripten's libc++, older libc++ and libstdc++).  Internal.
//
// Why not the C library's strtod and snprintf("%.*e"), which this replaces:
// they are correct, but in a WebAssembly build they bring musl's printf and
// scanf machinery and its long-double soft float, 22 KB of the 180 KB
// module for four numbers of text; and they look at the C locale.  Here both
// directions are one small big-integer type (multiply by a small factor,
// shift, compare, subtract, divide by a small factor; a few hundred bytes of
// code):
//  - decimal → binary: the exact quotient D·10^s / 1 or D / 10^−s, scaled
//    by a power of two so that its integer part has 63–64 bits, by long
//    division; the remainder is the sticky bit, then one rounding to T's
//    precision (round half to even, subnormals included);
//  - binary → decimal: v = m·2^e is the integer m·2^e or m·5^−e / 10^−e, so
//    its decimal digits are exact; rounded to `sig` digits half to even,
//    printf's "%.*e" in round-to-nearest.
// The numbers stay as large as the text needs: "0.5" is one limb; the
// largest inputs (800 significant digits at 1e-326) are 120 limbs.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

namespace quatkit {
namespace detail {

enum class number_status { ok, out_of_range, invalid };

/// A positive decimal d₀.d₁d₂…dₙ₋₁ × 10^exponent with d₀ ≠ 0 (n ≤ 24).
struct decimal_digits {
  char digits[24];
  int count = 0;
  int exponent = 0;
};

/// A non-negative integer in 32-bit limbs, least significant first, with no
/// leading zero limb (zero has size 0).  Fixed capacity: 4096 bits, above
/// the 3,810 that the largest conversion needs.
struct big_natural {
  static constexpr int capacity = 128;
  std::uint32_t limb[capacity];
  int size = 0;

  explicit big_natural(std::uint64_t v = 0) noexcept {
    while (v != 0) {
      limb[size++] = static_cast<std::uint32_t>(v);
      v >>= 32;
    }
  }
  /// this = this·m + add.  False on overflow of the capacity (the value is then lost).
  bool multiply_add(std::uint32_t m, std::uint32_t add = 0) noexcept {
    std::uint64_t carry = add;
    for (int i = 0; i < size; ++i) {
      carry += static_cast<std::uint64_t>(limb[i]) * m;
      limb[i] = static_cast<std::uint32_t>(carry);
      carry >>= 32;
    }
    if (carry != 0) {
      if (size == capacity) return false;
      limb[size++] = static_cast<std::uint32_t>(carry);
    }
    return true;
  }
  /// this ·= base^k, base^13 < 2^32 for base ≤ 5, base^9 for base 10.
  bool multiply_power(std::uint32_t base, long long k) noexcept {
    const int step = base == 10 ? 9 : 13;
    std::uint32_t chunk = 1;
    for (int i = 0; i < step; ++i) chunk *= base;
    for (; k >= step; k -= step)
      if (!multiply_add(chunk)) return false;
    std::uint32_t last = 1;
    for (; k > 0; --k) last *= base;
    return multiply_add(last);
  }
  int bit_length() const noexcept {
    if (size == 0) return 0;
    int bits = 32 * (size - 1);
    for (std::uint32_t top = limb[size - 1]; top != 0; top >>= 1) ++bits;
    return bits;
  }
  /// this ·= 2^bits.  False if the result would not fit.
  bool shift_left(int bits) noexcept {
    if (size == 0) return true;
    const int total = bit_length() + bits;
    if (total > 32 * capacity) return false;
    const int whole = bits / 32, part = bits % 32, grown = (total + 31) / 32;
    for (int i = grown - 1; i >= 0; --i) {  // downwards: limb[i] reads only limbs ≤ i
      const int from = i - whole;
      const std::uint32_t hi = from >= 0 && from < size ? limb[from] : 0;
      const std::uint32_t lo = from >= 1 && from - 1 < size ? limb[from - 1] : 0;
      limb[i] = part == 0 ? hi : (hi << part) | (lo >> (32 - part));
    }
    size = grown;
    return true;
  }
  void shift_right_one() noexcept {
    for (int i = 0; i < size; ++i) limb[i] = (limb[i] >> 1) | (i + 1 < size ? limb[i + 1] << 31 : 0);
    trim();
  }
  /// this = this / d (d > 0); returns the remainder.
  std::uint32_t divide(std::uint32_t d) noexcept {
    std::uint64_t rest = 0;
    for (int i = size - 1; i >= 0; --i) {
      rest = (rest << 32) | limb[i];
      limb[i] = static_cast<std::uint32_t>(rest / d);
      rest %= d;
    }
    trim();
    return static_cast<std::uint32_t>(rest);
  }
  /// this −= b, for b ≤ this.
  void subtract(const big_natural& b) noexcept {
    std::int64_t borrow = 0;
    for (int i = 0; i < size; ++i) {
      borrow += static_cast<std::int64_t>(limb[i]) - (i < b.size ? static_cast<std::int64_t>(b.limb[i]) : 0);
      limb[i] = static_cast<std::uint32_t>(borrow);
      borrow = borrow < 0 ? -1 : 0;
    }
    trim();
  }
  void trim() noexcept {
    while (size > 0 && limb[size - 1] == 0) --size;
  }
};

/// −1, 0, 1 as a <, =, > b.
inline int compare(const big_natural& a, const big_natural& b) noexcept {
  if (a.size != b.size) return a.size < b.size ? -1 : 1;
  for (int i = a.size - 1; i >= 0; --i)
    if (a.limb[i] != b.limb[i]) return a.limb[i] < b.limb[i] ? -1 : 1;
  return 0;
}

/// The T nearest to digits × 10^scale (ties to even), where `digits` are
/// `count` ≥ 1 decimal characters; 0 or ±inf (overflow, or below half the
/// smallest subnormal) are `out_of_range`, too large a number for the
/// capacity `invalid` (text.hpp's limits on digits and exponents stay far
/// inside it).
template <class T> number_status exact_decimal_to_binary(const char* digits, int count, long long scale, T& out) noexcept {
  static_assert(std::numeric_limits<T>::radix == 2 && std::numeric_limits<T>::digits <= 62, "float or double");
  // Clinger's fast path: the digits and the power of ten both exact in T
  // (10^15 < 2^53 and 10^22 = 2^22·5^22 with 5^22 < 2^53; float: 10^7, 10^10),
  // so one correctly rounded multiplication or division is the answer.
  constexpr int exact_digits = std::numeric_limits<T>::digits == 53 ? 15 : 7;
  constexpr int exact_power = std::numeric_limits<T>::digits == 53 ? 22 : 10;
  if (count <= exact_digits && scale >= -exact_power && scale <= exact_power) {
    T d = 0, p = 1;
    for (int i = 0; i < count; ++i) d = d * 10 + static_cast<T>(digits[i] - '0');
    for (long long k = scale < 0 ? -scale : scale; k > 0; --k) p *= 10;
    if (d == 0) return number_status::out_of_range;
    out = scale < 0 ? d / p : d * p;
    return number_status::ok;
  }
  big_natural num, den(1);
  for (int i = 0; i < count; ++i)
    if (!num.multiply_add(10, static_cast<std::uint32_t>(digits[i] - '0'))) return number_status::invalid;
  if (num.size == 0) return number_status::out_of_range;
  if (!(scale >= 0 ? num.multiply_power(10, scale) : den.multiply_power(10, -scale))) return number_status::invalid;
  // num / den · 2^shift has an integer part q in (2^62, 2^64).
  const int shift = 63 - (num.bit_length() - den.bit_length());
  if (!(shift >= 0 ? num.shift_left(shift) : den.shift_left(-shift))) return number_status::invalid;
  if (!den.shift_left(63)) return number_status::invalid;
  std::uint64_t q = 0;
  for (int bit = 63; bit >= 0; --bit) {
    if (compare(num, den) >= 0) {
      num.subtract(den);
      q |= std::uint64_t(1) << bit;
    }
    den.shift_right_one();
  }
  const bool sticky = num.size != 0;
  // value = (q + sticky) · 2^−shift; keep T's precision, fewer bits below its normal range.
  const int length = q >> 63 != 0 ? 64 : 63;
  const long long top_exponent = length - 1 - shift;  // of the leading bit
  constexpr int precision = std::numeric_limits<T>::digits;
  constexpr int min_normal_exponent = std::numeric_limits<T>::min_exponent - 1;  // −1022 / −126
  const long long keep = top_exponent >= min_normal_exponent ? precision : precision - (min_normal_exponent - top_exponent);
  const long long drop = length - keep;  // ≥ 10 (double) / 39 (float)
  if (drop > 64) return number_status::out_of_range;  // under half the smallest subnormal: zero
  const std::uint64_t mantissa = drop == 64 ? 0 : q >> drop;
  const bool half = ((q >> (drop - 1)) & 1) != 0;
  const bool below = (q & ((std::uint64_t(1) << (drop - 1)) - 1)) != 0 || sticky;
  const std::uint64_t rounded = mantissa + (half && (below || (mantissa & 1) != 0) ? 1 : 0);
  // rounded · 2^(drop − shift): exact (`rounded` has no more bits than T's
  // grid at that exponent; a carry to 2^precision is exact too), or ±inf.
  const T v = std::ldexp(static_cast<T>(rounded), static_cast<int>(drop - shift));
  if (v == 0 || v > std::numeric_limits<T>::max()) return number_status::out_of_range;
  out = v;
  return number_status::ok;
}

/// The exact decimal digits of a positive finite double: v = n · 10^shift,
/// n's digits least significant first (at most 767 of them).
struct exact_expansion {
  std::uint64_t bits = ~std::uint64_t(0);  // of v; a NaN pattern: nothing yet
  char reversed[780];
  int length = 0;
  int shift = 0;
};

/// exact_expansion of v, computed once for consecutive calls with the same v:
/// the shortest-digits search (text.hpp) rounds one value to several lengths,
/// and the expansion of a tiny or huge double is the costly part (hundreds of digits).
inline const exact_expansion& exact_expansion_of(double v) noexcept {
  static thread_local exact_expansion cached;
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  if (cached.bits == bits) return cached;
  const int biased = static_cast<int>((bits >> 52) & 0x7FF);
  std::uint64_t m = bits & ((std::uint64_t(1) << 52) - 1);
  int e = biased == 0 ? -1074 : biased - 1075;
  if (biased != 0) m |= std::uint64_t(1) << 52;
  while ((m & 1) == 0 && e < 0) {  // fewer powers of five below
    m >>= 1;
    ++e;
  }
  // v = n · 10^shift with n an integer: m·2^e, or m·5^−e · 10^e.
  big_natural n(m);
  if (e >= 0)
    n.shift_left(e);
  else
    n.multiply_power(5, -e);
  cached.bits = bits;
  cached.shift = e >= 0 ? 0 : e;
  cached.length = 0;
  while (n.size != 0) {  // nine digits at a time
    std::uint32_t chunk = n.divide(1000000000u);
    for (int k = 0; k < 9; ++k, chunk /= 10) cached.reversed[cached.length++] = static_cast<char>('0' + chunk % 10);
  }
  while (cached.length > 1 && cached.reversed[cached.length - 1] == '0') --cached.length;
  return cached;
}

/// v (positive, finite, non-zero) correctly rounded to `sig` significant
/// digits (1 ≤ sig ≤ 24), ties to even, as printf's "%.*e" rounds; trailing
/// zeros dropped.  A float is converted through double, exactly.
inline decimal_digits exact_rounded_decimal(double v, int sig) noexcept {
  const exact_expansion& x = exact_expansion_of(v);
  const char* const reversed = x.reversed;
  const int length = x.length;
  decimal_digits d;
  d.exponent = length - 1 + x.shift;
  const int kept = length < sig ? length : sig;
  for (int i = 0; i < kept; ++i) d.digits[i] = reversed[length - 1 - i];
  d.count = kept;
  if (length > sig) {
    const char next = reversed[length - 1 - sig];
    bool rest = false;
    for (int i = length - 2 - sig; i >= 0 && !rest; --i) rest = reversed[i] != '0';
    if (next > '5' || (next == '5' && (rest || (d.digits[sig - 1] - '0') % 2 != 0))) {
      int i = sig - 1;
      while (i >= 0 && d.digits[i] == '9') d.digits[i--] = '0';
      if (i >= 0) {
        ++d.digits[i];
      } else {  // 9.99… → 10.0
        d.digits[0] = '1';
        ++d.exponent;
      }
    }
  }
  while (d.count > 1 && d.digits[d.count - 1] == '0') --d.count;
  return d;
}

}  // namespace detail
}  // namespace quatkit
