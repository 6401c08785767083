// embind: the parts of the API where marshalling cost does not matter and
// embind's types help — strings (format / parse), Euler conventions, error
// names.  Returned structs are value_objects: copied into plain JS objects,
// so nothing ever needs delete().
#include <emscripten/bind.h>

#include <string>

#include <quatkit/euler.hpp>
#include <quatkit/text.hpp>

namespace {

struct quaternion_text_result {  // parse: ok + value, or the error
  bool ok = false;
  double w = 1, x = 0, y = 0, z = 0;
  std::string message;
  int position = 0;
};

std::string format_quaternion(double w, double x, double y, double z, int notation, int digits) {
  const auto q = quatkit::quatd::from_wxyz(w, x, y, z);
  const auto n = static_cast<quatkit::notation>(notation);
  return digits > 0 ? quatkit::format(q, n, digits) : quatkit::format(q, n);
}

quaternion_text_result parse_quaternion(const std::string& text) {
  quaternion_text_result r;
  const auto parsed = quatkit::try_parse_quaternion<double>(text);
  if (parsed) {
    r.ok = true;
    r.w = parsed->w;
    r.x = parsed->x;
    r.y = parsed->y;
    r.z = parsed->z;
  } else {
    r.message = parsed.error().message;
    r.position = static_cast<int>(parsed.error().position);
  }
  return r;
}

}  // namespace

EMSCRIPTEN_BINDINGS(quatkit) {
  using namespace emscripten;
  value_object<quaternion_text_result>("QuaternionTextResult")
      .field("ok", &quaternion_text_result::ok)
      .field("w", &quaternion_text_result::w)
      .field("x", &quaternion_text_result::x)
      .field("y", &quaternion_text_result::y)
      .field("z", &quaternion_text_result::z)
      .field("message", &quaternion_text_result::message)
      .field("position", &quaternion_text_result::position);
  function("formatQuaternion", &format_quaternion);
  function("parseQuaternion", &parse_quaternion);
}
