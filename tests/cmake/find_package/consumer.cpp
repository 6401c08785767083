// A consumer of the installed package: uses the umbrella header and checks
// one truth of the reference sheet so a broken install cannot pass.
#include <quatkit/quatkit.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace quatkit;
  const quatd q = from_axis_angle(vec3d{0, 0, 1}, std::acos(-1.0) / 2);  // 90° about z
  const vec3d v = rotate(q, vec3d{1, 0, 0});
  const bool ok = std::fabs(v.x) < 1e-15 && std::fabs(v.y - 1) < 1e-15 && std::fabs(v.z) < 1e-15;
  std::printf("quatkit consumer: rotate((1,0,0)) = (%g, %g, %g) %s\n", v.x, v.y, v.z, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
