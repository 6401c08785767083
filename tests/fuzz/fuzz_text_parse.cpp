// Fuzz target: try_parse_quaternion on arbitrary bytes, float and double.
// Invariants: an error is a parse_error whose message names the function and
// whose position lies within the text; a success re-formats (every notation,
// shortest form) to text that parses back to the same value bit for bit; the
// standard and fallback number back ends agree exactly.
#include <string>
#include <string_view>

#include "fuzz_bytes.hpp"

namespace {

using quatkit::notation;

template <class T> void check(std::string_view text) {
  const quatkit::result<quatkit::quaternion<T>> r = quatkit::try_parse_quaternion<T>(text);
  const auto fallback = quatkit::detail::try_parse_quaternion_with<T>(text, quatkit::detail::text_backend::fallback);
  FUZZ_CHECK(r.has_value() == fallback.has_value());
  if (!r) {
    FUZZ_CHECK(r.error().code == quatkit::errc::parse_error);
    FUZZ_CHECK(std::string_view(r.error().message).substr(0, 17) == "parse_quaternion:");
    FUZZ_CHECK(r.error().position <= text.size());
    FUZZ_CHECK(fallback.error().position == r.error().position);
    FUZZ_CHECK(quatkit::parse_quaternion<T>(text) == quatkit::quaternion<T>::identity());  // the documented fallback
    return;
  }
  FUZZ_CHECK(fuzz::same_value(*r, *fallback));
  for (notation n : {notation::sheet, notation::hamilton, notation::array_wxyz}) {
    const std::string s = quatkit::format(*r, n);
    const auto back = quatkit::try_parse_quaternion<T>(s);
    FUZZ_CHECK(back.has_value());
    FUZZ_CHECK(fuzz::same_value(*back, *r));
    // The UI form (few digits) is not exact, but it is always valid text.
    FUZZ_CHECK(quatkit::try_parse_quaternion<T>(quatkit::format(*r, n, 1 + static_cast<int>(text.size() % 17))).has_value());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A copy of exactly `size` bytes: the parser must not read past the end (no NUL is needed).
  const std::string text(reinterpret_cast<const char*>(data), size);
  check<double>(text);
  check<float>(text);
  return 0;
}
