// Text: format and parse quaternions in the sheet's "[s, (x, y, z)]", Hamilton
// "w + xi + yj + zk" and "[w, x, y, z]" notations.  Specification:
//  * format → parse is the identity bit for bit (−0.0, subnormals, the
//    extremes, infinities; NaN stays NaN), through both number back ends;
//  * each number is the shortest decimal that reads back;
//  * parsing is correctly rounded (straight to float, not through double),
//    locale-independent, and reports malformed text with a message and the
//    byte offset, reading nothing past the string_view.
#include <quatkit/text.hpp>

#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <locale>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit::detail::text_backend;
using quatkit_test::type_name;

namespace {

template <class T> struct uint_of;
template <> struct uint_of<float> { using type = std::uint32_t; };
template <> struct uint_of<double> { using type = std::uint64_t; };

template <class T> T from_bits(typename uint_of<T>::type b) {
  T v;
  std::memcpy(&v, &b, sizeof v);
  return v;
}
template <class T> typename uint_of<T>::type to_bits(T v) {
  typename uint_of<T>::type b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

/// Bit-identical, except that any NaN matches any NaN (payloads are not kept).
template <class T> bool same(T a, T b) { return (std::isnan(a) && std::isnan(b)) || to_bits(a) == to_bits(b); }
template <class T> bool same(const quaternion<T>& a, const quaternion<T>& b) {
  return same(a.w, b.w) && same(a.x, b.x) && same(a.y, b.y) && same(a.z, b.z);
}

/// A scalar from a mix that covers the whole type: arbitrary bit patterns
/// (every finite value, infinities, NaNs), subnormals, ±0, powers of two and
/// their neighbours (where the rounding interval is lopsided), short
/// decimals, and the extremes.
template <class T> T random_scalar(quatkit_test::rng& r) {
  using U = typename uint_of<T>::type;
  constexpr int bits = 8 * sizeof(T);
  constexpr int mantissa_bits = std::numeric_limits<T>::digits - 1;
  const U sign = static_cast<U>(r.next_u64() & 1) << (bits - 1);
  const U mantissa_mask = (U(1) << mantissa_bits) - 1;
  switch (r.next_u64() % 10) {
    case 0:
    case 1:
    case 2:
    case 3: return from_bits<T>(static_cast<U>(r.next_u64()));  // anything at all
    case 4: return from_bits<T>(sign | (static_cast<U>(r.next_u64()) & mantissa_mask));  // subnormal (or ±0)
    case 5: return sign ? -T(0) : T(0);
    case 6: {
      const int e = static_cast<int>(r.next_u64() % (std::numeric_limits<T>::max_exponent - std::numeric_limits<T>::min_exponent +
                                                      mantissa_bits + 1)) +
                    std::numeric_limits<T>::min_exponent - mantissa_bits - 1;
      T v = std::ldexp(T(1), e);
      const int step = static_cast<int>(r.next_u64() % 3);
      if (step == 1) v = std::nextafter(v, T(0));
      if (step == 2) v = std::nextafter(v, std::numeric_limits<T>::infinity());
      return sign ? -v : v;
    }
    case 7: {
      const double k = static_cast<double>(static_cast<int>(r.next_u64() % 20001) - 10000);
      return static_cast<T>(k / std::pow(10.0, static_cast<double>(r.next_u64() % 8)));
    }
    case 8: {
      T v = (r.next_u64() & 1) ? std::numeric_limits<T>::max() : std::numeric_limits<T>::min();
      for (int i = static_cast<int>(r.next_u64() % 4); i > 0; --i) v = std::nextafter(v, T(0));
      return sign ? -v : v;
    }
    default: return static_cast<T>(r.uniform(-2, 2));
  }
}

template <class T> quaternion<T> random_quaternion(quatkit_test::rng& r) {
  const T w = random_scalar<T>(r), x = random_scalar<T>(r), y = random_scalar<T>(r), z = random_scalar<T>(r);
  return quaternion<T>::from_wxyz(w, x, y, z);
}

template <class T> std::string shortest(T v, text_backend b) {
  char buf[detail::number_buffer];
  return std::string(buf, detail::write_shortest(buf, v, b));
}
template <class T> std::string significant(T v, int digits, text_backend b) {
  char buf[detail::number_buffer];
  return std::string(buf, detail::write_significant(buf, v, digits, b));
}

/// The significant digits and decimal exponent of a number as we write it
/// ("-0.00125" → "125", −3), read independently of the library.
struct decimal {
  std::string digits;
  long exponent = 0;
  bool operator==(const decimal& o) const { return digits == o.digits && exponent == o.exponent; }
};
decimal decompose(const std::string& s) {
  decimal d;
  long point = -1, count = 0;
  std::size_t i = 0;
  if (i < s.size() && s[i] == '-') ++i;
  for (; i < s.size() && s[i] != 'e'; ++i) {
    if (s[i] == '.') {
      point = count;
      continue;
    }
    d.digits += s[i];
    ++count;
  }
  if (point < 0) point = count;
  const long e = i < s.size() ? std::strtol(s.c_str() + i + 1, nullptr, 10) : 0;
  std::size_t lead = 0;
  while (lead + 1 < d.digits.size() && d.digits[lead] == '0') ++lead;
  d.digits.erase(0, lead);
  d.exponent = point - 1 - static_cast<long>(lead) + e;
  while (d.digits.size() > 1 && d.digits.back() == '0') d.digits.pop_back();
  return d;
}

template <class T> T c_strto(const char* s) {
  if (sizeof(T) == sizeof(float)) return static_cast<T>(std::strtof(s, nullptr));
  return static_cast<T>(std::strtod(s, nullptr));
}

const text_backend backends[] = {text_backend::standard, text_backend::fallback};
const char* backend_name(text_backend b) { return b == text_backend::standard ? "standard" : "fallback"; }
const notation notations[] = {notation::sheet, notation::hamilton, notation::array_wxyz};

}  // namespace

TEMPLATE_TEST_CASE("format: exact strings for simple values in each notation", "[text]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const T inf = std::numeric_limits<T>::infinity(), nan = std::numeric_limits<T>::quiet_NaN();
  const Q q = Q::from_wxyz(1, 0, T(0.5), -2);
  CHECK(format(q) == "[1, (0, 0.5, -2)]");
  CHECK(format(q, notation::sheet) == "[1, (0, 0.5, -2)]");
  CHECK(format(q, notation::hamilton) == "1 + 0i + 0.5j - 2k");
  CHECK(format(q, notation::array_wxyz) == "[1, 0, 0.5, -2]");
  CHECK(format(Q::identity()) == "[1, (0, 0, 0)]");
  CHECK(format(Q::from_wxyz(-1, -2, 3, -4), notation::hamilton) == "-1 - 2i + 3j - 4k");
  CHECK(format(Q::from_wxyz(-T(0), 0, -T(0), 0)) == "[-0, (0, -0, 0)]");
  CHECK(format(Q::from_wxyz(-T(0), 0, -T(0), 0), notation::hamilton) == "-0 + 0i - 0j + 0k");
  CHECK(format(Q::from_wxyz(nan, inf, -inf, -nan)) == "[nan, (inf, -inf, nan)]");
  CHECK(format(Q::from_wxyz(nan, inf, -inf, -nan), notation::hamilton) == "nan + infi - infj + nank");
  CHECK(format(Q::from_wxyz(-inf, -nan, 0, 1), notation::array_wxyz) == "[-inf, nan, 0, 1]");

  std::ostringstream os;
  os.precision(2);  // ignored: always the round-trip form
  os << Q::from_wxyz(T(0.1), T(-0.25), 3, T(1e-7));
  CHECK(os.str() == "[0.1, (-0.25, 3, 1e-07)]");

  for (text_backend b : backends) {
    INFO("backend " << backend_name(b));
    CHECK(detail::format_shortest(q, notation::hamilton, b) == "1 + 0i + 0.5j - 2k");
    // The shortest property: 0.1 is "0.1", not 0.10000000000000001.
    CHECK(shortest(T(0.1), b) == "0.1");
    CHECK(shortest(T(-0.3), b) == "-0.3");
    CHECK(shortest(T(100), b) == "100");
    CHECK(shortest(T(123456), b) == "123456");
    CHECK(shortest(T(1e5), b) == "1e+05");  // to_chars: scientific when strictly shorter
    CHECK(shortest(T(0.001), b) == "0.001");  // fixed on a tie
    CHECK(shortest(T(0.0001), b) == "1e-04");
    CHECK(shortest(T(1.5e-5), b) == "1.5e-05");
    CHECK(shortest(T(1e20), b) == "1e+20");
    CHECK(shortest(T(-2.5e30), b) == "-2.5e+30");
    CHECK(shortest(T(65504), b) == "65504");
    if (std::is_same<T, double>::value) {
      CHECK(shortest(T(1) / 3, b) == "0.3333333333333333");
      CHECK(shortest(std::numeric_limits<T>::max(), b) == "1.7976931348623157e+308");
      CHECK(shortest(std::numeric_limits<T>::min(), b) == "2.2250738585072014e-308");
      CHECK(shortest(std::numeric_limits<T>::denorm_min(), b) == "5e-324");
      CHECK(shortest(-std::numeric_limits<T>::denorm_min(), b) == "-5e-324");
      CHECK(shortest(T(1e100), b) == "1e+100");
      CHECK(shortest(T(0.1) + T(0.2), b) == "0.30000000000000004");
      // 2^60: fixed is shorter; padded with zeros (libstdc++'s plain to_chars would print 1152921504606846976).
      CHECK(shortest(std::ldexp(T(1), 60), b) == "1152921504606847000");
      CHECK(shortest(T(9007199254740993.0), b) == "9007199254740992");  // 2^53 + 1 rounds to 2^53
    } else {
      CHECK(shortest(T(1) / 3, b) == "0.33333334");
      CHECK(shortest(std::numeric_limits<T>::max(), b) == "3.4028235e+38");
      CHECK(shortest(std::numeric_limits<T>::min(), b) == "1.1754944e-38");
      CHECK(shortest(std::numeric_limits<T>::denorm_min(), b) == "1e-45");
      CHECK(shortest(T(16777216), b) == "16777216");
      CHECK(shortest(T(0.1) + T(0.2), b) == "0.3");
    }
  }
}

TEMPLATE_TEST_CASE("format with significant digits (for user interfaces)", "[text][long_double_reference]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const Q third = Q::from_wxyz(T(1) / 3, T(-2) / 3, T(0.5), T(1234.5678));
  CHECK(format(third, notation::sheet, 3) == "[0.333, (-0.667, 0.5, 1.23e+03)]");
  CHECK(format(third, notation::hamilton, 6) == "0.333333 - 0.666667i + 0.5j + 1234.57k");
  CHECK(format(third, notation::array_wxyz, 1) == "[0.3, -0.7, 0.5, 1e+03]");
  CHECK(format(third, notation::array_wxyz, 0) == "[0.3, -0.7, 0.5, 1e+03]");  // clamped to 1
  CHECK(format(Q::from_wxyz(-T(0), std::numeric_limits<T>::infinity(), std::numeric_limits<T>::quiet_NaN(), T(1e-7)),
               notation::sheet, 4) == "[-0, (inf, nan, 1e-07)]");
  // Beyond max_digits10 digits nothing changes: clamped, and then the value reads back exactly.
  const Q q = Q::from_wxyz(T(0.1), T(1) / 3, T(2) / 3, T(1e-30));
  CHECK(format(q, notation::sheet, 100) == format(q, notation::sheet, std::numeric_limits<T>::max_digits10));
  CHECK(try_parse_quaternion<T>(format(q, notation::sheet, 100)).value() == q);

  // Both back ends agree with each other (and with printf's %.*g).
  quatkit_test::rng r(41);
  T worst = 0;
  int mismatches = 0;
  for (int i = 0; i < 3000; ++i) {
    const T v = random_scalar<T>(r);
    for (int digits = 1; digits <= std::numeric_limits<T>::max_digits10; ++digits) {
      const std::string a = significant(v, digits, text_backend::standard);
      const std::string b = significant(v, digits, text_backend::fallback);
      char c[64];
      std::snprintf(c, sizeof c, "%.*g", digits, static_cast<double>(v));
      const std::string expected = std::isnan(v) ? "nan" : std::isinf(v) ? (v < 0 ? "-inf" : "inf") : c;
      if (a != b || a != expected) {
        if (++mismatches < 5) FAIL_CHECK(v << " digits " << digits << ": " << a << " / " << b << " / " << expected);
      }
      // Accuracy of the UI form: relative error ≤ ½·10^(1−digits), measured
      // in long double so that reading back adds no rounding of its own.
      if (std::isfinite(v) && v != 0) {
        const long double exact = std::strtold(a.c_str(), nullptr);
        const long double rel = std::fabs((exact - v) / static_cast<long double>(v)) / (0.5L * std::pow(10.0L, 1 - digits));
        worst = std::max(worst, static_cast<T>(rel));
        if (std::fabs(v) >= std::numeric_limits<T>::min() && !try_parse_quaternion<T>(a).has_value())
          CHECK(std::fabs(v) > std::numeric_limits<T>::max() / 10);  // only "2e+308" and the like are out of range
      }
    }
  }
  CHECK(mismatches == 0);
  CHECK(worst <= T(1) + quatkit_test::eps<T>(4));
  std::printf("accuracy text significant_digits_error_over_half_unit %s: %.3g\n", type_name<T>(), static_cast<double>(worst));
}

TEMPLATE_TEST_CASE("format → parse round-trips bit for bit in every notation", "[text]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng r(2024);
  long failures = 0, checked = 0;
  for (notation n : notations) {
    for (int i = 0; i < quatkit_test::property_cases; ++i) {
      const Q q = random_quaternion<T>(r);
      const std::string s = format(q, n);
      const auto back = try_parse_quaternion<T>(s);
      ++checked;
      // Finite q reads back bit for bit; the text of a non-finite one ("nan", "inf") is refused.
      if (is_finite(q) ? !back.has_value() || !same(*back, q) : back.has_value()) {
        if (++failures < 10) FAIL_CHECK("round trip failed for " << s);
      }
    }
  }
  CHECK(failures == 0);
  CHECK(checked == 3L * quatkit_test::property_cases);

  // Every power of two and its neighbours (lopsided rounding intervals), ±.
  for (int e = std::numeric_limits<T>::min_exponent - std::numeric_limits<T>::digits; e < std::numeric_limits<T>::max_exponent;
       ++e) {
    const T p = std::ldexp(T(1), e);
    const Q q = Q::from_wxyz(p, std::nextafter(p, T(0)), -std::nextafter(p, std::numeric_limits<T>::infinity()), -p);
    for (notation n : notations) {
      const auto back = try_parse_quaternion<T>(format(q, n));
      if (!back.has_value() || !same(*back, q)) FAIL_CHECK("round trip failed for " << format(q, n));
    }
  }
  std::printf("accuracy text round_trip_mismatches %s: %.3g\n", type_name<T>(), static_cast<double>(failures));
}

TEMPLATE_TEST_CASE("the fallback back end round-trips and agrees with std::to_chars / from_chars", "[text]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  quatkit_test::rng r(7);
  long format_mismatch = 0, parse_mismatch = 0, round_trip = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const Q q = random_quaternion<T>(r);
    const notation n = notations[i % 3];
    const std::string a = detail::format_shortest(q, n, text_backend::standard);
    const std::string b = detail::format_shortest(q, n, text_backend::fallback);
    if (a != b && ++format_mismatch < 10) FAIL_CHECK("format: " << a << " vs fallback " << b);
    const auto pa = detail::try_parse_quaternion_with<T>(b, text_backend::standard);
    const auto pb = detail::try_parse_quaternion_with<T>(b, text_backend::fallback);
    if (is_finite(q) ? !pb.has_value() || !same(*pb, q) : pb.has_value()) {
      if (++round_trip < 10) FAIL_CHECK("fallback round trip failed for " << b);
    }
    if (pa.has_value() != pb.has_value() || (pa.has_value() && !same(*pa, *pb))) {
      if (++parse_mismatch < 10) FAIL_CHECK("parse back ends differ on " << b);
    }
  }
  CHECK(format_mismatch == 0);
  CHECK(parse_mismatch == 0);
  CHECK(round_trip == 0);
  std::printf("compiled with QUATKIT_HAS_FLOAT_TO_CHARS=%d QUATKIT_HAS_FLOAT_FROM_CHARS=%d\n", QUATKIT_HAS_FLOAT_TO_CHARS,
              QUATKIT_HAS_FLOAT_FROM_CHARS);
}

TEMPLATE_TEST_CASE("the exact conversions of the fallback agree with the C library's strtod and printf", "[text]", float, double) {
  // detail/exact_decimal.hpp against glibc (correctly rounded both ways, ties
  // to even): every T drawn from the whole range, rounded to 1…max_digits10
  // digits (printf's "%.*e"), and read back (strtod) from those digits, 17, 40 and 200
  // digits of it or of a number between two T.
  using T = TestType;
  quatkit_test::rng r(2026);
  int failures = 0;
  for (int i = 0; i < 5 * quatkit_test::property_cases; ++i) {
    const T v = std::fabs(random_scalar<T>(r));
    if (!std::isfinite(v) || v == 0) continue;
    const int sig = 1 + i % std::numeric_limits<T>::max_digits10;
    char buf[1200];
    std::snprintf(buf, sizeof buf, "%.*e", sig - 1, static_cast<double>(v));
    decimal expected = decompose(buf);
    const detail::decimal_digits got = detail::exact_rounded_decimal(static_cast<double>(v), sig);
    if ((std::string(got.digits, static_cast<std::size_t>(got.count)) != expected.digits || got.exponent != expected.exponent) &&
        ++failures < 10)
      FAIL_CHECK(buf << " but exact_rounded_decimal gives " << std::string(got.digits, static_cast<std::size_t>(got.count)) << "e"
                     << got.exponent);
    for (int digits : {sig, 17, 40, 200}) {
      const double nudged = static_cast<double>(v) * (1.0 + 1e-12);  // not a T: digits past T's precision
      std::snprintf(buf, sizeof buf, "%.*e", digits - 1, i % 2 == 0 || !std::isfinite(nudged) ? static_cast<double>(v) : nudged);
      const decimal d = decompose(buf);
      T back = 0;
      const detail::number_status status = detail::exact_decimal_to_binary(
          d.digits.c_str(), static_cast<int>(d.digits.size()), d.exponent - static_cast<long>(d.digits.size()) + 1, back);
      const T want = c_strto<T>(buf);
      const bool in_range = want != 0 && std::isfinite(want);
      if ((in_range ? status != detail::number_status::ok || !same(back, want) : status != detail::number_status::out_of_range) &&
          ++failures < 10)
        FAIL_CHECK(buf << " reads as " << back << ", strtod " << want);
    }
  }
  CHECK(failures == 0);
}

TEMPLATE_TEST_CASE("shortest: a short decimal comes back as exactly that decimal", "[text]", float, double) {
  // A decimal of at most digits10 significant digits in the normal range is
  // recovered from the nearest T (that is what digits10 means), so the
  // shortest output must be that decimal — checked against the C library's
  // strtod/strtof, independently of the code under test.
  using T = TestType;
  quatkit_test::rng r(99);
  const int max_k = std::numeric_limits<T>::digits10;
  const int e_range = std::numeric_limits<T>::max_exponent10 - 2;
  int failures = 0;
  for (int i = 0; i < quatkit_test::property_cases; ++i) {
    const int k = 1 + static_cast<int>(r.next_u64() % static_cast<std::uint64_t>(max_k));
    std::string digits(1, static_cast<char>('1' + r.next_u64() % 9));
    for (int j = 1; j < k; ++j) digits += static_cast<char>('0' + r.next_u64() % 10);
    const long e = static_cast<long>(r.next_u64() % static_cast<std::uint64_t>(2 * e_range + 1)) - e_range;
    const std::string text = digits.substr(0, 1) + "." + digits.substr(1) + "e" + std::to_string(e);
    const T v = c_strto<T>(text.c_str());
    decimal expected;
    expected.digits = digits;
    expected.exponent = e;
    while (expected.digits.size() > 1 && expected.digits.back() == '0') expected.digits.pop_back();
    for (text_backend b : backends) {
      const std::string s = shortest(v, b);
      if (!(decompose(s) == expected) && ++failures < 10) FAIL_CHECK(text << " printed as " << s << " by " << backend_name(b));
    }
  }
  CHECK(failures == 0);
}

TEMPLATE_TEST_CASE("shortest: no decimal with fewer digits reads back", "[text]", float, double) {
  // Independent check with the C library: for the printed n digits, neither
  // the correctly rounded (n−1)-digit decimal nor its two neighbours reads
  // back to v (one of those would, if any (n−1)-digit decimal did).
  using T = TestType;
  quatkit_test::rng r(5);
  int failures = 0;
  for (int i = 0; i < 5000; ++i) {
    T v = std::fabs(random_scalar<T>(r));
    if (!std::isfinite(v) || v == 0) continue;
    const decimal d = decompose(shortest(v, text_backend::standard));
    const int n = static_cast<int>(d.digits.size());
    if (n == 1) continue;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*e", n - 2, static_cast<double>(v));
    const double lower = std::strtod(buf, nullptr);
    const double unit = std::pow(10.0, static_cast<double>(decompose(buf).exponent - (n - 2)));
    for (double c : {lower, lower + unit, lower - unit}) {
      char cb[64];
      std::snprintf(cb, sizeof cb, "%.*e", n - 2, c);  // re-round to n−1 digits (c is inexact in binary)
      if (same(c_strto<T>(cb), v) && ++failures < 10) FAIL_CHECK(shortest(v, text_backend::standard) << " but " << cb << " reads back");
    }
  }
  CHECK(failures == 0);
}

TEMPLATE_TEST_CASE("parse: correctly rounded, straight to T", "[text][long_double_reference]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const auto scalar = [](const char* s, text_backend b) {
    const auto q = detail::try_parse_quaternion_with<T>(std::string("[") + s + ", 0, 0, 0]", b);
    return q.has_value() ? q->w : std::numeric_limits<T>::quiet_NaN();
  };
  for (text_backend b : backends) {
    INFO("backend " << backend_name(b));
    CHECK(same(scalar("0.1", b), T(0.1)));
    CHECK(same(scalar("-0", b), -T(0)));
    CHECK(same(scalar("0e999999999999999999999", b), T(0)));
    CHECK(same(scalar("-0.000e-99999", b), -T(0)));
    CHECK(same(scalar("1e-3", b), T(1e-3)));
    CHECK(same(scalar("-.5", b), T(-0.5)));
    CHECK(same(scalar("+2.", b), T(2)));
    CHECK(same(scalar("2.E+1", b), T(20)));
    CHECK(same(scalar("000123.4500", b), T(123.45)));
    if (std::is_same<T, float>::value) {
      // Just above the midpoint between 1 and 1 + 2⁻²³: read through double it
      // would become the midpoint and tie to even (1); read directly it rounds up.
      CHECK(same(scalar("1.00000005960464477539062501", b), std::nextafter(T(1), T(2))));
      CHECK(same(scalar("1.000000059604644775390625", b), T(1)));  // the midpoint itself: ties to even
      CHECK(same(scalar("3.4028235e38", b), std::numeric_limits<T>::max()));
      CHECK(same(scalar("1e-45", b), std::numeric_limits<T>::denorm_min()));
      CHECK(same(scalar("7.1e-46", b), std::numeric_limits<T>::denorm_min()));
    } else {
      CHECK(same(scalar("1.7976931348623157e308", b), std::numeric_limits<T>::max()));
      CHECK(same(scalar("4.9e-324", b), std::numeric_limits<T>::denorm_min()));
      CHECK(same(scalar("2.4703282292062328e-324", b), std::numeric_limits<T>::denorm_min()));
      CHECK(same(scalar("2.2250738585072011e-308", b), std::nextafter(std::numeric_limits<T>::min(), T(0))));
    }
    // A thousand-digit number: beyond the kept digits only a sticky digit matters.
    const std::string long_one = "1." + std::string(1000, '0') + "1";
    CHECK(same(scalar(long_one.c_str(), b), T(1)));
    const std::string long_third = "0." + std::string(2000, '3');
    CHECK(same(scalar(long_third.c_str(), b), T(1) / 3));
    const std::string leading_zeros = "0." + std::string(5000, '0') + "1e5010";
    CHECK(same(scalar(leading_zeros.c_str(), b), T(1e9)));
  }

  // Exactly halfway between adjacent values (ties to even), and a hair above
  // or below — the hair far beyond the kept digits.  The midpoints are exact
  // in long double (double) and printed exactly by printf.
  const bool have_wide = std::numeric_limits<long double>::digits >= 64 || std::is_same<T, float>::value;
  if (!have_wide) return;
  quatkit_test::rng r(11);
  int failures = 0;
  for (int i = 0; i < 400; ++i) {
    T a = std::fabs(random_scalar<T>(r));
    if (!std::isfinite(a) || a == std::numeric_limits<T>::max()) continue;
    const T b_ = std::nextafter(a, std::numeric_limits<T>::infinity());
    const long double mid = (static_cast<long double>(a) + static_cast<long double>(b_)) / 2;
    std::vector<char> buf(1200);
    std::snprintf(buf.data(), buf.size(), "%.1100Le", mid);
    std::string exact(buf.data());
    const std::size_t e_pos = exact.find('e');
    std::string mantissa = exact.substr(0, e_pos), exponent = exact.substr(e_pos);
    while (mantissa.back() == '0') mantissa.pop_back();
    const T even = (to_bits(a) & 1) == 0 ? a : b_;
    std::string below = mantissa;  // subtract one unit in the last digit, then pad with 9s
    std::size_t k = below.size() - 1;
    while (below[k] == '0' || below[k] == '.') {
      if (below[k] == '0') below[k] = '9';
      --k;
    }
    --below[k];
    below += std::string(50, '9');
    for (text_backend bk : backends) {
      const T at = scalar((mantissa + exponent).c_str(), bk);
      const T above = scalar((mantissa + std::string(300, '0') + "1" + exponent).c_str(), bk);
      const T under = scalar((below + exponent).c_str(), bk);
      if (a == 0) {  // half of denorm_min and below round to zero: out of range, not 0
        CHECK(std::isnan(at));
        CHECK(std::isnan(under));
        CHECK(same(above, b_));
        continue;
      }
      if ((!same(at, even) || !same(above, b_) || !same(under, a)) && ++failures < 10)
        FAIL_CHECK(backend_name(bk) << " midpoint " << mantissa << exponent << ": " << at << " " << above << " " << under);
    }
  }
  CHECK(failures == 0);
  (void)Q::identity();
}

TEMPLATE_TEST_CASE("parse: every notation, whitespace, terms in any order", "[text]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  struct ok_case {
    const char* text;
    Q expected;
  };
  const ok_case cases[] = {
      {"[1, (0, 0.5, -2)]", Q::from_wxyz(1, 0, T(0.5), -2)},
      {"[1,(0,0.5,-2)]", Q::from_wxyz(1, 0, T(0.5), -2)},
      {" \t[ 1 ,\n( 0 , 0.5 , -2 ) ]\r\n ", Q::from_wxyz(1, 0, T(0.5), -2)},
      {"[1, 0, 0.5, -2]", Q::from_wxyz(1, 0, T(0.5), -2)},
      {"[ +1 , -0 , .5 , -2e0 ]", Q::from_wxyz(1, -T(0), T(0.5), -2)},
      {"1 + 0i + 0.5j - 2k", Q::from_wxyz(1, 0, T(0.5), -2)},
      {"1+0i+0.5j-2k", Q::from_wxyz(1, 0, T(0.5), -2)},
      {"-2k + 0.5j + 1", Q::from_wxyz(1, 0, T(0.5), -2)},
      {"-i + k", Q::from_wxyz(0, -1, 0, 1)},
      {"i", Q::from_wxyz(0, 1, 0, 0)},
      {"+j", Q::from_wxyz(0, 0, 1, 0)},
      {"- k", Q::from_wxyz(0, 0, 0, -1)},
      {"5", Q::from_wxyz(5, 0, 0, 0)},
      {"-5", Q::from_wxyz(-5, 0, 0, 0)},
      {"2 i - 3 k", Q::from_wxyz(0, 2, 0, -3)},
      {"1e-3 + 1E+3i", Q::from_wxyz(T(1e-3), T(1e3), 0, 0)},
      {"-0 - 0i - 0j - 0k", Q::from_wxyz(-T(0), -T(0), -T(0), -T(0))},
      {"2.i + .5j", Q::from_wxyz(0, 2, T(0.5), 0)},
  };
  for (text_backend b : backends) {
    for (const ok_case& c : cases) {
      INFO(c.text << " (" << backend_name(b) << ")");
      const auto q = detail::try_parse_quaternion_with<T>(c.text, b);
      REQUIRE(q.has_value());
      CHECK(same(*q, c.expected));
    }
  }
  CHECK(parse_quaternion<T>("[1, 2, 3, 4]") == Q::from_wxyz(1, 2, 3, 4));
  CHECK(parse_quaternion<T>("[1, 2, 3") == Q::identity());  // the documented fallback
}

TEMPLATE_TEST_CASE("parse: malformed text says what was expected, and where", "[text]", float, double) {
  using T = TestType;
  struct bad_case {
    const char* text;
    std::size_t position;
    const char* message_part;
  };
  const bad_case cases[] = {
      {"", 0, "expected a quaternion"},
      {"   ", 3, "expected a quaternion"},
      {"[1, (2, 3)]", 9, "expected ',' after the y component"},
      {"[1, (2, 3, 4)", 13, "expected ']' after the vector part"},
      {"[1, (2, 3, 4)]]", 14, "expected end of text"},
      {"[1,(2,3,4)] trailing", 12, "expected end of text"},
      {"[1 (2, 3, 4)]", 3, "expected ',' after the scalar part"},
      {"[1, 2, 3]", 8, "expected ',' after the y component"},
      {"[1, 2, 3, 4", 11, "expected ']' after the z component"},
      {"[1, 2, 3, 4, 5]", 11, "expected ']' after the z component"},
      {"[, 2, 3, 4]", 1, "expected a number for the scalar part"},
      {"[1, (2, 3, 4]", 12, "expected ')' after the z component"},
      {"[1, (2, , 4)]", 8, "expected a number for the y component"},
      {"[1, x, 3, 4]", 4, "expected a number or '('"},
      {"[- 1, 2, 3, 4]", 2, "expected a number for the scalar part"},
      {"[1, (2, 3, 1e999)]", 11, "number out of range"},
      {"[1, (2, 3, 4)", 13, "expected ']'"},
      {"[", 1, "expected a number"},
      {"1 + 2x", 5, "expected 'i', 'j', 'k', '+', '-' or end of text after a number"},
      {"1 + 2i + 3i", 9, "the i term appears twice"},
      {"k + 2k", 4, "the k term appears twice"},
      {"1 + 2", 4, "the real term appears twice"},
      {"j - j", 4, "the j term appears twice"},
      {"1e309", 0, "number out of range"},
      {"-1e309", 1, "number out of range"},  // in Hamilton form the sign is an operator
      {"1 + 1e-400i", 4, "number out of range"},
      {"--1", 1, "expected a number or 'i', 'j', 'k' after the sign"},
      {"1 + -2i", 4, "after '+'"},
      {"1 - -2i", 4, "after '-'"},
      {"1 +", 3, "after '+'"},
      {"1 2", 2, "expected 'i', 'j', 'k', '+', '-' or end of text after a number"},
      {"2ii", 2, "expected '+', '-' or end of text after a term"},
      {"i2", 1, "expected '+', '-' or end of text after a term"},
      {".", 0, "expected a digit"},
      {"1 + .i", 4, "expected a digit"},
      {"1e", 2, "expected digits in the exponent"},
      {"1e+", 3, "expected digits in the exponent"},
      {"1.5e-x", 5, "expected digits in the exponent"},
      {"x", 0, "expected a number or 'i', 'j', 'k'"},
      {"0x10", 1, "after a number"},
      {"1,5", 1, "after a number"},
      // inf, infinity and nan: refused at the number, naming the component (any case, signed, nan(...)).
      {"nanq", 0, "the scalar part (w) is not a finite number"},
      {"inf - infi + 0j + infk", 0, "the scalar part (w) is not a finite number"},
      {"1 - infi", 4, "the x component is not a finite number (inf and nan are refused)"},
      {"-inf", 1, "the scalar part (w) is not a finite number"},  // in Hamilton form the sign is an operator
      {"infinityj", 0, "the y component is not a finite number"},
      {"1 + NaNj", 4, "the y component is not a finite number"},
      {"2 - Infinityk", 4, "the z component is not a finite number"},
      {"nan(0x7ff)", 0, "the scalar part (w) is not a finite number"},
      {"[inf, (-inf, INF, -Infinity)]", 1, "the scalar part (w) is not a finite number"},
      {"[1, (-inf, 2, 3)]", 5, "the x component is not a finite number"},
      {"[1, (2, +INF, 3)]", 8, "the y component is not a finite number"},
      {"[1, 2, 3, -nan]", 10, "the z component is not a finite number"},
      {"[nan(1), 0, 0, 0]", 1, "the scalar part (w) is not a finite number"},
      {"[1, Infinity, 0, 0]", 4, "the x component is not a finite number"},
      {"in", 1, "expected '+', '-' or end of text after a term"},  // the unit i, then 'n'
      {"(1, 2, 3, 4)", 0, "expected a number or 'i', 'j', 'k'"},
  };
  for (text_backend b : backends) {
    for (const bad_case& c : cases) {
      INFO('"' << c.text << "\" (" << backend_name(b) << ")");
      const auto q = detail::try_parse_quaternion_with<T>(c.text, b);
      REQUIRE_FALSE(q.has_value());
      CHECK(q.error().code == errc::parse_error);
      CHECK(q.error().position == c.position);
      const std::string message = q.error().message;
      CHECK(message.rfind("parse_quaternion: ", 0) == 0);
      CHECK(message.find(c.message_part) != std::string::npos);
    }
  }
  if (std::is_same<T, float>::value) {  // ranges are the type's own
    CHECK_FALSE(try_parse_quaternion<T>("1e39").has_value());
    CHECK_FALSE(try_parse_quaternion<T>("3.4028236e38").has_value());
    CHECK_FALSE(try_parse_quaternion<T>("7e-46").has_value());
    CHECK(try_parse_quaternion<double>("1e39").has_value());
  } else {
    CHECK_FALSE(try_parse_quaternion<T>("1.7976931348623159e308").has_value());
    CHECK_FALSE(try_parse_quaternion<T>("2.4703282292062327e-324").has_value());
    CHECK_FALSE(try_parse_quaternion<T>("1e-400").has_value());
  }
}

TEMPLATE_TEST_CASE("parse reads nothing past the string_view", "[text]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  // Views into larger buffers whose next bytes would change the meaning.
  const std::string buffer = "[1, (2, 3, 4)]]1.5e3 + 2i9";
  const std::string_view whole(buffer);
  CHECK(try_parse_quaternion<T>(whole.substr(0, 14)).value() == Q::from_wxyz(1, 2, 3, 4));
  const auto cut = try_parse_quaternion<T>(whole.substr(0, 13));
  REQUIRE_FALSE(cut.has_value());
  CHECK(cut.error().position == 13);
  CHECK(try_parse_quaternion<T>(whole.substr(15, 3)).value() == Q::from_wxyz(T(1.5), 0, 0, 0));   // "1.5", not 1.5e3
  CHECK(try_parse_quaternion<T>(whole.substr(15, 5)).value() == Q::from_wxyz(1500, 0, 0, 0));     // "1.5e3"
  CHECK(try_parse_quaternion<T>(whole.substr(15, 10)).value() == Q::from_wxyz(1500, 2, 0, 0));    // "1.5e3 + 2i"
  const auto e_cut = try_parse_quaternion<T>(whole.substr(15, 4));                                 // "1.5e"
  REQUIRE_FALSE(e_cut.has_value());
  CHECK(e_cut.error().position == 4);
  const std::string words = "infinity nan";
  CHECK_FALSE(try_parse_quaternion<T>(std::string_view(words).substr(0, 3)).has_value());      // "inf": refused
  CHECK_FALSE(try_parse_quaternion<T>(std::string_view(words).substr(0, 2)).has_value());      // "in"
  CHECK_FALSE(try_parse_quaternion<T>(std::string_view(words).substr(9, 2)).has_value());      // "na"
  CHECK_FALSE(try_parse_quaternion<T>(std::string_view()).has_value());                        // null data, size 0

  // Exact-size heap copies (no terminator): under AddressSanitizer any
  // over-read is a crash.
  for (const char* s : {"[1, (2, 3, 4)", "1 + 2i + 3", "1.", "1e", "inf", "infinit", "-", "[", "nan", "0.000"}) {
    const std::size_t n = std::strlen(s);
    std::unique_ptr<char[]> exact(new char[n]);
    std::memcpy(exact.get(), s, n);
    for (std::size_t len = 0; len <= n; ++len) {
      const auto q = try_parse_quaternion<T>(std::string_view(exact.get(), len));
      if (!q.has_value()) CHECK(q.error().position <= len);
    }
  }
}

TEMPLATE_TEST_CASE("parse and format ignore the C and C++ global locales", "[text]", float, double) {
  using T = TestType;
  using Q = quaternion<T>;
  const Q q = Q::from_wxyz(T(0.5), T(-1234.25), T(1e-7), T(1234567));
  const std::string expected = format(q);
  const std::string expected_ui = format(q, notation::hamilton, 6);
  REQUIRE(expected == "[0.5, (-1234.25, 1e-07, 1234567)]");
  const auto check_all = [&] {
    for (text_backend b : backends) {
      INFO("backend " << backend_name(b));
      CHECK(detail::format_shortest(q, notation::sheet, b) == expected);
      CHECK(detail::format_significant(q, notation::hamilton, 6, b) == expected_ui);
      const auto back = detail::try_parse_quaternion_with<T>(expected, b);
      REQUIRE(back.has_value());
      CHECK(same(*back, q));
      CHECK(detail::try_parse_quaternion_with<T>("0.5 + 1e3i", b).value() == Q::from_wxyz(T(0.5), 1000, 0, 0));
    }
    std::ostringstream os;  // constructed under the global locale
    os << q;
    CHECK(os.str() == expected);
  };

  // The C++ global locale with a German-style numpunct (',' decimal point,
  // '.' thousands separator every 3 digits): default-constructed streams use it.
  struct german_numpunct : std::numpunct<char> {
    char do_decimal_point() const override { return ','; }
    char do_thousands_sep() const override { return '.'; }
    std::string do_grouping() const override { return "\3"; }
  };
  const std::locale saved = std::locale::global(std::locale(std::locale::classic(), new german_numpunct));
  {
    std::ostringstream probe;
    probe << 1234.5;
    CHECK(probe.str() == "1.234,5");  // the test would be vacuous otherwise
    check_all();
  }
  std::locale::global(saved);

  // The C locale: setlocale(LC_ALL, "de_DE") if such a locale is installed.
  const std::string saved_c = std::setlocale(LC_ALL, nullptr);
  bool found = false;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "de_DE@euro", "fr_FR.UTF-8", "fr_FR.utf8", "fr_FR",
                           "German_Germany.1252"}) {
    if (std::setlocale(LC_ALL, name) != nullptr && std::localeconv()->decimal_point[0] == ',') {
      found = true;
      char probe[32];
      std::snprintf(probe, sizeof probe, "%.1f", 0.5);
      CHECK(std::string(probe) == "0,5");
      check_all();
      break;
    }
  }
  std::setlocale(LC_ALL, saved_c.c_str());
  if (!found) std::printf("note: text locale test: no de_DE/fr_FR C locale installed, setlocale part skipped\n");
}

TEMPLATE_TEST_CASE("fuzz: random strings from the grammar's characters never crash", "[text]", float, double) {
  // Only checks safety and consistency: no crash, an error inside the text,
  // and any success formats and re-parses to the same quaternion.
  using T = TestType;
  quatkit_test::rng r(31337);
  static const char* const pieces[] = {"0", "1", "2", "9", ".", "e", "E", "+", "-", "i", "j", "k", "[", "]", "(", ")",
                                       ",", " ", "\t", "inf", "nan", "n", "a", "f", "x", "1e308", "1e-320", "3.5",
                                       "-.5", "7e-46", "00", "1 + ", "[1, (", "2, 3, 4)]", " - 2k", "infinity"};
  constexpr std::size_t piece_count = sizeof(pieces) / sizeof(pieces[0]);
  long successes = 0, failures = 0;
  for (int iteration = 0; iteration < 100000; ++iteration) {
    std::string s;
    const int length = static_cast<int>(r.next_u64() % 12);
    for (int j = 0; j < length; ++j) s += pieces[r.next_u64() % piece_count];
    if (r.next_u64() % 4 == 0) {  // sometimes raw bytes
      for (char& c : s)
        if (r.next_u64() % 8 == 0) c = static_cast<char>(r.next_u64() & 0xFF);
    }
    std::unique_ptr<char[]> exact(new char[s.size() + 1]);
    if (!s.empty()) std::memcpy(exact.get(), s.data(), s.size());
    const std::string_view view(exact.get(), s.size());  // not terminated
    const auto q = try_parse_quaternion<T>(view);
    if (!q.has_value()) {
      if (q.error().code != errc::parse_error || q.error().position > s.size() ||
          std::string(q.error().message).rfind("parse_quaternion: ", 0) != 0) {
        if (++failures < 10) FAIL_CHECK("bad error for \"" << s << "\"");
      }
      continue;
    }
    ++successes;
    for (notation n : notations) {
      const auto again = try_parse_quaternion<T>(format(*q, n));
      if (!again.has_value() || !same(*again, *q)) {
        if (++failures < 10) FAIL_CHECK("\"" << s << "\" → " << format(*q, n) << " does not re-parse");
      }
    }
  }
  CHECK(failures == 0);
  CHECK(successes > 1000);  // the fuzzer reaches the success path too
  std::printf("note: text fuzz %s: %ld of 100000 random strings parsed\n", type_name<T>(), successes);
}

TEMPLATE_TEST_CASE("format with few digits always parses, even next to the largest finite value", "[text][edge]", float,
                   double) {
  // Found by tests/fuzz/fuzz_text_parse: the largest double at 2 digits is
  // "1.8e+308", which overflows and no parser reads.  format(q, n, digits)
  // takes more digits there (printf's %.*g, i.e. write_significant, does not).
  using T = TestType;
  using Q = quaternion<T>;
  const T big = std::numeric_limits<T>::max();
  const Q q = Q::from_wxyz(big, -big, std::nextafter(big, T(0)), T(0.5));
  for (notation n : {notation::sheet, notation::hamilton, notation::array_wxyz}) {
    for (int digits = 0; digits <= std::numeric_limits<T>::max_digits10; ++digits) {
      const std::string s = format(q, n, digits);
      CAPTURE(s);
      const auto back = try_parse_quaternion<T>(s);
      REQUIRE(back.has_value());
      CHECK(std::fabs(back->w - big) <= big * std::pow(T(10), T(1 - std::max(digits, 1))));
    }
  }
}
