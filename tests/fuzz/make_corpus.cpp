// Writes the seed corpus of the fuzz targets: tests/fuzz/corpus/<target>/<seed>,
// from the library's own output (format(), to_mat3(), random_rotation(), ...)
// in fuzz_reader's encoding.  Deterministic; rerun after changing a target's
// input layout:  build/fuzz/tests/fuzz/make_corpus tests/fuzz/corpus
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "fuzz_bytes.hpp"

namespace {

namespace fs = std::filesystem;
using Q = quatkit::quaternion<double>;
using V = quatkit::vec3<double>;

fs::path root;
std::mt19937_64 rng(20261216);

double uniform() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
Q rotation() { return quatkit::random_rotation<double>(uniform); }
double angle() { return (2 * uniform() - 1) * 4; }
V vector() { return {angle(), angle(), angle()}; }

void write(const std::string& target, const std::string& name, const std::string& bytes) {
  fs::create_directories(root / target);
  std::ofstream(root / target / name, std::ios::binary) << bytes;
}
void write(const std::string& target, const std::string& name, const fuzz::fuzz_writer& w) {
  write(target, name, std::string(w.bytes().begin(), w.bytes().end()));
}

const double inf = std::numeric_limits<double>::infinity();
const double nan = std::numeric_limits<double>::quiet_NaN();
const double tiny = std::numeric_limits<double>::denorm_min();
const double huge = std::numeric_limits<double>::max();

// Named edge-case quaternions, shared by several targets.
const std::pair<const char*, Q> named[] = {
    {"identity", Q::identity()},
    {"half_turn_x", Q::from_wxyz(0, 1, 0, 0)},
    {"minus_identity", Q::from_wxyz(-1, 0, 0, 0)},
    {"non_unit", Q::from_wxyz(3, -4, 0.5, 12)},
    {"zero", Q::from_wxyz(0, 0, 0, 0)},
    {"negative_zeros", Q::from_wxyz(-0.0, -0.0, 0, -0.0)},
    {"subnormal", Q::from_wxyz(tiny, -tiny, 1e-310, 0)},
    {"huge", Q::from_wxyz(huge, -huge, 1e300, 1)},
    {"infinite", Q::from_wxyz(inf, 0, -inf, 1)},
    {"nan", Q::from_wxyz(nan, 0, 0, 1)},
};

void text_seeds() {
  const char* names[] = {"sheet", "hamilton", "array"};
  const quatkit::notation notations[] = {quatkit::notation::sheet, quatkit::notation::hamilton, quatkit::notation::array_wxyz};
  for (const auto& [name, q] : named)
    for (int n = 0; n < 3; ++n) write("text_parse", std::string(name) + "_" + names[n], quatkit::format(q, notations[n]));
  write("text_parse", "random_rotation_6_digits", quatkit::format(rotation(), quatkit::notation::sheet, 6));
  write("text_parse", "float_rotation", quatkit::format(quatkit::quaternion<float>::from_wxyz(0.5f, -0.5f, 0.5f, 0.1f)));
  // Malformed text, one error each (the parser's messages name them).
  const std::pair<const char*, const char*> bad[] = {
      {"bad_unclosed", "[1, (0, 0, 0)"}, {"bad_overflow", "[1e309, 0, 0, 0]"}, {"bad_underflow", "1e-400 + i"},
      {"bad_twice", "1 + i + i"}, {"bad_sign_sign", "1 + -2i"}, {"bad_long_digits", "0.000000000000000000000000000001234567890123456789e+30j"},
      {"bad_empty", ""}, {"bad_spaces", "   "}, {"bad_unicode", "[1, (0, 0, \xe2\x88\x92" "1)]"}};
  for (const auto& [name, text] : bad) write("text_parse", name, text);

  for (const auto& [name, q] : named) {
    fuzz::fuzz_writer w;
    w.quat(q);
    w.quat(q);  // the float half reads the same values
    write("text_format", name, w);
  }
}

void matrix_seeds() {
  const auto put = [](fuzz::fuzz_writer& w, const quatkit::mat3<double>& m) {
    for (double e : m.m) w.real(e);
  };
  const std::pair<const char*, quatkit::mat3<double>> mats[] = {
      {"identity", quatkit::to_mat3(Q::identity())},
      {"half_turn_x", quatkit::to_mat3(Q::from_wxyz(0, 1, 0, 0))},
      {"half_turn_diagonal", quatkit::to_mat3(quatkit::normalized(Q::from_wxyz(0, 1, 1, 1)))},
      {"random_rotation", quatkit::to_mat3(rotation())},
      {"scaled_by_2", quatkit::to_mat3(quatkit::quaternion<double>::from_wxyz(1.4142135623730951, 0, 0, 0))},
      {"sheared", quatkit::to_mat3_normalized(Q::from_wxyz(1, 2, 3, 4))},
      {"zero", quatkit::mat3<double>{}},
  };
  for (const auto& [name, m] : mats) {
    fuzz::fuzz_writer w;
    put(w, m);
    put(w, m);
    write("from_matrix", name, w);
  }
  quatkit::mat3<double> reflection = quatkit::to_mat3(rotation());
  for (int k = 0; k < 3; ++k) reflection.m[k] = -reflection.m[k];
  fuzz::fuzz_writer w;
  put(w, reflection);
  put(w, reflection);
  write("from_matrix", "reflection", w);
}

void euler_seeds() {
  for (int c = 0; c < 24; c += 5) {
    const auto conv = quatkit::all_euler_conventions[c];
    const std::string name = quatkit::to_string(conv);
    fuzz::fuzz_writer w;
    w.byte(static_cast<std::uint8_t>(c));
    for (int half = 0; half < 2; ++half) {
      w.real(angle()), w.real(angle()), w.real(angle());
      w.scaled_quat(rotation(), half == 0 ? -1000 : 100);  // tiny in double, huge in float
    }
    write("euler", name + "_random", w);
    // At gimbal lock: the middle angle at its singular value.
    const double middle = quatkit::is_proper_euler(conv.axes) ? 0.0 : 1.5707963267948966;
    fuzz::fuzz_writer g;
    g.byte(static_cast<std::uint8_t>(c));
    for (int half = 0; half < 2; ++half) {
      g.real(0.3), g.real(middle), g.real(-1.2);
      g.scaled_quat(quatkit::from_euler(std::array<double, 3>{0.3, middle, -1.2}, conv));
    }
    write("euler", name + "_gimbal_lock", g);
  }
}

void exp_log_seeds() {
  const std::pair<const char*, std::pair<Q, Q>> pairs[] = {
      {"random", {rotation(), rotation()}},
      {"antipodal", {Q::identity(), Q::from_wxyz(-1, 0, 0, 0)}},
      {"equal", {Q::from_wxyz(0, 0, 1, 0), Q::from_wxyz(0, 0, 1, 0)}},
      {"non_unit", {Q::from_wxyz(3, -4, 0.5, 12), Q::from_wxyz(1e-300, 0, 1e-300, 0)}},
      {"zero", {Q::from_wxyz(0, 0, 0, 0), rotation()}},
      {"negative_real", {Q::from_wxyz(-2, 0, 0, 0), Q::from_wxyz(-2, 1e-20, 0, 0)}},
  };
  for (const auto& [name, ab] : pairs) {
    fuzz::fuzz_writer w;
    for (int half = 0; half < 2; ++half) {
      w.scaled_quat(ab.first), w.scaled_quat(ab.second, half == 0 ? 1020 : -140);
      w.real(uniform());
      w.vec(vector());
      w.byte(static_cast<std::uint8_t>(half));
    }
    write("exp_log", name, w);
  }
}

void batch_seeds() {
  for (std::size_t n : {1u, 3u, 8u}) {
    fuzz::fuzz_writer w;
    for (int half = 0; half < 2; ++half) {
      w.byte(static_cast<std::uint8_t>(n)), w.byte(static_cast<std::uint8_t>(n % 4));
      w.byte(static_cast<std::uint8_t>(half == 0 ? 0 : 3));  // wxyz out of place; xyzw in place
      for (std::size_t i = 0; i < n; ++i) {
        const Q a = rotation(), b = rotation();
        const double ca[4] = {a.w, a.x, a.y, a.z}, cb[4] = {b.w, b.x, b.y, b.z};
        for (int k = 0; k < 4; ++k) w.real(ca[k]), w.real(cb[k]);
      }
      for (std::size_t i = 0; i < n; ++i) w.vec(vector());
      for (std::size_t i = 0; i < n; ++i) w.real(uniform());
      w.real(uniform());
      w.quat(rotation());
    }
    write("batch", "random_" + std::to_string(n), w);
  }
}

void mean_align_seeds() {
  for (std::size_t n : {1u, 2u, 5u}) {
    for (int weighted = 0; weighted < 2; ++weighted) {
      fuzz::fuzz_writer w;
      const Q r = rotation();
      for (int half = 0; half < 2; ++half) {
        w.byte(static_cast<std::uint8_t>(n)), w.byte(static_cast<std::uint8_t>(weighted));
        for (std::size_t i = 0; i < n; ++i) {
          w.scaled_quat(rotation(), static_cast<int>(i % 3) * 60 - 60);  // 2^-60, 1, 2^60
          const V f = vector();
          w.vec(f);
          w.vec(quatkit::rotate(r, f));  // a consistent set: align must find r
          w.real(uniform());
        }
        w.quat(r);
        w.byte(0);
      }
      write("mean_align", "random_" + std::to_string(n) + (weighted ? "_weighted" : ""), w);
    }
  }
}

// fuzz_magnitudes: a quaternion, then a 2-byte exponent k (little endian),
// for double and again for float.  Named quaternions at the edges of the
// range: 1e-300, subnormal, 1e-20 / 1e-40 (float), next to the largest value.
void magnitude_seeds() {
  const std::pair<const char*, std::pair<Q, int>> seeds[] = {
      {"third_turn_tiny", {Q::from_wxyz(1, 1, 1, 1), -997}},       // 1e-300
      {"third_turn_subnormal", {Q::from_wxyz(1, 1, 1, 1), -1070}},
      {"third_turn_huge", {Q::from_wxyz(1.9, 1.9, 1.9, 1.9), 1023}},
      {"half_turn_tiny", {Q::from_wxyz(0, 1, -1.5, 0.5), -1060}},
      {"mixed", {Q::from_wxyz(1, 0x1p-40, -0x1p-45, 0x1p-50), -1000}},
      {"float_1e-20", {Q::from_wxyz(0.9, -0.3, 0.2, 0.1), -66}},
      {"float_1e-40", {Q::from_wxyz(0.9, -0.3, 0.2, 0.1), -133}},
      {"float_huge", {Q::from_wxyz(1.9, -1.9, 1.9, 1.9), 127}},
  };
  for (const auto& [name, qk] : seeds) {
    fuzz::fuzz_writer w;
    for (int half = 0; half < 2; ++half) w.scaled_quat(qk.first, qk.second);
    write("magnitudes", name, w);
  }
}

}  // namespace

void motion_seeds() {
  for (std::size_t n : {2u, 4u, 8u}) {
    fuzz::fuzz_writer w;
    for (int half = 0; half < 2; ++half) {
      w.byte(static_cast<std::uint8_t>(n));
      double t = 0;
      for (std::size_t i = 0; i < n; ++i) {
        w.real(t), w.quat(rotation());
        t += 0.25 + uniform();
      }
      w.byte(3);  // sorted, unit
      for (int k = 0; k < 4; ++k) w.real(t * uniform());
      w.byte(static_cast<std::uint8_t>(half));  // clamp, then extrapolate
      w.byte(static_cast<std::uint8_t>(n % 3));  // glTF mode
      if (n % 3 == 2)
        for (std::size_t i = 0; i < 8 * n; ++i) w.real(uniform() - 0.5);
      w.quat(rotation()), w.quat(rotation()), w.real(uniform());
      w.vec(vector()), w.vec(vector()), w.real(uniform());
    }
    write("motion", "track_" + std::to_string(n), w);
  }
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_corpus <corpus directory>\n");
    return 2;
  }
  root = argv[1];
  text_seeds();
  matrix_seeds();
  euler_seeds();
  exp_log_seeds();
  batch_seeds();
  mean_align_seeds();
  magnitude_seeds();
  motion_seeds();
  return 0;
}
