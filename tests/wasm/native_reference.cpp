// native_reference — the C++ core, natively compiled (g++, -ffp-contract=off),
// as a line-oriented calculator for tests/wasm/native_agreement.test.js: the
// test sends the same operations and inputs to the WebAssembly package and to
// this program and compares the results bit for bit.
//
// Protocol (one operation per line on stdin, one answer per line on stdout):
//   request:  <op> <arg> <arg> ...
//   answer:   ok <value> <value> ...      or      err <errc name> <position>
// Tokens: d<16 hex digits> a double by its IEEE 754 bits (exact, both ways);
//         f<8 hex digits>  a float by its bits;
//         i<decimal>       an integer or a bool (0/1);
//         s<hex bytes>     a string, UTF-8 bytes in hex ("s" alone: empty);
//         a bare word      an enum: Euler sequence ("xyz", "ZXZ"), arc
//                          ("shortest", "longest", "as_given"), notation
//                          ("sheet", "hamilton", "array_wxyz"), order ("wxyz", "xyzw").
// Each operation calls the core function that the wasm binding calls (the
// checked `try_` form where the JS API reports errors), with no other math.
#include <quatkit/quatkit.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace quatkit;

namespace {

struct bad_request : std::runtime_error {
  using std::runtime_error::runtime_error;
};

const char hex_digits[] = "0123456789abcdef";

class request {
 public:
  explicit request(const std::string& line) : in_(line) {}
  std::string word() {
    std::string t;
    if (!(in_ >> t)) throw bad_request("missing argument");
    return t;
  }
  double d() {
    const std::string t = word();
    if (t.size() != 17 || t[0] != 'd') throw bad_request("expected a double token d<16 hex>: " + t);
    const std::uint64_t bits = std::stoull(t.substr(1), nullptr, 16);
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  float f() {
    const std::string t = word();
    if (t.size() != 9 || t[0] != 'f') throw bad_request("expected a float token f<8 hex>: " + t);
    const std::uint32_t bits = static_cast<std::uint32_t>(std::stoul(t.substr(1), nullptr, 16));
    float v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  long long i() {
    const std::string t = word();
    if (t.size() < 2 || t[0] != 'i') throw bad_request("expected an integer token i<decimal>: " + t);
    return std::stoll(t.substr(1));
  }
  std::string s() {
    const std::string t = word();
    if (t.empty() || t[0] != 's' || t.size() % 2 != 1) throw bad_request("expected a string token s<hex>: " + t);
    std::string out;
    for (std::size_t k = 1; k < t.size(); k += 2) out.push_back(static_cast<char>(std::stoi(t.substr(k, 2), nullptr, 16)));
    return out;
  }
  template <class T> T scalar();
  template <class T> quaternion<T> q() {
    const T w = scalar<T>(), x = scalar<T>(), y = scalar<T>(), z = scalar<T>();
    return quaternion<T>::from_wxyz(w, x, y, z);
  }
  template <class T> vec3<T> v() {
    const T x = scalar<T>(), y = scalar<T>(), z = scalar<T>();
    return {x, y, z};
  }
  mat3d m3() {
    mat3d m;
    for (std::size_t k = 0; k < 9; ++k) m.m[k] = d();
    return m;
  }
  template <class T> std::vector<T> list(std::size_t n) {
    std::vector<T> out(n);
    for (auto& x : out) x = scalar<T>();
    return out;
  }

 private:
  std::istringstream in_;
};
template <> double request::scalar<double>() { return d(); }
template <> float request::scalar<float>() { return f(); }

class answer {
 public:
  answer& d(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof v);
    char buf[20];
    std::snprintf(buf, sizeof buf, " d%016llx", static_cast<unsigned long long>(bits));
    text_ += buf;
    return *this;
  }
  answer& f(float v) {
    std::uint32_t bits;
    std::memcpy(&bits, &v, sizeof v);
    char buf[12];
    std::snprintf(buf, sizeof buf, " f%08lx", static_cast<unsigned long>(bits));
    text_ += buf;
    return *this;
  }
  answer& scalar(double v) { return d(v); }
  answer& scalar(float v) { return f(v); }
  answer& i(long long v) {
    text_ += " i" + std::to_string(v);
    return *this;
  }
  answer& s(const std::string& v) {
    text_ += " s";
    for (unsigned char c : v) {
      text_ += hex_digits[c >> 4];
      text_ += hex_digits[c & 15];
    }
    return *this;
  }
  template <class T> answer& q(const quaternion<T>& v) { return scalar(v.w).scalar(v.x).scalar(v.y).scalar(v.z); }
  template <class T> answer& v(const vec3<T>& x) { return scalar(x.x).scalar(x.y).scalar(x.z); }
  template <class T> answer& list(const std::vector<T>& xs) {
    for (T x : xs) scalar(x);
    return *this;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_ = "ok";
};

std::string failure(const error& e) { return std::string("err ") + to_string(e.code) + " " + std::to_string(e.position); }

template <class T> std::string reply(const result<T>& r, answer (*put)(const T&)) {
  return r ? put(*r).text() : failure(r.error());
}
answer put_q(const quatd& q) { return answer().q(q); }
answer put_v(const vec3d& v) { return answer().v(v); }
answer put_d(const double& x) { return answer().d(x); }

arc arc_of(const std::string& w) {
  if (w == "shortest") return arc::shortest;
  if (w == "longest") return arc::longest;
  if (w == "as_given") return arc::as_given;
  throw bad_request("unknown arc " + w);
}
notation notation_of(const std::string& w) {
  if (w == "sheet") return notation::sheet;
  if (w == "hamilton") return notation::hamilton;
  if (w == "array_wxyz") return notation::array_wxyz;
  throw bad_request("unknown notation " + w);
}
component_order order_of(const std::string& w) {
  if (w == "wxyz") return component_order::wxyz;
  if (w == "xyzw") return component_order::xyzw;
  throw bad_request("unknown order " + w);
}
template <class T> quaternion<T> load(const std::vector<T>& q, component_order order) {
  return order == component_order::xyzw ? quaternion<T>::from_xyzw(q[0], q[1], q[2], q[3])
                                        : quaternion<T>::from_wxyz(q[0], q[1], q[2], q[3]);
}

// Batch kernels (batch.hpp), float or double: <op>_f32 / <op>_f64 <order> i<n> <inputs...>
template <class T> std::string batch(const std::string& op, request& in) {
  const component_order order = order_of(in.word());
  const std::size_t n = static_cast<std::size_t>(in.i());
  if (op == "rotate_vectors") {  // one quaternion (in `order`), n vectors
    const auto q = in.list<T>(4);
    const auto v = in.list<T>(3 * n);
    std::vector<T> out(3 * n);
    rotate_vectors(load(q, order), v.data(), out.data(), n);
    return answer().list(out).text();
  }
  if (op == "rotate_vectors_each") {  // n quaternions, n vectors
    const auto q = in.list<T>(4 * n);
    const auto v = in.list<T>(3 * n);
    std::vector<T> out(3 * n);
    rotate_vectors(q.data(), v.data(), out.data(), n, order);
    return answer().list(out).text();
  }
  if (op == "multiply_pairs") {
    const auto a = in.list<T>(4 * n), b = in.list<T>(4 * n);
    std::vector<T> out(4 * n);
    multiply_pairs(a.data(), b.data(), out.data(), n, order);
    return answer().list(out).text();
  }
  if (op == "slerp_pairs") {  // one t for every pair
    const auto a = in.list<T>(4 * n), b = in.list<T>(4 * n);
    const T t = in.scalar<T>();
    std::vector<T> out(4 * n);
    slerp_pairs(a.data(), b.data(), t, out.data(), n, order);
    return answer().list(out).text();
  }
  if (op == "slerp_pairs_each") {  // one t per pair
    const auto a = in.list<T>(4 * n), b = in.list<T>(4 * n), t = in.list<T>(n);
    std::vector<T> out(4 * n);
    slerp_pairs(a.data(), b.data(), t.data(), out.data(), n, order);
    return answer().list(out).text();
  }
  if (op == "normalize") {
    const auto q = in.list<T>(4 * n);
    std::vector<T> out(4 * n);
    normalize(q.data(), out.data(), n, order);
    return answer().list(out).text();
  }
  if (op == "to_mat3") {
    const auto q = in.list<T>(4 * n);
    std::vector<T> out(9 * n);
    to_mat3(q.data(), out.data(), n, order);
    return answer().list(out).text();
  }
  if (op == "to_mat4") {
    const auto q = in.list<T>(4 * n);
    std::vector<T> out(16 * n);
    to_mat4(q.data(), out.data(), n, order);
    return answer().list(out).text();
  }
  throw bad_request("unknown batch operation " + op);
}

std::string evaluate(const std::string& line) {
  request in(line);
  const std::string op = in.word();

  // ---- algebra ----
  if (op == "multiply") {
    const quatd a = in.q<double>(), b = in.q<double>();
    return answer().q(a * b).text();
  }
  if (op == "add") {
    const quatd a = in.q<double>(), b = in.q<double>();
    return answer().q(a + b).text();
  }
  if (op == "subtract") {
    const quatd a = in.q<double>(), b = in.q<double>();
    return answer().q(a - b).text();
  }
  if (op == "scale") {
    const quatd a = in.q<double>();
    const double k = in.d();
    return answer().q(k * a).text();
  }
  if (op == "negate") return answer().q(-in.q<double>()).text();
  if (op == "divide") {
    const quatd a = in.q<double>();
    const double k = in.d();
    return answer().q(a / k).text();
  }
  if (op == "compose") {
    const quatd second = in.q<double>(), first = in.q<double>();
    return answer().q(compose(second, first)).text();
  }
  if (op == "squared_norm") return answer().d(squared_norm(in.q<double>())).text();
  if (op == "dot") {
    const quatd a = in.q<double>(), b = in.q<double>();
    return answer().d(dot(a, b)).text();
  }
  if (op == "norm") return answer().d(norm(in.q<double>())).text();
  if (op == "conjugate") return answer().q(conjugate(in.q<double>())).text();
  if (op == "canonical") return answer().q(canonical(in.q<double>())).text();
  if (op == "normalize") return reply(try_normalized(in.q<double>()), put_q);
  if (op == "inverse") return reply(try_inverse(in.q<double>()), put_q);

  // ---- rotation of vectors, axis–angle ----
  if (op == "rotate") {
    const quatd q = in.q<double>();
    return answer().v(rotate(q, in.v<double>())).text();
  }
  if (op == "rotate_sandwich") {
    const quatd q = in.q<double>();
    return answer().v(rotate_sandwich(q, in.v<double>())).text();
  }
  if (op == "from_axis_angle") {
    const vec3d axis = in.v<double>();
    return reply(try_from_axis_angle(axis, in.d()), put_q);
  }
  if (op == "to_axis_angle") {
    const axis_angle<double> aa = to_axis_angle(in.q<double>());
    return answer().v(aa.axis).d(aa.angle).text();
  }

  // ---- matrices ----
  if (op == "to_mat3") {
    const mat3d m = to_mat3(in.q<double>());
    answer a;
    for (double x : m.m) a.d(x);
    return a.text();
  }
  if (op == "to_mat4") {
    const mat4d m = to_mat4(in.q<double>());
    answer a;
    for (double x : m.m) a.d(x);
    return a.text();
  }
  if (op == "from_mat3") return reply(try_from_mat3(in.m3()), put_q);
  if (op == "from_mat3_tol") {
    const mat3d m = in.m3();
    return reply(try_from_mat3(m, in.d()), put_q);
  }
  if (op == "from_mat3_orthogonalized") return reply(try_from_mat3_orthogonalized(in.m3()), put_q);
  if (op == "from_mat4") {
    mat4d m;
    for (std::size_t k = 0; k < 16; ++k) m.m[k] = in.d();
    return reply(try_from_mat4(m), put_q);
  }
  if (op == "orthogonality_error") return answer().d(orthogonality_error(in.m3())).text();
  if (op == "determinant") return answer().d(determinant(in.m3())).text();

  // ---- interpolation ----
  if (op == "slerp" || op == "nlerp") {
    const quatd a = in.q<double>(), b = in.q<double>();
    const double t = in.d();
    const arc which = arc_of(in.word());
    return reply(op == "slerp" ? try_slerp(a, b, t, which) : try_nlerp(a, b, t, which), put_q);
  }

  if (op == "squad") {
    const quatd q1 = in.q<double>(), q2 = in.q<double>(), s1 = in.q<double>(), s2 = in.q<double>();
    return reply(try_squad(q1, q2, s1, s2, in.d()), put_q);
  }
  if (op == "squad_control_point") {
    const quatd prev = in.q<double>(), q = in.q<double>(), next = in.q<double>();
    return reply(try_squad_control_point(prev, q, next), put_q);
  }

  // ---- exp, log, pow, rotation vectors ----
  if (op == "exp") return reply(try_exp(in.q<double>()), put_q);
  if (op == "log") return reply(try_log(in.q<double>()), put_q);
  if (op == "pow") {
    const quatd q = in.q<double>();
    return reply(try_pow(q, in.d()), put_q);
  }
  if (op == "to_rotation_vector") return reply(try_to_rotation_vector(in.q<double>()), put_v);
  if (op == "from_rotation_vector") return reply(try_from_rotation_vector(in.v<double>()), put_q);

  // ---- Euler angles ----
  if (op == "from_euler") {
    const std::string seq = in.word();
    const std::array<double, 3> angles{in.d(), in.d(), in.d()};
    return reply(try_from_euler(angles, seq), put_q);
  }
  if (op == "to_euler") {
    const std::string seq = in.word();
    const auto r = try_to_euler(in.q<double>(), seq);
    if (!r) return failure(r.error());
    return answer().d(r->angles[0]).d(r->angles[1]).d(r->angles[2]).i(r->gimbal_lock ? 1 : 0).text();
  }

  // ---- geometry ----
  if (op == "angular_distance") {
    const quatd a = in.q<double>(), b = in.q<double>();
    return reply(try_angular_distance(a, b), put_d);
  }
  if (op == "from_two_vectors") {
    const vec3d a = in.v<double>(), b = in.v<double>();
    return reply(try_from_two_vectors(a, b), put_q);
  }

  if (op == "look_rotation") {  // look_rotation <forward> <up> <-z|+z>
    const vec3d forward = in.v<double>(), up = in.v<double>();
    const std::string axis = in.word();
    if (axis != "-z" && axis != "+z") throw bad_request("unknown forward axis " + axis);
    return reply(try_look_rotation(forward, up, axis == "-z" ? look_forward::negative_z : look_forward::positive_z), put_q);
  }
  if (op == "swing_twist") {
    const quatd q = in.q<double>();
    const auto r = try_decompose_swing_twist(q, in.v<double>());
    if (!r) return failure(r.error());
    return answer().q(r->swing).q(r->twist).text();
  }
  if (op == "angle") return answer().d(angle(in.q<double>())).text();
  if (op == "rotate_inverse") {
    const quatd q = in.q<double>();
    return answer().v(rotate_inverse(q, in.v<double>())).text();
  }
  if (op == "to_mat3_normalized") {
    const mat3d m = to_mat3_normalized(in.q<double>());
    answer a;
    for (double x : m.m) a.d(x);
    return a.text();
  }

  // ---- sets: mean <i n> <i weighted> <n quaternions> [<n weights>]; align_vectors likewise with vectors ----
  if (op == "mean") {
    const std::size_t n = static_cast<std::size_t>(in.i());
    const bool weighted = in.i() != 0;
    std::vector<quatd> q(n);
    for (auto& e : q) e = in.q<double>();
    const std::vector<double> w = weighted ? in.list<double>(n) : std::vector<double>{};
    return reply(try_mean(q.data(), weighted ? w.data() : nullptr, n), put_q);
  }
  if (op == "align_vectors") {
    const std::size_t n = static_cast<std::size_t>(in.i());
    const bool weighted = in.i() != 0;
    std::vector<vec3d> from(n), to(n);
    for (auto& e : from) e = in.v<double>();
    for (auto& e : to) e = in.v<double>();
    const std::vector<double> w = weighted ? in.list<double>(n) : std::vector<double>{};
    return reply(try_align_vectors(from.data(), to.data(), weighted ? w.data() : nullptr, n), put_q);
  }

  // ---- random rotations, integration ----
  if (op == "random_rotation") {
    const double u1 = in.d(), u2 = in.d(), u3 = in.d();
    return answer().q(random_rotation(u1, u2, u3)).text();
  }
  if (op == "integrate" || op == "angular_velocity") {  // ... <dt> <body|world>
    const quatd q = in.q<double>();
    if (op == "integrate") {
      const vec3d omega = in.v<double>();
      const double dt = in.d();
      const std::string frame = in.word();
      return reply(try_integrate(q, omega, dt, frame == "body" ? velocity_frame::body : velocity_frame::world), put_q);
    }
    const quatd q1 = in.q<double>();
    const double dt = in.d();
    const std::string frame = in.word();
    return reply(try_angular_velocity(q, q1, dt, frame == "body" ? velocity_frame::body : velocity_frame::world), put_v);
  }

  // ---- text ----
  if (op == "format") {  // format <q> <notation> i<digits>, digits 0 = shortest round trip
    const quatd q = in.q<double>();
    const notation n = notation_of(in.word());
    const long long digits = in.i();
    return answer().s(digits > 0 ? format(q, n, static_cast<int>(digits)) : format(q, n)).text();
  }
  if (op == "parse") return reply(try_parse_quaternion<double>(in.s()), put_q);

  // ---- batch kernels ----
  const std::size_t us = op.rfind('_');
  if (us != std::string::npos) {
    const std::string base = op.substr(0, us), type = op.substr(us + 1);
    if (type == "f64") return batch<double>(base, in);
    if (type == "f32") return batch<float>(base, in);
  }
  throw bad_request("unknown operation " + op);
}

}  // namespace

int main() {
  std::ios::sync_with_stdio(false);
  std::string line;
  int status = 0;
  while (std::getline(std::cin, line)) {
    if (line.empty()) continue;
    try {
      std::cout << evaluate(line) << '\n';
    } catch (const std::exception& e) {  // a malformed request: a bug in the test, say so and go on
      std::cout << "bad " << e.what() << '\n';
      status = 2;
    }
  }
  std::cout.flush();
  return status;
}
