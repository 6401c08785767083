// Blending and skinning (skinning.hpp).  Specification: DLB of influences
// that all agree is that motion; the blend ignores the sign of each
// influence and the scale of the weights; the skinning kernels equal the
// per-vertex blend (DLB) and the weighted sum of bone matrices (LBS) written
// out here; LBS collapses a half-twisted joint and DLB does not; checked
// forms report bad joints, weights and bones and then write nothing.
#include <quatkit/skinning.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <quatkit/axis_angle.hpp>
#include <quatkit/trs.hpp>

#include "catch.hpp"
#include "closeness.hpp"
#include "random_inputs.hpp"

using namespace quatkit;
using quatkit_test::eps;

namespace {

template <class T> pose<T> random_pose(quatkit_test::rng& g) {
  return pose<T>::from_rotation_translation(g.unit_quaternion<T>(), g.vector<T>(3));
}
template <class T> T vec_diff(const vec3<T>& a, const vec3<T>& b) {
  return std::fmax(std::fabs(a.x - b.x), std::fmax(std::fabs(a.y - b.y), std::fabs(a.z - b.z)));
}

/// A seeded mesh: n vertices with four joints out of `bones` and weights
/// that sum to 1 (some zero), like a glTF primitive.
template <class T, class J> struct mesh {
  std::vector<T> positions, weights;
  std::vector<J> joints;
  mesh(quatkit_test::rng& g, std::size_t n, std::size_t bones) {
    for (std::size_t v = 0; v < n; ++v) {
      const vec3<T> p = g.vector<T>(2);
      positions.insert(positions.end(), {p.x, p.y, p.z});
      T w[4], total = 0;
      for (int k = 0; k < 4; ++k) {
        w[k] = (k > 0 && g.uniform() < 0.3) ? T(0) : static_cast<T>(g.uniform(0.05, 1));
        total += w[k];
        joints.push_back(static_cast<J>(g.next_u64() % bones));
      }
      for (int k = 0; k < 4; ++k) weights.push_back(w[k] / total);
    }
  }
};

}  // namespace

TEMPLATE_TEST_CASE("DLB of influences that all agree is that rigid motion, whatever their signs and weights", "[skinning]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1701);
  for (int i = 0; i < 1000; ++i) {
    const pose<T> p = random_pose<T>(g);
    dual_quaternion<T> influences[4];
    T weights[4];
    for (int k = 0; k < 4; ++k) {
      influences[k] = g.uniform() < 0.5 ? from_pose(p) : -from_pose(p);
      weights[k] = static_cast<T>(g.uniform(0.1, 3));
    }
    const dual_quaternion<T> b = blend_dual_quaternions(influences, weights, 4);
    CHECK(approx_equal(to_pose(b), p, eps<T>(64)));
    REQUIRE(try_blend_dual_quaternions(influences, weights, 4).has_value());
    CHECK(approx_equal(to_pose(*try_blend_dual_quaternions(influences, weights, 4)), p, eps<T>(64)));
  }
}

TEMPLATE_TEST_CASE("DLB: unit result, sign of each influence and scale of the weights do not matter", "[skinning]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1702);
  for (int i = 0; i < 1000; ++i) {
    dual_quaternion<T> a[3], flipped[3];
    T w[3], w_scaled[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = from_pose(random_pose<T>(g));
      flipped[k] = k == 0 ? a[k] : -a[k];
      w[k] = static_cast<T>(g.uniform(0.1, 1));
      w_scaled[k] = 7 * w[k];
    }
    const dual_quaternion<T> b = blend_dual_quaternions(a, w, 3);
    CHECK(is_unit(b));
    CHECK(same_motion(blend_dual_quaternions(flipped, w, 3), b, eps<T>(16)));
    CHECK(same_motion(blend_dual_quaternions(a, w_scaled, 3), b, eps<T>(16)));
    // Aligning to another pivot in the same hemisphere as the first changes nothing.
    CHECK(blend_dual_quaternions(a, w, 3, a[0].real) == b);
    // One weight alone selects its influence.
    const T only[3] = {0, 1, 0};
    CHECK(same_motion(blend_dual_quaternions(a, only, 3), a[1], eps<T>(8)));
  }
}

TEMPLATE_TEST_CASE("skinning kernels equal the per-vertex blend and the weighted matrix sum", "[skinning]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1703);
  const std::size_t n_bones = 7;
  std::vector<pose<T>> poses;
  std::vector<dual_quaternion<T>> dq;
  std::vector<mat4<T>> matrices;
  for (std::size_t b = 0; b < n_bones; ++b) {
    poses.push_back(random_pose<T>(g));
    dq.push_back(from_pose(poses.back()));
    matrices.push_back(to_mat4(poses.back()));
  }
  const mesh<T, std::uint16_t> m(g, 500, n_bones);
  std::vector<T> out_dq(m.positions.size()), out_lbs(m.positions.size());
  skin_dual_quaternion(m.positions.data(), m.joints.data(), m.weights.data(), 500, dq.data(), out_dq.data());
  skin_linear(m.positions.data(), m.joints.data(), m.weights.data(), 500, matrices.data(), out_lbs.data());
  for (std::size_t v = 0; v < 500; ++v) {
    const vec3<T> x{m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
    dual_quaternion<T> infl[4];
    T w[4];
    vec3<T> lbs{};
    std::size_t count = 0;
    for (int k = 0; k < 4; ++k) {
      if (m.weights[4 * v + k] == 0) continue;
      infl[count] = dq[m.joints[4 * v + k]];
      w[count++] = m.weights[4 * v + k];
      lbs = lbs + m.weights[4 * v + k] * transform_point(poses[m.joints[4 * v + k]], x);
    }
    const vec3<T> expected = transform_point(to_pose(blend_dual_quaternions(infl, w, count)), x);
    CHECK(vec_diff(vec3<T>{out_dq[3 * v], out_dq[3 * v + 1], out_dq[3 * v + 2]}, expected) <= eps<T>(128));
    CHECK(vec_diff(vec3<T>{out_lbs[3 * v], out_lbs[3 * v + 1], out_lbs[3 * v + 2]}, lbs) <= eps<T>(128));
  }
  // In place, and the checked forms give the same values.
  std::vector<T> in_place = m.positions, checked(m.positions.size());
  skin_dual_quaternion(in_place.data(), m.joints.data(), m.weights.data(), 500, dq.data(), in_place.data());
  CHECK(in_place == out_dq);
  REQUIRE(try_skin_dual_quaternion(m.positions.data(), m.joints.data(), m.weights.data(), 500, dq.data(), n_bones, checked.data()).has_value());
  CHECK(checked == out_dq);
  REQUIRE(try_skin_linear(m.positions.data(), m.joints.data(), m.weights.data(), 500, matrices.data(), n_bones, checked.data()).has_value());
  CHECK(checked == out_lbs);
}

TEMPLATE_TEST_CASE("skin_dual_quaternion over many vertices equals it vertex by vertex, bit for bit", "[skinning]", float, double) {
  // Batches of 8 vertices are blended one by one and moved together; a
  // batch holding a vertex off the fast path (all weights zero, weights
  // summing to 1e-30 or to 1e30) takes the one-vertex path for all eight.
  using T = TestType;
  quatkit_test::rng g(1713);
  const std::size_t n_bones = 5, n = 203;
  std::vector<dual_quaternion<T>> dq;
  for (std::size_t b = 0; b < n_bones; ++b) dq.push_back(from_pose(random_pose<T>(g)));
  mesh<T, std::uint8_t> m(g, n, n_bones);
  const std::size_t odd[] = {9, 17, 40, 41, 202};
  const T scales[] = {0, T(1e-30), T(1e30), 0, T(1e-30)};
  for (std::size_t i = 0; i < 5; ++i)
    for (int k = 0; k < 4; ++k) m.weights[4 * odd[i] + k] *= scales[i];
  std::vector<T> all(3 * n), one(3 * n);
  skin_dual_quaternion(m.positions.data(), m.joints.data(), m.weights.data(), n, dq.data(), all.data());
  for (std::size_t v = 0; v < n; ++v)
    skin_dual_quaternion(&m.positions[3 * v], &m.joints[4 * v], &m.weights[4 * v], 1, dq.data(), &one[3 * v]);
  CHECK(all == one);
  for (std::size_t k = 0; k < 3; ++k) CHECK(all[3 * 9 + k] == m.positions[3 * 9 + k]);  // no weight: unchanged
}

TEMPLATE_TEST_CASE("skinning with every influence on the same bone pose is that rigid transform", "[skinning]", float, double) {
  using T = TestType;
  quatkit_test::rng g(1704);
  const pose<T> p = random_pose<T>(g);
  const std::vector<dual_quaternion<T>> dq(3, from_pose(p));
  const std::vector<mat4<T>> mats(3, to_mat4(p));
  const mesh<T, std::uint8_t> m(g, 200, 3);
  std::vector<T> a(m.positions.size()), b(m.positions.size());
  skin_dual_quaternion(m.positions.data(), m.joints.data(), m.weights.data(), 200, dq.data(), a.data());
  skin_linear(m.positions.data(), m.joints.data(), m.weights.data(), 200, mats.data(), b.data());
  for (std::size_t v = 0; v < 200; ++v) {
    const vec3<T> x{m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]};
    const vec3<T> y = transform_point(p, x);
    CHECK(vec_diff(vec3<T>{a[3 * v], a[3 * v + 1], a[3 * v + 2]}, y) <= eps<T>(64));
    CHECK(vec_diff(vec3<T>{b[3 * v], b[3 * v + 1], b[3 * v + 2]}, y) <= eps<T>(64));
  }
}

TEMPLATE_TEST_CASE("a joint twisted by 180 degrees: LBS collapses to the axis, DLB keeps the radius", "[skinning]", float, double) {
  using T = TestType;
  // Two bones along x; the second twisted half a turn about x.  A vertex at
  // radius 1 from the axis, weighted half and half: the candy wrapper.
  const dual_quaternion<T> bones[2] = {dual_quaternion<T>::identity(),
                                       from_pose(pose<T>::from_rotation(from_axis_angle(vec3<T>{1, 0, 0}, quatkit_test::pi<T>)))};
  const mat4<T> mats[2] = {mat4<T>::identity(), to_mat4(to_pose(bones[1]))};
  const T x[3] = {T(0.5), 1, 0};
  const std::uint8_t joints[4] = {0, 1, 0, 0};
  const T weights[4] = {T(0.5), T(0.5), 0, 0};
  T dq_out[3], lbs_out[3];
  skin_dual_quaternion(x, joints, weights, 1, bones, dq_out);
  skin_linear(x, joints, weights, 1, mats, lbs_out);
  CHECK(std::hypot(lbs_out[1], lbs_out[2]) <= eps<T>(4));  // collapsed onto the axis
  CHECK(std::hypot(dq_out[1], dq_out[2]) == Approx(1).epsilon(eps<T>(8)));  // a quarter turn, radius kept
  CHECK(dq_out[0] == Approx(0.5).epsilon(eps<T>(8)));
}

TEMPLATE_TEST_CASE("checked blends and skinning report bad input and write nothing", "[skinning][edge]", float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const dual_quaternion<T> bones[2] = {dual_quaternion<T>::identity(), from_pose(pose<T>::from_translation({1, 0, 0}))};
  const mat4<T> mats[2] = {mat4<T>::identity(), to_mat4(to_pose(bones[1]))};
  const T zeros[2] = {0, 0};
  CHECK(try_blend_dual_quaternions(bones, zeros, 2).error().code == errc::zero_norm);
  CHECK(try_blend_dual_quaternions(bones, zeros, 0).error().code == errc::empty_input);
  const T with_nan[2] = {1, nan};
  const auto r = try_blend_dual_quaternions(bones, with_nan, 2);
  CHECK(r.error().code == errc::non_finite);
  CHECK(r.error().position == 1);
  CHECK(blend_dual_quaternions(bones, zeros, 2) == dual_quaternion<T>::identity());  // fallback

  struct bad_case {
    std::uint16_t joint;
    T weight0, weight1, position;
    errc code;
  };
  const bad_case cases[] = {
      {2, 0, 1, 0, errc::invalid_argument},   // joint 2 of 2 bones
      {1, 0, 0, 0, errc::zero_norm},          // weights sum to zero
      {1, 1, -1, 0, errc::invalid_argument},  // a negative weight
      {1, 1, nan, 0, errc::non_finite},
      {1, 1, 0, nan, errc::non_finite},  // a NaN position
  };
  for (const bad_case& c : cases) {
    INFO("joint " << c.joint << " weights " << c.weight0 << ", " << c.weight1 << " position " << c.position);
    // Vertex 0 is fine; vertex 1 carries the fault.
    const T positions[6] = {1, 2, 3, c.position, 0, 0};
    const std::uint16_t joints[8] = {0, 1, 0, 0, 0, c.joint, 0, 0};
    const T weights[8] = {1, 0, 0, 0, c.weight0, c.weight1, 0, 0};
    T out[6] = {7, 7, 7, 7, 7, 7};
    const auto d = try_skin_dual_quaternion(positions, joints, weights, 2, bones, 2, out);
    CHECK(d.error().code == c.code);
    CHECK(d.error().position == 1);
    const auto l = try_skin_linear(positions, joints, weights, 2, mats, 2, out);
    CHECK(l.error().code == c.code);
    CHECK(l.error().position == 1);
    for (T o : out) CHECK(o == 7);
  }
  // A bone with a zero real part, or a NaN matrix entry: position is the bone.
  const dual_quaternion<T> broken[2] = {dual_quaternion<T>::identity(), {quaternion<T>::zero(), quaternion<T>::zero()}};
  const T p[3] = {1, 2, 3};
  const std::uint16_t j[4] = {0, 0, 0, 0};
  const T w[4] = {1, 0, 0, 0};
  T o[3];
  const auto zb = try_skin_dual_quaternion(p, j, w, 1, broken, 2, o);
  CHECK(zb.error().code == errc::zero_norm);
  CHECK(zb.error().position == 1);
  mat4<T> nan_mats[2] = {mat4<T>::identity(), mat4<T>::identity()};
  nan_mats[1].m[5] = nan;
  CHECK(try_skin_linear(p, j, w, 1, nan_mats, 2, o).error().position == 1);
  // The unchecked kernels' fallback: all-zero weights copy the vertex.
  const T w0[4] = {0, 0, 0, 0};
  skin_dual_quaternion(p, j, w0, 1, bones, o);
  CHECK((o[0] == 1 && o[1] == 2 && o[2] == 3));
  skin_linear(p, j, w0, 1, mats, o);
  CHECK((o[0] == 1 && o[1] == 2 && o[2] == 3));
  // Tiny weights are not mistaken for zero.
  const T tiny[4] = {std::numeric_limits<T>::min(), 0, 0, 0};
  const std::uint16_t j1[4] = {1, 0, 0, 0};
  skin_dual_quaternion(p, j1, tiny, 1, bones, o);
  CHECK(o[0] == Approx(2).epsilon(eps<T>(8)));
  // Huge weights neither: the blend is normalized before it is squared.
  const T huge[4] = {std::numeric_limits<T>::max() / 4, 0, 0, 0};
  skin_dual_quaternion(p, j1, huge, 1, bones, o);
  CHECK(o[0] == Approx(2).epsilon(eps<T>(8)));
  CHECK(o[2] == Approx(3).epsilon(eps<T>(8)));
}
