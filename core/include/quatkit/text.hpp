// quatkit/text.hpp — quaternions as text: formatting and parsing in three
// notations, exact in both directions.
//
//   notation::sheet       the reference sheet's q = [s, (x, y, z)]   "[1, (0, 0.5, -2)]"
//   notation::hamilton    w + xi + yj + zk                           "1 + 0i + 0.5j - 2k"
//   notation::array_wxyz  the components scalar first                "[1, 0, 0.5, -2]"
//
// `format(q)` writes every component as the SHORTEST decimal that reads back
// to the same float/double bit for bit (−0.0, subnormals and the largest
// values included), so `try_parse_quaternion<T>(format(q)) == q` for every
// finite quaternion.  `format` writes a non-finite component as "nan", "inf"
// or "-inf" (to show it), text that `try_parse_quaternion` refuses: no
// quatkit function takes such a q.  Neither direction looks at the C or C++ global locale: a user's
// setlocale(LC_ALL, "de_DE") or std::locale::global(...) changes nothing.
//
// Numbers go through std::to_chars / std::from_chars where the standard
// library has them for floating point (libstdc++ ≥ 11, MSVC; libc++ ≥ 14 has
// to_chars but not from_chars; Emscripten 3.1.6's libc++ 13 has neither), and
// otherwise through detail/exact_decimal.hpp: the conversions in exact
// big-integer arithmetic, correctly rounded both ways (what strtod and
// printf("%.*e") give, without the C library's locale or, in WebAssembly,
// its 22 KB of printf and scanf).  Both back ends give the same output;
// define QUATKIT_HAS_FLOAT_TO_CHARS / QUATKIT_HAS_FLOAT_FROM_CHARS to 0 or 1
// before including to override the detection.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

#include "detail/exact_decimal.hpp"
#include "quaternion.hpp"
#include "result.hpp"

#ifndef QUATKIT_HAS_FLOAT_TO_CHARS
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
#define QUATKIT_HAS_FLOAT_TO_CHARS 1
#elif defined(_LIBCPP_VERSION) && _LIBCPP_VERSION >= 14000 && !defined(__APPLE__)
// libc++ 14+ ships floating-point to_chars (not from_chars) without
// announcing __cpp_lib_to_chars; Apple's copy gates it on the OS version.
#define QUATKIT_HAS_FLOAT_TO_CHARS 1
#else
#define QUATKIT_HAS_FLOAT_TO_CHARS 0
#endif
#endif

#ifndef QUATKIT_HAS_FLOAT_FROM_CHARS
#if defined(__cpp_lib_to_chars) && __cpp_lib_to_chars >= 201611L
#define QUATKIT_HAS_FLOAT_FROM_CHARS 1
#else
#define QUATKIT_HAS_FLOAT_FROM_CHARS 0
#endif
#endif

namespace quatkit {

/// How a quaternion is written as text (see the top of this header).
enum class notation {
  sheet,      ///< "[s, (x, y, z)]", the reference sheet's notation, e.g. "[1, (0, 0.5, -2)]"
  hamilton,   ///< "w + xi + yj + zk", negative components with " - ", e.g. "1 + 0i + 0.5j - 2k"
  array_wxyz  ///< "[w, x, y, z]", scalar first, e.g. "[1, 0, 0.5, -2]"
};

namespace detail {

/// Which number conversion to use.  `standard` means std::to_chars /
/// std::from_chars, silently replaced by `fallback` where the library lacks
/// them; `fallback` forces detail/exact_decimal.hpp (exposed so the tests can
/// check that both paths agree on every platform).
enum class text_backend { standard, fallback };

template <class T> struct text_traits {
  static_assert(std::is_same<T, float>::value || std::is_same<T, double>::value,
                "quatkit text functions support float and double");
  /// Significant digits that always round-trip (9 / 17).
  static constexpr int max_digits = std::numeric_limits<T>::max_digits10;
  /// Significant digits kept when parsing; the rest only decide a sticky
  /// digit.  A halfway point between two adjacent floats has at most 112
  /// (float) / 767 (double) significant digits, so truncating beyond these
  /// caps and appending a non-zero digit if anything non-zero was dropped
  /// leaves the correctly rounded result unchanged — and bounds the work.
  static constexpr int parse_digits = std::is_same<T, float>::value ? 200 : 800;
  /// Decimal exponents (of the leading digit) beyond which the value
  /// certainly overflows / certainly rounds to zero.
  static constexpr long long max_sci_exponent = std::numeric_limits<T>::max_exponent10;  // 38 / 308
  static constexpr long long min_sci_exponent =
      std::numeric_limits<T>::min_exponent10 - std::numeric_limits<T>::max_digits10 - 2;  // −48 / −326
};

/// Bit-for-bit equality (tells −0.0 from +0.0).
template <class T> bool same_bits(T a, T b) noexcept { return std::memcmp(&a, &b, sizeof(T)) == 0; }

inline bool is_space(char c) noexcept { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
inline bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

/// Reads the "±XX" after the 'e' of a scientific form, up to `end`.
inline bool read_exponent(const char* s, const char* end, int& exponent) noexcept {
  bool negative = false;
  if (s < end && (*s == '+' || *s == '-')) negative = *s++ == '-';
  if (s == end) return false;
  int e = 0;
  for (; s < end; ++s) {
    if (!is_digit(*s) || e > 100000) return false;
    e = e * 10 + (*s - '0');
  }
  exponent = negative ? -e : e;
  return true;
}

/// Reads "d[.ddd]e±XX" (what to_chars writes in scientific form for a
/// positive finite non-zero value) into `out`.  False if the text is not that.
inline bool read_scientific(const char* s, const char* end, decimal_digits& out) noexcept {
  out.count = 0;
  out.exponent = 0;
  while (s < end && (is_digit(*s) || *s == '.')) {
    if (*s != '.') {
      if (out.count >= static_cast<int>(sizeof(out.digits))) return false;
      out.digits[out.count++] = *s;
    }
    ++s;
  }
  if (out.count == 0 || out.digits[0] == '0' || s == end || (*s != 'e' && *s != 'E')) return false;
  if (!read_exponent(s + 1, end, out.exponent)) return false;
  while (out.count > 1 && out.digits[out.count - 1] == '0') --out.count;  // "1.50e+00" → 1.5
  return true;
}

/// Writes a non-negative integer in decimal; returns one past the end.
inline char* write_unsigned(char* out, unsigned long long n) noexcept {
  char tmp[24];
  int k = 0;
  do {
    tmp[k++] = static_cast<char>('0' + n % 10);
    n /= 10;
  } while (n != 0);
  while (k > 0) *out++ = tmp[--k];
  return out;
}

/// The correctly rounded T nearest to digits × 10^scale, where `digits` are
/// `count` ≥ 1 decimal digits, the first non-zero, and the value's decimal
/// exponent scale + count − 1 lies within text_traits<T>'s range (so the
/// text handed to the converter is short).  Overflow and underflow to zero
/// are `out_of_range`; subnormal results are fine.
template <class T>
number_status decimal_to_binary(const char* digits, int count, long long scale, text_backend backend, T& out) {
  if (count <= 0 || count > text_traits<T>::parse_digits + 1) return number_status::invalid;
#if QUATKIT_HAS_FLOAT_FROM_CHARS
  if (backend == text_backend::standard) {
    // "DDDDe-SS": no decimal point, so no locale could misread it.
    char buf[text_traits<T>::parse_digits + 32];
    std::memcpy(buf, digits, static_cast<std::size_t>(count));
    char* p = buf + count;
    *p++ = 'e';
    if (scale < 0) *p++ = '-';
    p = write_unsigned(p, static_cast<unsigned long long>(scale < 0 ? -scale : scale));
    T v = 0;
    const std::from_chars_result r = std::from_chars(buf, p, v, std::chars_format::general);
    if (r.ec == std::errc::result_out_of_range) return number_status::out_of_range;
    if (r.ec != std::errc() || r.ptr != p) return number_status::invalid;
    if (v == 0 || std::isinf(v)) return number_status::out_of_range;  // libraries differ on flagging these
    out = v;
    return number_status::ok;
  }
#else
  (void)backend;
#endif
  return exact_decimal_to_binary(digits, count, scale, out);
}

/// The shortest correctly rounded decimal of a positive finite non-zero v:
/// std::to_chars in scientific form (Ryu-style shortest round trip).
template <class T> bool shortest_decimal_to_chars(T v, decimal_digits& out) noexcept {
#if QUATKIT_HAS_FLOAT_TO_CHARS
  char buf[48];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::scientific);
  return r.ec == std::errc() && read_scientific(buf, r.ptr, out);
#else
  (void)v;
  (void)out;
  return false;
#endif
}

/// v (positive, finite, non-zero) correctly rounded to `sig` significant
/// digits, ties to even (printf's "%.*e"); trailing zeros dropped.
template <class T> decimal_digits rounded_decimal(T v, int sig) noexcept {
  return exact_rounded_decimal(static_cast<double>(v), sig);  // a float widens exactly
}

/// The next / previous decimal with the same number of significant digits
/// (the grid below 10^e is ten times finer, hence the "1000" special case).
inline void next_decimal(decimal_digits& d) noexcept {
  int i = d.count - 1;
  while (i >= 0 && d.digits[i] == '9') d.digits[i--] = '0';
  if (i >= 0) {
    ++d.digits[i];
  } else {  // 9.99 → 10.0 = 1.00e+1
    d.digits[0] = '1';
    ++d.exponent;
  }
}
inline void previous_decimal(decimal_digits& d) noexcept {
  bool power_of_ten = d.digits[0] == '1';
  for (int i = 1; i < d.count && power_of_ten; ++i) power_of_ten = d.digits[i] == '0';
  if (power_of_ten) {  // 1.00e+1 → 9.99
    for (int i = 0; i < d.count; ++i) d.digits[i] = '9';
    --d.exponent;
    return;
  }
  int i = d.count - 1;
  while (d.digits[i] == '0') d.digits[i--] = '9';
  --d.digits[i];
}

template <class T> bool reads_back(const decimal_digits& d, T v, text_backend backend) {
  T back = 0;
  return decimal_to_binary(d.digits, d.count, static_cast<long long>(d.exponent) - (d.count - 1), backend, back) ==
             number_status::ok &&
         same_bits(back, v);
}

/// Among the decimals with `sig` significant digits, the one that reads back
/// to v and is nearest to it, if any.  If any `sig`-digit decimal reads back,
/// one of the correctly rounded one and its two neighbours does: the set of
/// reals that round to v is an interval containing v.
template <class T> bool candidate(T v, int sig, text_backend backend, decimal_digits& out) {
  const decimal_digits nearest = rounded_decimal(v, sig);
  if (nearest.count == 0) return false;
  // rounded_decimal dropped trailing zeros; restore sig digits for the neighbours.
  decimal_digits padded = nearest;
  while (padded.count < sig) padded.digits[padded.count++] = '0';
  if (reads_back(nearest, v, backend)) {
    out = nearest;
    return true;
  }
  decimal_digits up = padded, down = padded;
  next_decimal(up);
  previous_decimal(down);
  for (decimal_digits* c : {&up, &down}) {
    while (c->count > 1 && c->digits[c->count - 1] == '0') --c->count;
    if (reads_back(*c, v, backend)) {
      out = *c;
      return true;
    }
  }
  return false;
}

/// The shortest round-trip decimal of a positive finite non-zero v without
/// to_chars: binary search on the number of significant digits (reading
/// back is monotone in it — a p-digit decimal is also a (p+1)-digit one),
/// nearest candidate at the shortest length, as std::to_chars chooses.
template <class T> decimal_digits shortest_decimal_fallback(T v, text_backend parse_backend = text_backend::fallback) {
  int lo = 1, hi = text_traits<T>::max_digits;  // max_digits10 digits always read back
  decimal_digits best;
  while (lo < hi) {
    const int mid = lo + (hi - lo) / 2;
    if (candidate(v, mid, parse_backend, best))
      hi = mid;
    else
      lo = mid + 1;
  }
  if (!candidate(v, lo, parse_backend, best)) best = rounded_decimal(v, text_traits<T>::max_digits);
  return best;
}

/// d in fixed notation ("0.001", "1500", "12.5"): a large integer is padded
/// with zeros, not with the binary value's exact digits (unlike libstdc++'s
/// plain to_chars), so both back ends agree.
inline char* write_fixed(char* out, const decimal_digits& d) noexcept {
  const int n = d.count, e = d.exponent;
  if (e >= n - 1) {
    for (int i = 0; i < n; ++i) *out++ = d.digits[i];
    for (int i = n; i <= e; ++i) *out++ = '0';
  } else if (e >= 0) {
    for (int i = 0; i <= e; ++i) *out++ = d.digits[i];
    *out++ = '.';
    for (int i = e + 1; i < n; ++i) *out++ = d.digits[i];
  } else {
    *out++ = '0';
    *out++ = '.';
    for (int i = 1; i < -e; ++i) *out++ = '0';
    for (int i = 0; i < n; ++i) *out++ = d.digits[i];
  }
  return out;
}

/// d in scientific notation as C and to_chars write it ("1e-07", "1.5e+20":
/// the exponent with a sign and at least two digits).
inline char* write_exponent_form(char* out, const decimal_digits& d) noexcept {
  const int abs_e = d.exponent < 0 ? -d.exponent : d.exponent;
  *out++ = d.digits[0];
  if (d.count > 1) {
    *out++ = '.';
    for (int i = 1; i < d.count; ++i) *out++ = d.digits[i];
  }
  *out++ = 'e';
  *out++ = d.exponent < 0 ? '-' : '+';
  if (abs_e < 10) *out++ = '0';
  return write_unsigned(out, static_cast<unsigned long long>(abs_e));
}

/// Lays out a decimal as std::to_chars's plain shortest format does: fixed
/// or scientific, whichever is shorter, fixed on a tie.
inline char* write_decimal(char* out, bool negative, const decimal_digits& d) noexcept {
  if (negative) *out++ = '-';
  const int n = d.count, e = d.exponent;
  const int abs_e = e < 0 ? -e : e;
  const int sci_len = n + (n > 1 ? 1 : 0) + 2 + (abs_e >= 100 ? 3 : 2);
  const int fixed_len = e >= n - 1 ? e + 1 : (e >= 0 ? n + 1 : n + 1 - e);
  return fixed_len <= sci_len ? write_fixed(out, d) : write_exponent_form(out, d);
}

/// Writes "nan", "inf", "-inf", "0", "-0", or nothing (returns nullptr).
template <class T> char* write_special(char* out, T v) noexcept {
  const char* s = nullptr;
  if (std::isnan(v))
    s = "nan";  // whatever the sign bit
  else if (std::isinf(v))
    s = v < 0 ? "-inf" : "inf";
  else if (v == 0)
    s = std::signbit(v) ? "-0" : "0";
  if (s == nullptr) return nullptr;
  while (*s != '\0') *out++ = *s++;
  return out;
}

/// Buffer size that fits any number written below (at most 25 characters).
constexpr std::size_t number_buffer = 48;

/// The shortest text that reads back to v bit for bit; returns one past the end.
template <class T> char* write_shortest(char* out, T v, text_backend backend = text_backend::standard) {
  if (char* end = write_special(out, v)) return end;
  const T magnitude = std::fabs(v);
  decimal_digits d;
  if (backend != text_backend::standard || !shortest_decimal_to_chars(magnitude, d)) d = shortest_decimal_fallback(magnitude);
  return write_decimal(out, std::signbit(v), d);
}

/// v with `sig` significant digits (1 ≤ sig ≤ max_digits10), as printf's
/// "%.*g" in the C locale: trailing zeros dropped, exponent form when the
/// exponent is < −4 or ≥ sig.
template <class T> char* write_significant(char* out, T v, int sig, text_backend backend = text_backend::standard) {
  if (char* end = write_special(out, v)) return end;
  sig = sig < 1 ? 1 : (sig > text_traits<T>::max_digits ? text_traits<T>::max_digits : sig);
#if QUATKIT_HAS_FLOAT_TO_CHARS
  if (backend == text_backend::standard) {
    const std::to_chars_result r = std::to_chars(out, out + number_buffer, v, std::chars_format::general, sig);
    if (r.ec == std::errc()) return r.ptr;
  }
#else
  (void)backend;
#endif
  // printf's %g from the correctly rounded digits: exponent form when the
  // exponent (after rounding) is < −4 or ≥ sig, trailing zeros dropped.
  const decimal_digits d = rounded_decimal(std::fabs(v), sig);
  if (d.count == 0) return out;  // not reached: v is finite and non-zero here
  if (std::signbit(v)) *out++ = '-';
  return d.exponent < -4 || d.exponent >= sig ? write_exponent_form(out, d) : write_fixed(out, d);
}

/// Assembles the notation from a per-component writer.
template <class T, class Writer> std::string format_with(const quaternion<T>& q, notation n, Writer write) {
  const T c[4] = {q.w, q.x, q.y, q.z};
  char buf[number_buffer];
  std::string s;
  s.reserve(4 * 16 + 16);
  if (n == notation::hamilton) {
    static const char units[4] = {'\0', 'i', 'j', 'k'};
    for (int k = 0; k < 4; ++k) {
      const char* end = write(buf, c[k]);
      const char* begin = buf;
      if (k > 0) {
        const bool minus = *begin == '-';
        s += minus ? " - " : " + ";
        if (minus) ++begin;  // the operator carries the sign
      }
      s.append(begin, end);
      if (k > 0) s += units[k];
    }
    return s;
  }
  const bool sheet = n == notation::sheet;
  s += '[';
  for (int k = 0; k < 4; ++k) {
    if (k > 0) s += ", ";
    if (sheet && k == 1) s += '(';
    s.append(buf, write(buf, c[k]));
  }
  if (sheet) s += ')';
  s += ']';
  return s;
}

template <class T> std::string format_shortest(const quaternion<T>& q, notation n, text_backend backend) {
  return format_with(q, n, [backend](char* out, T v) { return write_shortest(out, v, backend); });
}

template <class T> result<quaternion<T>> try_parse_quaternion_with(std::string_view text, text_backend backend);

template <class T>
std::string format_significant(const quaternion<T>& q, notation n, int significant_digits, text_backend backend) {
  return format_with(q, n, [backend, significant_digits](char* out, T v) {
    char* end = write_significant(out, v, significant_digits, backend);
    // Rounding up can carry past the largest finite value (the largest
    // double at 2 digits is "1.8e+308"), text no parser reads as a finite
    // number: take more digits until it reads back (max_digits10 always
    // does).  Found by tests/fuzz/fuzz_text_parse.
    for (int sig = significant_digits; std::isfinite(v) && std::fabs(v) > std::numeric_limits<T>::max() / 2 &&
                                       sig < text_traits<T>::max_digits &&
                                       !try_parse_quaternion_with<T>(std::string_view(out, static_cast<std::size_t>(end - out)), backend);)
      end = write_significant(out, v, ++sig, backend);
    return end;
  });
}

// ---------------------------------------------------------------------------
// Parsing: a hand-written scanner over [begin, end) that never looks past
// end, touches each character once, and hands each number to the converter
// as a bounded "DDDDe±N" string (so the work is linear in the input).

template <class T> class quaternion_parser {
 public:
  quaternion_parser(std::string_view text, text_backend backend) noexcept
      : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()), backend_(backend) {}

  result<quaternion<T>> run() {
    skip_space();
    if (p_ == end_) return fail("parse_quaternion: expected a quaternion ('[' or a Hamilton term), found end of text");
    T c[4] = {0, 0, 0, 0};
    if (*p_ == '[') {
      if (!parse_bracketed(c)) return error_;
    } else {
      if (!parse_hamilton(c)) return error_;
    }
    skip_space();
    if (p_ != end_) return fail("parse_quaternion: expected end of text after the quaternion");
    return quaternion<T>::from_wxyz(c[0], c[1], c[2], c[3]);
  }

 private:
  enum class scan { ok, absent, failed };

  const char* begin_;
  const char* p_;
  const char* end_;
  text_backend backend_;
  error error_{errc::parse_error, "", 0};

  error fail(const char* message) noexcept { return fail_at(message, p_); }
  error fail_at(const char* message, const char* at) noexcept {
    error_ = error{errc::parse_error, message, static_cast<std::size_t>(at - begin_)};
    return error_;
  }
  void skip_space() noexcept {
    while (p_ < end_ && is_space(*p_)) ++p_;
  }
  bool accept(char c) noexcept {
    skip_space();
    if (p_ < end_ && *p_ == c) {
      ++p_;
      return true;
    }
    return false;
  }
  bool expect(char c, const char* message) noexcept {
    if (accept(c)) return true;
    fail(message);
    return false;
  }
  /// Case-insensitive match of a lower-case word at p_.
  bool match_word(const char* word) const noexcept {
    const char* p = p_;
    for (; *word != '\0'; ++word, ++p) {
      if (p == end_ || (*p | 0x20) != *word) return false;
    }
    return true;
  }

  /// A number without its sign at p_: digits [. digits] [e [sign] digits],
  /// or the words "inf", "infinity", "nan" (any case; the caller refuses
  /// them, naming the component).  `start` is where its sign was.
  scan read_unsigned(bool negative, const char* start, T& value) {
    if (match_word("inf")) {
      p_ += 3;
      if (match_word("inity")) p_ += 5;
      value = negative ? -std::numeric_limits<T>::infinity() : std::numeric_limits<T>::infinity();
      return scan::ok;
    }
    if (match_word("nan")) {
      p_ += 3;
      value = negative ? -std::numeric_limits<T>::quiet_NaN() : std::numeric_limits<T>::quiet_NaN();
      return scan::ok;
    }
    if (p_ == end_ || !(is_digit(*p_) || *p_ == '.')) return scan::absent;

    constexpr int cap = text_traits<T>::parse_digits;
    char digits[cap + 1];
    int count = 0;
    long long scale = 0;  // value = digits × 10^scale
    bool sticky = false, any = false;
    for (; p_ < end_ && is_digit(*p_); ++p_) {
      any = true;
      if (count == 0 && *p_ == '0') continue;  // leading zero
      if (count < cap) {
        digits[count++] = *p_;
      } else {
        ++scale;
        sticky = sticky || *p_ != '0';
      }
    }
    if (p_ < end_ && *p_ == '.') {
      ++p_;
      for (; p_ < end_ && is_digit(*p_); ++p_) {
        any = true;
        if (count == 0 && *p_ == '0') {
          --scale;
        } else if (count < cap) {
          digits[count++] = *p_;
          --scale;
        } else {
          sticky = sticky || *p_ != '0';
        }
      }
    }
    if (!any) {
      fail_at("parse_quaternion: expected a digit before or after '.'", start);
      return scan::failed;
    }
    if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
      ++p_;
      bool exponent_negative = false;
      if (p_ < end_ && (*p_ == '+' || *p_ == '-')) exponent_negative = *p_++ == '-';
      if (p_ == end_ || !is_digit(*p_)) {
        fail("parse_quaternion: expected digits in the exponent");
        return scan::failed;
      }
      long long e = 0;
      for (; p_ < end_ && is_digit(*p_); ++p_)
        if (e < 1000000000LL) e = e * 10 + (*p_ - '0');  // saturates far beyond any range
      scale += exponent_negative ? -e : e;
    }
    if (count == 0) {  // all digits zero, whatever the exponent
      value = negative ? -T(0) : T(0);
      return scan::ok;
    }
    if (sticky) {
      digits[count++] = '1';
      --scale;
    }
    const long long sci = scale + count - 1;
    T magnitude = 0;
    if (sci > text_traits<T>::max_sci_exponent || sci < text_traits<T>::min_sci_exponent ||
        decimal_to_binary(digits, count, scale, backend_, magnitude) != number_status::ok) {
      fail_at("parse_quaternion: number out of range", start);
      return scan::failed;
    }
    value = negative ? -magnitude : magnitude;
    return scan::ok;
  }

  /// "inf", "infinity" and "nan" (any case, signed, "nan(...)") are read as
  /// words so that the error can say what they are, then refused here, at
  /// the component (slot 0 = w … 3 = z) they were given for: a quaternion's
  /// components are finite, as "1e309" (an error) and `format` (which writes
  /// "nan"/"inf" only for a q no function accepts) already had it.
  bool finite_or_fail(T value, int slot, const char* start) noexcept {
    if (std::isfinite(value)) return true;
    static const char* const not_finite[4] = {
        "parse_quaternion: the scalar part (w) is not a finite number (inf and nan are refused)",
        "parse_quaternion: the x component is not a finite number (inf and nan are refused)",
        "parse_quaternion: the y component is not a finite number (inf and nan are refused)",
        "parse_quaternion: the z component is not a finite number (inf and nan are refused)"};
    fail_at(not_finite[slot], start);
    return false;
  }

  /// A number with an optional sign attached ("-2", "+.5"), for component `slot`.
  bool read_signed(const char* message, int slot, T& value) {
    skip_space();
    const char* start = p_;
    bool negative = false;
    if (p_ < end_ && (*p_ == '+' || *p_ == '-')) negative = *p_++ == '-';
    switch (read_unsigned(negative, start, value)) {
      case scan::ok: return finite_or_fail(value, slot, start);
      case scan::failed: return false;
      case scan::absent: break;
    }
    fail(message);
    return false;
  }

  /// "[s, (x, y, z)]" or "[w, x, y, z]".
  bool parse_bracketed(T (&c)[4]) {
    ++p_;  // '['
    if (!read_signed("parse_quaternion: expected a number for the scalar part", 0, c[0])) return false;
    if (!expect(',', "parse_quaternion: expected ',' after the scalar part")) return false;
    if (accept('(')) {
      return read_signed("parse_quaternion: expected a number for the x component", 1, c[1]) &&
             expect(',', "parse_quaternion: expected ',' after the x component") &&
             read_signed("parse_quaternion: expected a number for the y component", 2, c[2]) &&
             expect(',', "parse_quaternion: expected ',' after the y component") &&
             read_signed("parse_quaternion: expected a number for the z component", 3, c[3]) &&
             expect(')', "parse_quaternion: expected ')' after the z component") &&
             expect(']', "parse_quaternion: expected ']' after the vector part");
    }
    return read_signed("parse_quaternion: expected a number or '(' for the x component", 1, c[1]) &&
           expect(',', "parse_quaternion: expected ',' after the x component") &&
           read_signed("parse_quaternion: expected a number for the y component", 2, c[2]) &&
           expect(',', "parse_quaternion: expected ',' after the y component") &&
           read_signed("parse_quaternion: expected a number for the z component", 3, c[3]) &&
           expect(']', "parse_quaternion: expected ']' after the z component");
  }

  /// "w + xi + yj + zk": terms in any order, each of real, i, j, k at most
  /// once, missing ones zero, a bare unit meaning coefficient 1.
  bool parse_hamilton(T (&c)[4]) {
    bool seen[4] = {false, false, false, false};
    skip_space();
    bool negative = false;
    const char* after_operator_message = "parse_quaternion: expected a number or 'i', 'j', 'k' after the sign";
    if (p_ < end_ && (*p_ == '+' || *p_ == '-')) {  // optional unary sign on the first term
      negative = *p_++ == '-';
      skip_space();
    } else {
      after_operator_message = "parse_quaternion: expected a number or 'i', 'j', 'k'";
    }
    for (;;) {
      const char* term = p_;
      T value = 1;  // an omitted coefficient
      bool has_number = false;
      switch (read_unsigned(false, term, value)) {
        case scan::ok: has_number = true; break;
        case scan::failed: return false;
        case scan::absent: break;
      }
      if (has_number) skip_space();
      int slot = 0;
      if (p_ < end_ && (*p_ == 'i' || *p_ == 'j' || *p_ == 'k')) {
        slot = 1 + (*p_ - 'i');
        ++p_;
      } else if (!has_number) {
        fail(after_operator_message);
        return false;
      }
      if (has_number && !finite_or_fail(value, slot, term)) return false;
      skip_space();
      // Check what follows before the duplicate check: "1 + 2x" is about the x.
      if (p_ < end_ && *p_ != '+' && *p_ != '-') {
        fail(slot == 0 ? "parse_quaternion: expected 'i', 'j', 'k', '+', '-' or end of text after a number"
                       : "parse_quaternion: expected '+', '-' or end of text after a term");
        return false;
      }
      if (seen[slot]) {
        static const char* const twice[4] = {
            "parse_quaternion: the real term appears twice", "parse_quaternion: the i term appears twice",
            "parse_quaternion: the j term appears twice", "parse_quaternion: the k term appears twice"};
        fail_at(twice[slot], term);
        return false;
      }
      seen[slot] = true;
      c[slot] = negative ? -value : value;
      if (p_ == end_) return true;
      negative = *p_++ == '-';
      skip_space();
      after_operator_message = negative ? "parse_quaternion: expected a number or 'i', 'j', 'k' after '-'"
                                        : "parse_quaternion: expected a number or 'i', 'j', 'k' after '+'";
    }
  }
};

template <class T> result<quaternion<T>> try_parse_quaternion_with(std::string_view text, text_backend backend) {
  return quaternion_parser<T>(text, backend).run();
}

}  // namespace detail

/// The quaternion as text in notation `n` (default: the sheet's "[s, (x, y, z)]"),
/// each component the shortest decimal that reads back bit for bit (as
/// std::to_chars's shortest form: "0.1", "-2", "1e-07", "1.5e+20"), −0.0 as
/// "-0", NaN as "nan" (sign dropped), infinities as "inf"/"-inf" (text that
/// `try_parse_quaternion` refuses: it reads finite quaternions only).
/// In Hamilton form a negative (or −0) x, y, z is written " - |x|i".
/// Any quaternion, unit or not.  Locale-independent.
/// @code
/// const quatd q = from_axis_angle(vec3d{0, 0, 1}, radians_from_degrees(90.0));
/// std::cout << format(q) << '\n' << format(q, notation::hamilton, 4) << '\n' << format(q, notation::array_wxyz, 4) << '\n';
/// // → [0.7071067811865476, (0, 0, 0.7071067811865475)]
/// // → 0.7071 + 0i + 0j + 0.7071k
/// // → [0.7071, 0, 0, 0.7071]
/// @endcode
template <class T> std::string format(const quaternion<T>& q, notation n = notation::sheet) {
  return detail::format_shortest(q, n, detail::text_backend::standard);
}

/// For user interfaces: the components with `significant_digits` significant
/// digits (clamped to [1, max_digits10]) as printf's "%.*g" in the C locale
/// ("0.333333" for 1/3 at 6 digits, "1e-07", trailing zeros dropped).  Does
/// not generally read back exactly, but always parses: a value next to the
/// largest finite one that would round past it gets more digits.  Locale-independent.
template <class T> std::string format(const quaternion<T>& q, notation n, int significant_digits) {
  return detail::format_significant(q, n, significant_digits, detail::text_backend::standard);
}

/// Writes format(q), the sheet notation with shortest round-trip components
/// (ignores the stream's precision and locale).
/// @code
/// std::cout << quatd{0.5, -0.5, 0.5, -0.5} << '\n';
/// // → [0.5, (-0.5, 0.5, -0.5)]
/// @endcode
template <class T> std::ostream& operator<<(std::ostream& os, const quaternion<T>& q) { return os << format(q); }

/// Reads a quaternion in any of the three notations:
///   "[s, (x, y, z)]", "[w, x, y, z]", or "w + xi + yj + zk" with the terms in
///   any order, missing terms zero, an omitted coefficient 1 ("-i + k"), each
///   of the real, i, j, k terms at most once; a leading sign on the first term,
///   '+'/'-' between terms (not both: "1 + -2i" and "--1" are errors).
/// Whitespace is allowed between tokens.  Numbers: optional sign (attached),
/// decimal or exponent form ("1e-3", "-.5", "+2."); correctly rounded
/// straight to T (a float is not read through double), locale-independent.
/// Components are finite: "inf", "infinity" and "nan" (any case, signed,
/// "nan(…)", in every notation) are refused, with a message naming the
/// component and the position of the number; so is a finite number that
/// overflows or rounds to zero ("1e309", "1e-400"), not read as ±inf or 0.
/// Errors (errc::parse_error): the message says what was expected
/// ("parse_quaternion: expected ',' after the scalar part") and
/// error.position is the byte offset in `text`.  Reads only [data, data+size)
/// (no NUL needed), work linear in the length, allocates nothing, never
/// throws.
/// @code
/// const auto r = try_parse_quaternion<double>("[1, (0, nan, 0)]");
/// std::cout << to_string(r.error().code) << " at " << r.error().position << '\n';
/// std::cout << try_parse_quaternion<double>("0.5 + 0.5i + 0.5j + 0.5k").value() << '\n';
/// // → parse_error at 8
/// // → [0.5, (0.5, 0.5, 0.5)]
/// @endcode
template <class T> result<quaternion<T>> try_parse_quaternion(std::string_view text) {
  return detail::try_parse_quaternion_with<T>(text, detail::text_backend::standard);
}

/// Unchecked form of try_parse_quaternion.  Precondition: `text` is a valid
/// quaternion.  Fallback: malformed text gives the identity.
/// @code
/// std::cout << parse_quaternion<double>("[0.5, (0.5, 0.5, 0.5)]") << '\n';
/// // → [0.5, (0.5, 0.5, 0.5)]
/// @endcode
template <class T> quaternion<T> parse_quaternion(std::string_view text) {
  return try_parse_quaternion<T>(text).value_or(quaternion<T>::identity());
}

}  // namespace quatkit
