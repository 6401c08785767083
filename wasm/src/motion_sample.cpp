// Raw exports: sampling keyframe tracks by piecewise slerp
// (quatkit/keyframe_track.hpp, through keyframes_at's block slerp), float and
// double, keys and results in `order` (0 = w x y z, 1 = x y z w), at the
// times `at` or on the uniform grid start + k·step (grid = 1: resampling).
// Built for speed (-O3): a 1,000,000-sample call is a batch kernel; one
// instantiation per scalar type keeps the code small.  Enums as in
// motion.cpp: outside 0 clamp / 1 extrapolate; path 0 shortest / 1 longest / 2 as given.
#include <emscripten/emscripten.h>

#include <cmath>
#include <cstddef>

#include <quatkit/keyframe_track.hpp>

#include "motion_inputs.hpp"
#include "scratch.hpp"

using namespace quatkit_wasm;
using namespace quatkit_wasm::motion;

namespace {

/// The sample times: at[j], or start + j·step on a grid (computed, not accumulated).
template <class T> struct sample_times {
  const T* at;
  T start, step;
  bool grid;
  T operator()(std::size_t j) const noexcept { return grid ? start + static_cast<T>(j) * step : at[j]; }
};

template <class T>
int track_slerp(const T* times, const T* keys, std::size_t n, int order, const T* at, std::size_t m, T start, T step, int grid,
                T* out, int outside, int path) {
  const track_input<T> in(times, keys, n, order);
  if (!in.track) return fail(in.track.error());
  if (grid == 0) {
    if (const int s = check_times(at, m, "keyframes_at: a time in `at` is NaN or infinite")) return s;
  } else {  // the checks of try_resample_keyframes
    if (!std::isfinite(start)) return fail({qk::errc::non_finite, "resample_keyframes: `start` is NaN or infinite", 0});
    if (!std::isfinite(step)) return fail({qk::errc::non_finite, "resample_keyframes: `step` is NaN or infinite", 0});
    if (m > 0 && !std::isfinite(start + static_cast<T>(m - 1) * step))
      return fail({qk::errc::non_finite, "resample_keyframes: the last time start + (m - 1) * step overflows", 0});
  }
  // keyframes_at's own loop, storing each result in `order` straight into the heap array
  qk::detail::keyframes_blocked(*in.track, sample_times<T>{at, start, step, grid != 0}, m,
                                [out, order](std::size_t j, const qk::quaternion<T>& q) noexcept { save(q, out + 4 * j, order); },
                                outside_of(outside), arc_of(path));
  return 0;
}

}  // namespace

#define QUATKIT_TRACK_SLERP_OPS(T, suffix)                                                                                     \
  EMSCRIPTEN_KEEPALIVE int qk_track_slerp_##suffix(const T* times, const T* keys, std::size_t n, int order, const T* at,        \
                                                   std::size_t m, T start, T step, int grid, T* out, int outside, int path) {  \
    return track_slerp(times, keys, n, order, at, m, start, step, grid, out, outside, path);                                   \
  }

extern "C" {
QUATKIT_TRACK_SLERP_OPS(float, f32)
QUATKIT_TRACK_SLERP_OPS(double, f64)
}
