// Screw motion (screw.hpp).  Specification: exponential coordinates, screw
// parameters and ScLERP agree with mpmath's expm/logm of the 4×4 matrices
// (tests/core/reference/rigid_reference.txt, made by
// make_rigid_reference.py) to ~1e-12 in double; ScLERP has the right
// endpoints, constant screw velocity, and reduces to slerp for pure
// rotations and to lerp for pure translations; screw parameters round-trip.
#include <quatkit/screw.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <quatkit/slerp.hpp>
#include <quatkit/to_matrix.hpp>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

namespace {

struct reference_line {
  std::string kind;
  std::vector<std::vector<double>> groups;  // the '|'-separated groups of numbers
};

std::vector<reference_line> read_reference() {
  std::ifstream in(QUATKIT_RIGID_REFERENCE);
  REQUIRE(in.good());
  std::vector<reference_line> lines;
  std::string text;
  while (std::getline(in, text)) {
    if (text.empty() || text[0] == '#') continue;
    std::istringstream words(text);
    reference_line line;
    words >> line.kind;
    line.groups.emplace_back();
    std::string w;
    while (words >> w) {
      if (w == "|")
        line.groups.emplace_back();
      else
        line.groups.back().push_back(std::strtod(w.c_str(), nullptr));
    }
    lines.push_back(line);
  }
  return lines;
}

template <class T> pose<T> pose_from(const std::vector<double>& g, std::size_t at = 0) {
  return {quaternion<T>::from_wxyz(T(g[at]), T(g[at + 1]), T(g[at + 2]), T(g[at + 3])),
          {T(g[at + 4]), T(g[at + 5]), T(g[at + 6])}};
}

/// max difference between a pose's [R t] and a reference R (row-major) and t.
template <class T> double matrix_diff(const pose<T>& p, const std::vector<double>& r, const std::vector<double>& t) {
  const mat3<T> m = to_mat3(p.rotation);
  double e = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) quatkit_test::keep_worst(e, std::fabs(double(m.at(i, j)) - r[3 * i + j]));
  const T pt[3] = {p.translation.x, p.translation.y, p.translation.z};
  for (int i = 0; i < 3; ++i) quatkit_test::keep_worst(e, std::fabs(double(pt[i]) - t[i]) / std::fmax(1.0, std::fabs(t[i])));
  return e;
}

template <class T> T vec_diff(const vec3<T>& a, const vec3<T>& b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

template <class T> pose<T> random_pose(quatkit_test::rng& g) {
  return pose<T>::from_rotation_translation(g.unit_quaternion<T>(), g.vector<T>(5));
}

}  // namespace

TEST_CASE("exp coordinates and screw parameters match mpmath's logm of the 4x4 matrix", "[screw][reference]") {
  double worst_xi = 0, worst_screw = 0;
  int count = 0;
  for (const reference_line& line : read_reference()) {
    if (line.kind != "log") continue;
    ++count;
    const pose<double> p = pose_from<double>(line.groups[0]);
    const exp_coords<double> xi = to_exp_coords(p);
    for (int k = 0; k < 6; ++k) quatkit_test::keep_worst(worst_xi, std::fabs(xi[k] - line.groups[1][k]) / std::fmax(1.0, std::fabs(line.groups[1][k])));
    const screw_motion<double> s = to_screw(p);
    const std::vector<double>& r = line.groups[2];
    const double angle = r[6];
    // The moment of a tiny rotation is huge (the axis is far away): relative.
    const double scale = std::fmax(1.0, std::sqrt(r[3] * r[3] + r[4] * r[4] + r[5] * r[5]));
    double e = 0;
    quatkit_test::keep_worst(e, vec_diff(s.direction, vec3<double>{r[0], r[1], r[2]}));
    quatkit_test::keep_worst(e, vec_diff(s.moment, vec3<double>{r[3], r[4], r[5]}) / scale);
    quatkit_test::keep_worst(e, std::fabs(s.angle - angle));
    quatkit_test::keep_worst(e, std::fabs(s.displacement - r[7]));
    quatkit_test::keep_worst(worst_screw, e);
    // Both ways: the screw gives back the pose.
    CHECK(approx_equal(from_screw(s), p, 1e-12));
  }
  CHECK(count > 100);
  std::printf("accuracy screw to_exp_coords vs mpmath double: %.3g\n", worst_xi);
  std::printf("accuracy screw to_screw vs mpmath double: %.3g\n", worst_screw);
  CHECK(worst_xi <= 1e-12);
  CHECK(worst_screw <= 1e-12);
}

TEST_CASE("from_exp_coords matches mpmath's expm of the 4x4 twist", "[screw][reference]") {
  double worst = 0;
  for (const reference_line& line : read_reference()) {
    if (line.kind != "exp") continue;
    const std::vector<double>& g = line.groups[0];
    const pose<double> p = from_exp_coords(exp_coords<double>{g[0], g[1], g[2], g[3], g[4], g[5]});
    quatkit_test::keep_worst(worst, matrix_diff(p, line.groups[1], line.groups[2]));
    // And back: the principal logarithm (‖ω‖ < π in the fixture).
    const exp_coords<double> back = to_exp_coords(p);
    for (int k = 0; k < 6; ++k) CHECK(back[k] == Approx(g[k]).margin(1e-12));
  }
  std::printf("accuracy screw from_exp_coords vs mpmath double: %.3g\n", worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("ScLERP matches T0 expm(t logm(T0^-1 T1)) from mpmath", "[screw][reference]") {
  double worst = 0;
  for (const reference_line& line : read_reference()) {
    if (line.kind != "sclerp") continue;
    const pose<double> a = pose_from<double>(line.groups[0]), b = pose_from<double>(line.groups[1]);
    const double t = line.groups[2][0];
    quatkit_test::keep_worst(worst, matrix_diff(sclerp(a, b, t), line.groups[3], line.groups[4]));
  }
  std::printf("accuracy screw sclerp vs mpmath double: %.3g\n", worst);
  CHECK(worst <= 1e-12);
}

TEMPLATE_TEST_CASE("ScLERP endpoints and constant screw velocity", "[screw]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1501);
  for (int i = 0; i < 1000; ++i) {
    const pose<T> a = random_pose<T>(g), b = random_pose<T>(g);
    CHECK(approx_equal(sclerp(a, b, T(0)), a, eps<T>(64)));
    CHECK(approx_equal(sclerp(a, b, T(1)), b, eps<T>(2048)));
    // Equal steps are the same relative motion: s(t)⁻¹ s(t + h) does not depend on t.
    const T h = T(0.125);
    const pose<T> step0 = inverse(sclerp(a, b, T(0))) * sclerp(a, b, h);
    const T t = static_cast<T>(g.uniform(0, 0.875));
    const pose<T> step = inverse(sclerp(a, b, t)) * sclerp(a, b, t + h);
    CHECK(approx_equal(step, step0, eps<T>(4096)));
    // Eight steps make the whole motion.
    pose<T> walk = a;
    for (int k = 0; k < 8; ++k) walk = walk * step0;
    CHECK(approx_equal(walk, b, eps<T>(16384)));
  }
}

TEMPLATE_TEST_CASE("ScLERP is slerp for pure rotations and lerp for pure translations", "[screw]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1502);
  for (int i = 0; i < 1000; ++i) {
    const quaternion<T> qa = g.unit_quaternion<T>(), qb = g.unit_quaternion<T>();
    const T t = static_cast<T>(g.uniform(-0.5, 1.5));
    const pose<T> r = sclerp(pose<T>::from_rotation(qa), pose<T>::from_rotation(qb), t);
    CHECK(quatkit_test::sign_free_distance(r.rotation, slerp(qa, qb, t)) <= eps<T>(64));
    CHECK(norm(r.translation) <= eps<T>(16));
    const vec3<T> ta = g.vector<T>(5), tb = g.vector<T>(5);
    const pose<T> l = sclerp(pose<T>::from_translation(ta), pose<T>::from_translation(tb), t);
    CHECK(vec_diff(l.translation, (1 - t) * ta + t * tb) <= eps<T>(64));
    CHECK(quatkit_test::sign_free_distance(l.rotation, quaternion<T>::identity()) <= eps<T>(4));
    // Same rotation, different translations: the rotation stays, the translation is lerped.
    const pose<T> s = sclerp(pose<T>{qa, ta}, pose<T>{qa, tb}, t);
    CHECK(quatkit_test::sign_free_distance(s.rotation, qa) <= eps<T>(16));
    CHECK(vec_diff(s.translation, (1 - t) * ta + t * tb) <= eps<T>(256));
  }
}

TEMPLATE_TEST_CASE("ScLERP takes the short side: -q for an endpoint changes nothing", "[screw][edge]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1503);
  for (int i = 0; i < 500; ++i) {
    const pose<T> a = random_pose<T>(g), b = random_pose<T>(g);
    const pose<T> b_flipped{-b.rotation, b.translation};
    const T t = static_cast<T>(g.uniform(0, 1));
    CHECK(approx_equal(sclerp(a, b, t), sclerp(a, b_flipped, t), eps<T>(256)));
  }
}

TEMPLATE_TEST_CASE("screw parameters: a rotation about a displaced axis, pitch, pure translation", "[screw]", float, double) {
  using T = TestType;
  // A quarter turn about the line through p = (1, 0, 0) along z, sliding 2.
  const T h = std::sqrt(T(0.5));
  const quaternion<T> q = quaternion<T>::from_wxyz(h, 0, 0, h);
  const vec3<T> p{1, 0, 0};
  const pose<T> about = pose<T>{q, vec3<T>{0, 0, 2} + p - rotate(q, p)};
  const screw_motion<T> s = to_screw(about);
  CHECK(vec_diff(s.direction, vec3<T>{0, 0, 1}) <= eps<T>(8));
  CHECK(vec_diff(s.moment, cross(p, s.direction)) <= eps<T>(16));
  CHECK(s.angle == Approx(quatkit_test::pi<T> / 2).epsilon(eps<T>(8)));
  CHECK(s.displacement == Approx(2).epsilon(eps<T>(16)));
  CHECK(pitch(s) == Approx(4 / quatkit_test::pi<T>).epsilon(eps<T>(16)));
  CHECK(approx_equal(from_screw(s), about, eps<T>(16)));
  // Pure translation: infinite pitch, direction of travel, zero moment; identity: pitch 0.
  const screw_motion<T> tr = to_screw(pose<T>::from_translation({0, 3, 4}));
  CHECK(tr.angle == 0);
  CHECK(tr.displacement == Approx(5).epsilon(eps<T>(4)));
  CHECK(vec_diff(tr.direction, vec3<T>{0, T(0.6), T(0.8)}) <= eps<T>(4));
  CHECK(pitch(tr) == std::numeric_limits<T>::infinity());
  CHECK(pitch(to_screw(pose<T>::identity())) == 0);
  CHECK(to_screw(pose<T>::identity()).direction == vec3<T>{1, 0, 0});
  // Round trips over random poses.
  quatkit_test::rng g(1504);
  for (int i = 0; i < 1000; ++i) {
    const pose<T> r = random_pose<T>(g);
    CHECK(approx_equal(from_screw(to_screw(r)), r, eps<T>(std::is_same<T, float>::value ? 4096 : 1024)));
    CHECK(approx_equal(from_exp_coords(to_exp_coords(r)), r, eps<T>(std::is_same<T, float>::value ? 4096 : 1024)));
  }
}

TEMPLATE_TEST_CASE("screw checked forms", "[screw][edge]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  screw_motion<T> s;
  s.direction = {0, 0, 0};
  CHECK(try_from_screw(s).error().code == errc::zero_norm);
  CHECK(from_screw(s) == pose<T>::identity());
  s.direction = {1, 0, 0};
  s.angle = nan;
  CHECK(try_from_screw(s).error().code == errc::non_finite);
  CHECK(try_from_exp_coords(exp_coords<T>{0, 0, 0, nan, 0, 0}).error().code == errc::non_finite);
  CHECK(try_sclerp(pose<T>::identity(), pose<T>::identity(), nan).error().code == errc::non_finite);
  const pose<T> zero_rotation{quaternion<T>::zero(), {}};
  const auto r = try_sclerp(pose<T>::identity(), zero_rotation, T(0.5));
  CHECK(r.error().code == errc::zero_norm);
  CHECK(std::string(r.error().message) == "sclerp: the rotation of `b` is zero");
  const auto ok = try_sclerp(pose<T>::identity(), pose<T>{quaternion<T>::from_wxyz(0, 0, 0, 2), {2, 0, 0}}, T(0.5));
  REQUIRE(ok.has_value());
  CHECK(is_unit(ok->rotation));
}
