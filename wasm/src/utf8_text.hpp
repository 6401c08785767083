// Text across the boundary (surface.cpp, rigid_text.cpp): JS hands in
// (pointer, byte length) of UTF-8 it wrote into the heap; positions the core
// reports in bytes go back in UTF-16 code units, as JS strings count them.
#pragma once

#include <cstddef>
#include <string_view>

namespace quatkit_wasm {

/// The `bytes` bytes of text at `text` (not NUL-terminated).
inline std::string_view view(const char* text, std::size_t bytes) noexcept { return {text, bytes}; }

/// The UTF-16 length of the first `bytes` bytes of UTF-8 text.  A 4-byte
/// sequence is a surrogate pair, every other sequence one unit.
inline std::size_t utf16_units(std::string_view utf8, std::size_t bytes) noexcept {
  std::size_t units = 0;
  for (std::size_t i = 0; i < bytes && i < utf8.size(); ++i) {
    const auto c = static_cast<unsigned char>(utf8[i]);
    if ((c & 0xC0) != 0x80) units += c >= 0xF0 ? 2 : 1;
  }
  return units;
}

}  // namespace quatkit_wasm
