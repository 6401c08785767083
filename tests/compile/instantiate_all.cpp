// Instantiates the whole public API for float and double under the compile
// check's language standard (C++17 and C++20), so template bodies — not only
// declarations — are checked by both standards and both compilers.  Every
// public function of every header is called at least once (every overload,
// and the default arguments as well as explicit ones), grouped by header in
// the order of quatkit.hpp.  This file is compiled, never run; a few
// static_asserts also check that functions documented constexpr are.
#include <quatkit/quatkit.hpp>

#include <array>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace {

// ---- compile-time checks of the constexpr claims ----
constexpr quatkit::quatd cq = quatkit::quatd::from_wxyz(0, 0, 0, -1);
static_assert(quatkit::canonical(cq) == quatkit::quatd::from_wxyz(0, 0, 0, 1), "canonical is constexpr");
static_assert((cq * cq).w == -1 && quatkit::dot(cq, cq) == 1 && quatkit::squared_norm(cq) == 1, "algebra is constexpr");
static_assert(quatkit::compose(cq, quatkit::conjugate(cq)) == quatkit::quatd::identity(), "compose is constexpr");
static_assert(quatkit::to_mat3(quatkit::quatd::identity()) == quatkit::mat3d::identity(), "to_mat3 is constexpr");
static_assert(quatkit::to_mat3_normalized(quatkit::quatd::zero()) == quatkit::mat3d::identity(), "to_mat3_normalized is constexpr");
static_assert(quatkit::to_mat4(quatkit::quatd::identity(), quatkit::vec3d{0, 0, 0}) == quatkit::mat4d::identity(),
              "to_mat4 is constexpr");
static_assert(quatkit::determinant(quatkit::transpose(quatkit::mat3d::identity() * quatkit::mat3d::identity())) == 1,
              "matrix products are constexpr");
static_assert(quatkit::rotate(quatkit::quatd::identity(), quatkit::vec3d{1, 2, 3}) == quatkit::vec3d{1, 2, 3} &&
                  quatkit::rotate_inverse(quatkit::quatd::identity(), quatkit::vec3d{1, 2, 3}) == quatkit::vec3d{1, 2, 3},
              "rotate is constexpr");
static_assert(quatkit::radians_from_degrees(180.0) > 3 && quatkit::degrees_from_radians(1.0) > 57, "degree helpers are constexpr");
static_assert(quatkit::try_parse_euler_convention("ZXZ").has_value() && !quatkit::try_parse_euler_convention("xx"),
              "the Euler parser is constexpr");
static_assert(quatkit::is_proper_euler(quatkit::euler_axes::zxz) && quatkit::all_euler_conventions.size() == 24,
              "Euler helpers are constexpr");
static_assert(quatkit::to_string(quatkit::errc::zero_norm)[0] == 'z' &&
                  quatkit::to_string(quatkit::euler_convention{quatkit::euler_axes::xyz, quatkit::euler_frame::intrinsic})[0] == 'X',
              "to_string is constexpr");
static_assert(quatkit::euler_gimbal_tolerance<double>() == 1e-7, "euler_gimbal_tolerance is constexpr");

template <class T> void use_core() {
  using namespace quatkit;
  using Q = quaternion<T>;
  using V = vec3<T>;
  volatile T sink = 0;
  volatile bool flag = false;

  // result.hpp
  const result<T> ok = T(1), bad = error{errc::zero_norm, "message"};
  flag = ok.has_value() || static_cast<bool>(bad);
  sink = ok.value() + ok.value_or(T(2)) + *ok + *ok.operator->();
  flag = bad.error().code == errc::zero_norm && bad.error().position == 0 && to_string(bad.error().code)[0] != 0;
  const bad_result_access thrown(bad.error());
  flag = thrown.error().message == bad.error().message && thrown.what() != nullptr;

  // vec3.hpp
  const V v{1, 2, 3}, w = V{4, 5, 6};
  V r = v + w - (-v);
  r = T(2) * r * T(2) / T(4);
  flag = v == w || v != w || is_finite(r);
  sink = dot(v, w) + squared_norm(cross(v, w)) + norm(v) + normalized(v).x;
  const vec3f vf{};
  const vec3d vd{};
  sink = static_cast<T>(vf.x + vd.x);

  // quaternion.hpp
  const std::array<T, 4> a4{1, 0, 0, 0};
  Q q = Q::from_wxyz(1, 0, 0, 0);
  q = Q::from_xyzw(0, 0, 0, 1) + Q::from_wxyz(a4) + Q::from_xyzw(a4) + Q::from_scalar_vector(T(1), v) + Q::pure(v) +
      Q::identity() + Q::zero() + Q{};
  sink = q.scalar() + q.vector().x + q.to_wxyz()[0] + q.to_xyzw()[0];
  flag = q == Q::identity() || q != Q::identity() || is_finite(q);
  const quatf qf{};
  const quatd qd{};
  sink = static_cast<T>(qf.w + qd.w);

  // algebra.hpp
  const Q b = Q::from_wxyz(0, 1, 0, 0);
  q = q + b - b * q;
  q = -q;
  q = T(2) * q * T(0.5) / T(1);
  q += b;
  q -= b;
  q *= b;
  q *= T(1);
  q /= T(1);
  q = compose(q, b);
  sink = dot(q, b) + squared_norm(q) + norm(q);
  q = conjugate(q) + normalized(q) + inverse(q) + canonical(q);
  q = try_normalized(q).value_or(b) + try_inverse(q).value_or(b);
  flag = is_unit(q) || is_unit(q, T(1e-3)) || approx_equal(q, b, T(1)) || same_rotation(q, b, T(1));

  // matrix.hpp
  mat3<T> m = mat3<T>::from_rows(1, 0, 0, 0, 1, 0, 0, 0, 1);
  m.at(0, 0) = T(1);
  const mat3<T>& cm = m;
  sink = cm.at(1, 1);
  const std::array<T, 9> a9 = m.to_column_major();
  m = mat3<T>::from_column_major(a9) * mat3<T>::from_row_major(m.to_row_major());
  m = mat3<T>::from_columns(m.column(0), m.column(1), m.column(2)) * mat3<T>::identity();
  r = m * m.row(2);
  flag = m == transpose(m) || m != mat3<T>::identity();
  sink = determinant(m) + orthogonality_error(m);
  flag = is_rotation(m, T(1e-3));
  mat4<T> m4 = mat4<T>::from_column_major(mat4<T>::identity().to_column_major());
  m4.at(0, 3) = T(1);
  const mat4<T>& cm4 = m4;
  sink = cm4.at(0, 3) + m4.to_row_major()[3] + m4.linear().at(0, 0);
  flag = m4 == mat4<T>::identity() || m4 != mat4<T>::identity();
  const mat3f m3f{};
  const mat3d m3d{};
  const mat4f m4f{};
  const mat4d m4d{};
  sink = static_cast<T>(m3f.m[0] + m3d.m[0] + m4f.m[0] + m4d.m[0]);

  // to_matrix.hpp
  m = to_mat3(q) * to_mat3_normalized(q);
  m4 = to_mat4(q);
  m4 = to_mat4(q, v);

  // rotate.hpp
  r = rotate(q, v) + rotate_sandwich(q, v) + rotate_inverse(q, v);

  // axis_angle.hpp
  q = from_axis_angle(v, T(1)) * try_from_axis_angle(v, T(1)).value_or(b);
  const axis_angle<T> aa = to_axis_angle(q);
  sink = aa.axis.x + aa.angle + angle(q) + radians_from_degrees(T(90)) + degrees_from_radians(T(1));
  q = from_axis_angle(v, 1) * try_from_axis_angle(v, 0.5L).value_or(b);  // an angle of another type
  sink = T(radians_from_degrees(90) + degrees_from_radians(1));           // integers give double

  // from_matrix.hpp
  q = from_mat3(m) + try_from_mat3(m).value_or(b) + try_from_mat3(m, T(1e-3)).value_or(b);
  q = from_mat4(m4) + try_from_mat4(m4).value_or(b) + try_from_mat4(m4, T(1e-3)).value_or(b);
  q = from_mat3_orthogonalized(m) + try_from_mat3_orthogonalized(m).value_or(b);

  // rotation_vector.hpp
  q = from_rotation_vector(v) * try_from_rotation_vector(v).value_or(b);
  r = to_rotation_vector(q) + try_to_rotation_vector(q).value_or(v);

  // exp_log.hpp
  q = exp(q) + try_exp(q).value_or(b) + log(q) + try_log(q).value_or(b);
  q = pow(q, T(0.5)) + try_pow(q, T(0.5)).value_or(b);
  (void)sink;
  (void)flag;
}

template <class T> void use_interpolation_and_geometry() {
  using namespace quatkit;
  using Q = quaternion<T>;
  using V = vec3<T>;
  volatile T sink = 0;
  volatile bool flag = false;
  const V v{1, 2, 3}, w{0, 0, 1};
  const Q a = Q::identity(), b = Q::from_wxyz(0, 0, 1, 0);
  Q q;

  // slerp.hpp
  q = slerp(a, b, T(0.5)) + slerp(a, b, T(0.5), arc::longest) + try_slerp(a, b, T(0.5)).value_or(a) +
      try_slerp(a, b, T(0.5), arc::as_given).value_or(a);
  q = nlerp(a, b, T(0.5)) + nlerp(a, b, T(0.5), arc::shortest) + try_nlerp(a, b, T(0.5)).value_or(a) +
      try_nlerp(a, b, T(0.5), arc::longest).value_or(a);

  // squad.hpp
  Q keys[4] = {a, b, -a, b};
  q = squad(a, b, a, b, T(0.5)) + try_squad(a, b, a, b, T(0.5)).value_or(a);
  q = squad_control_point(a, b, a) + try_squad_control_point(a, b, a).value_or(a);
  make_sign_consistent(keys, 4);
  q = squad_keys(keys, 4, 1, T(0.5)) + try_squad_keys(keys, 4, 1, T(0.5)).value_or(a);

  // integrate.hpp
  q = integrate_body(a, v, T(0.1)) + integrate_world(a, v, T(0.1)) + integrate(a, v, T(0.1), velocity_frame::body) +
      try_integrate(a, v, T(0.1), velocity_frame::world).value_or(a);
  V r = angular_velocity(a, b, T(0.1), velocity_frame::body) +
        try_angular_velocity(a, b, T(0.1), velocity_frame::world).value_or(v);

  // euler.hpp
  const std::array<T, 3> angles{T(0.1), T(0.2), T(0.3)};
  const euler_convention conv = all_euler_conventions[5];
  flag = conv == euler_convention{} || conv != euler_convention{euler_axes::zyz, euler_frame::intrinsic} ||
         is_proper_euler(conv.axes) || try_parse_euler_convention("xyz").has_value();
  flag = to_string(conv)[0] != 0;
  sink = euler_gimbal_tolerance<T>();
  q = from_euler(angles, conv) + try_from_euler(angles, conv).value_or(a) + try_from_euler(angles, "ZXZ").value_or(a);
  const T (&braced)[3] = {T(0.1), T(0.2), T(0.3)};  // the braced-list overloads take T[3]
  q = from_euler(angles, "ZXZ") + from_euler(braced, conv) + from_euler(braced, "xyz") +
      try_from_euler(braced, conv).value_or(a) + try_from_euler(braced, "XYZ").value_or(a);
  flag = euler_convention::parse("ZXZ") == conv;
  const euler_angles<T> e = to_euler(q, conv);
  sink = to_euler(q, "zyx").angles[0];
  sink = e.angles[0] + T(e.gimbal_lock) + try_to_euler(q, conv).value_or(e).angles[1] +
         try_to_euler(q, "zyx").value_or(e).angles[2];

  // angular_distance.hpp
  sink = angular_distance(a, b) + try_angular_distance(a, b).value_or(T(0));

  // from_two_vectors.hpp
  q = from_two_vectors(v, w) + try_from_two_vectors(v, w).value_or(a);

  // look_rotation.hpp
  q = look_rotation(v, w) + look_rotation(v, w, look_forward::positive_z) + try_look_rotation(v, w).value_or(a) +
      try_look_rotation(v, w, look_forward::negative_z).value_or(a);

  // swing_twist.hpp
  const swing_twist<T> st = decompose_swing_twist(b, v);
  q = st.swing * st.twist + try_decompose_swing_twist(b, v).value_or(st).twist;

  // mean.hpp
  const std::vector<Q> qs{a, b};
  const std::vector<T> weights{T(1), T(2)};
  q = mean(qs.data(), weights.data(), qs.size()) + mean(qs.data(), nullptr, qs.size()) +
      try_mean(qs.data(), weights.data(), qs.size()).value_or(a);
  q = mean(qs) + mean(qs, weights) + try_mean(qs).value_or(a) + try_mean(qs, weights).value_or(a);

  // align.hpp
  const std::vector<V> from{v, w}, to{w, v};
  q = align_vectors(from.data(), to.data(), weights.data(), from.size()) +
      try_align_vectors(from.data(), to.data(), nullptr, from.size()).value_or(a);
  q = align_vectors(from, to) + align_vectors(from, to, weights) + try_align_vectors(from, to).value_or(a) +
      try_align_vectors(from, to, weights).value_or(a);

  // random.hpp
  double u = 0.25;
  q = random_rotation(T(0.1), T(0.2), T(0.3)) + random_rotation<T>([&u] { return u += 0.125; });
  sink = q.w + r.x;
  (void)sink;
  (void)flag;
}

template <class T> void use_text_and_batch() {
  using namespace quatkit;
  using Q = quaternion<T>;
  volatile bool flag = false;
  const Q q = Q::from_wxyz(1, 0, T(0.5), -2);

  // text.hpp
  std::string s = format(q) + format(q, notation::hamilton) + format(q, notation::array_wxyz, 6);
  std::ostringstream os;
  os << q;
  s += os.str();
  flag = try_parse_quaternion<T>(s).has_value() || parse_quaternion<T>("[1, (0, 0, 0)]") == q;

  // batch.hpp
  constexpr std::size_t n = 2;
  T quats[4 * n] = {1, 0, 0, 0, 1, 0, 0, 0}, other[4 * n] = {0, 0, 0, 1, 0, 0, 0, 1}, out[4 * n] = {};
  T vectors[3 * n] = {1, 2, 3, 4, 5, 6}, vectors_out[3 * n] = {};
  const T t[n] = {T(0.25), T(0.75)};
  T mats3[9 * n] = {}, mats4[16 * n] = {};
  rotate_vectors(q, vectors, vectors_out, n);
  rotate_vectors(quats, vectors, vectors_out, n, component_order::wxyz);
  multiply_pairs(quats, other, out, n, component_order::xyzw);
  normalize(quats, out, n, component_order::wxyz);
  slerp_pairs(quats, other, T(0.5), out, n, component_order::xyzw);
  slerp_pairs(quats, other, t, out, n, component_order::wxyz);
  to_mat3(quats, mats3, n, component_order::wxyz);
  to_mat4(quats, mats4, n, component_order::xyzw);
  // batch_algebra.hpp, batch_conversions.hpp
  T angles[3 * n] = {}, distances[n] = {};
  conjugate(quats, out, n, component_order::wxyz);
  inverse(quats, out, n, component_order::xyzw);
  canonical(quats, out, n, component_order::wxyz);
  rotate_vectors_inverse(q, vectors, vectors_out, n);
  rotate_vectors_inverse(quats, vectors, vectors_out, n, component_order::xyzw);
  angular_distance_pairs(quats, other, distances, n, component_order::wxyz);
  from_mat3(mats3, out, n, component_order::xyzw);
  from_euler(vectors, euler_convention::parse("ZYX"), out, n, component_order::wxyz);
  to_euler(quats, euler_convention::parse("xyz"), angles, n, component_order::xyzw);
  from_rotation_vector(vectors, out, n, component_order::wxyz);
  to_rotation_vector(quats, vectors_out, n, component_order::xyzw);
  flag = out[0] + vectors_out[0] + mats3[0] + mats4[0] + angles[0] + distances[0] > 0;
  (void)flag;
}

template <class T> void use_motion() {
  using namespace quatkit;
  using Q = quaternion<T>;
  using V = vec3<T>;
  volatile bool flag = false;
  const T times[3] = {0, 1, 2};
  const Q keys[3] = {Q::identity(), Q::from_wxyz(0, 1, 0, 0), Q::from_wxyz(0, 0, 1, 0)};
  Q out[3];
  V rates[3];

  // keyframe_track.hpp
  const result<keyframe_track<T>> made = try_make_keyframe_track(times, keys, 3);
  const keyframe_track<T> track = try_make_keyframe_track(times, keys, 3, keyframe_unit_tolerance<T>()).value_or(keyframe_track<T>{});
  flag = made.has_value() && keyframe_segment(track, T(0.5)) == 0;
  flag = keyframe_at(track, T(0.5)) == keyframe_at(track, T(0.5), out_of_range::extrapolate, arc::longest);
  flag = try_keyframe_at(track, T(0.5)).has_value() && try_keyframe_at(track, T(3), out_of_range::clamp, arc::as_given).has_value();
  keyframes_at(track, times, 3, out);
  keyframes_at(track, times, 3, out, out_of_range::extrapolate, arc::shortest);
  flag = try_keyframes_at(track, times, 3, out).has_value() && try_keyframes_at(track, times, 3, out, out_of_range::clamp, arc::shortest);
  resample_keyframes(track, T(0), T(0.5), 3, out);
  resample_keyframes(track, T(0), T(0.5), 3, out, out_of_range::clamp, arc::shortest);
  flag = try_resample_keyframes(track, T(0), T(0.5), 3, out).has_value() &&
         try_resample_keyframes(track, T(0), T(0.5), 3, out, out_of_range::extrapolate, arc::as_given).has_value();

  // gltf_sampler.hpp
  const T data[12] = {0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0};
  static_assert(gltf_output_stride(gltf_interpolation::cubic_spline) == 12, "gltf_output_stride is constexpr");
  const gltf_rotation_sampler<T> sampler =
      try_make_gltf_rotation_sampler(times, 3, data, 12, gltf_interpolation::linear).value_or(gltf_rotation_sampler<T>{});
  flag = try_make_gltf_rotation_sampler(times, 1, data, 12, gltf_interpolation::cubic_spline, T(1e-3)).has_value();
  flag = gltf_sample(sampler, T(0.5)) == Q{} && try_gltf_sample(sampler, T(0.5)).has_value();

  // rotation_spline.hpp
  int iterations = 0;
  const rotation_spline<T> spline = fit_rotation_spline(track, rates);
  flag = fit_rotation_spline(track, rates, &iterations).count == 3 && try_fit_rotation_spline(track, rates).has_value();
  const rotation_motion<T> motion = rotation_spline_at(spline, T(0.5));
  flag = motion.rotation == rotation_spline_at(spline, T(3), out_of_range::extrapolate).rotation;
  flag = try_rotation_spline_at(spline, T(0.5)).has_value() && try_rotation_spline_at(spline, T(0.5), out_of_range::clamp).has_value();
  flag = rotation_spline_max_iterations > 0;

  // squad_track.hpp
  flag = squad_track_at(track, T(0.5)) == squad_track_at(track, T(0.5), out_of_range::extrapolate);
  flag = try_squad_track_at(track, T(0.5)).has_value() && try_squad_track_at(track, T(0.5), out_of_range::clamp).has_value();

  // rotate_towards.hpp
  flag = rotate_towards(keys[0], keys[1], T(0.1)) == try_rotate_towards(keys[0], keys[1], T(0.1)).value_or(Q{});

  // trajectory.hpp
  sampled_angular_velocities(track, velocity_frame::body, rates);
  flag = try_sampled_angular_velocities(track, velocity_frame::world, rates).has_value();
  const auto omega = [](T s) { return V{s, 0, 0}; };
  flag = magnus4_node<T>(0) < magnus4_node<T>(1);
  flag = magnus4_step(keys[0], rates[0], rates[1], T(0.1), velocity_frame::body) ==
         integrate_angular_velocity(keys[0], omega, T(0), T(1), 4, velocity_frame::world);
  flag = try_integrate_angular_velocity(keys[0], omega, T(0), T(1), 4, velocity_frame::body).has_value();
  (void)flag;
}

template <class T> void use_everything() {
  use_core<T>();
  use_interpolation_and_geometry<T>();
  use_text_and_batch<T>();
  use_motion<T>();
}

}  // namespace

void quatkit_compile_check() {
  use_everything<float>();
  use_everything<double>();
}
