// Fuzz target: format → parse on arbitrary bit patterns, float and double.
// Invariant (text.hpp's promise): for every finite quaternion, in every
// notation, try_parse_quaternion(format(q)) == q bit for bit (−0, subnormals,
// the largest values included); the text of a q with a NaN or infinite
// component ("nan", "inf") is refused, as a parse_error.
#include <string>

#include "fuzz_bytes.hpp"

namespace {

using quatkit::notation;

template <class T> void check(const quatkit::quaternion<T>& q) {
  for (notation n : {notation::sheet, notation::hamilton, notation::array_wxyz}) {
    const std::string s = quatkit::format(q, n);
    const auto back = quatkit::try_parse_quaternion<T>(s);
    if (!quatkit::is_finite(q)) {
      FUZZ_CHECK(!back.has_value() && back.error().code == quatkit::errc::parse_error);
    } else {
      if (!back) std::fprintf(stderr, "format gave unparsable text: %s\n", s.c_str());
      FUZZ_CHECK(back.has_value());
      FUZZ_CHECK(fuzz::same_value(*back, q));
    }
    // Both number back ends format identically.
    FUZZ_CHECK(quatkit::detail::format_shortest(q, n, quatkit::detail::text_backend::fallback) == s);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::fuzz_reader in(data, size);
  check(in.quat<double>());
  check(in.quat<float>());
  return 0;
}
