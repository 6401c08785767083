// Must NOT compile: a malformed convention string in a constant expression
// (tests/compile/CMakeLists.txt, compile.euler_parse_rejects_invalid).
#include <quatkit/euler.hpp>

constexpr quatkit::euler_convention convention = quatkit::euler_convention::parse("ZZY");  // Z twice in a row

int main() { return static_cast<int>(convention.axes); }
