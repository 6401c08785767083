// The scratch area shared with JavaScript: single operations pass their
// operands and results through it, so a call costs one raw wasm call and a
// few typed-array stores instead of an embind marshalling round trip.
//
// Layout (doubles): [0, 32) inputs, [32, 64) outputs.  Each export returns a
// status: 0 for success, otherwise 1 + the quatkit::errc value; the message of
// the last failure is `qk_error_message()`.
#pragma once

#include <quatkit/result.hpp>

namespace quatkit_wasm {

inline constexpr int scratch_inputs = 32;
inline constexpr int scratch_size = 64;
alignas(16) inline double scratch[scratch_size];
inline const double* const in = scratch;
inline double* const out = scratch + scratch_inputs;
inline const char* last_error_message = "";

/// 0, or 1 + errc after recording the message.
inline int fail(const quatkit::error& e) noexcept {
  last_error_message = e.message;
  return 1 + static_cast<int>(e.code);
}

}  // namespace quatkit_wasm
