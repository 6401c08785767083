// Reads tests/core/reference/motion_scipy.txt, the scipy 1.10 reference for
// the keyframe track and the C² rotation spline (written by
// tests/core/reference/make_motion_reference.py).  Plain whitespace-separated
// records, `case <name> <keys> <queries>` … `end`.
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#ifndef QUATKIT_MOTION_REFERENCE
#error "QUATKIT_MOTION_REFERENCE must name tests/core/reference/motion_scipy.txt (see tests/core/CMakeLists.txt)"
#endif

namespace quatkit_test {

struct motion_case {
  std::string name;
  std::vector<double> times, keys;  // keys: w x y z per key
  std::vector<double> query_times, slerp, spline_rotation, spline_velocity, spline_acceleration;
};

inline std::vector<motion_case> read_motion_reference() {
  std::ifstream file(QUATKIT_MOTION_REFERENCE);
  std::vector<motion_case> cases;
  std::string line;
  while (std::getline(file, line)) {
    std::istringstream in(line);
    std::string word;
    in >> word;
    if (word.empty() || word[0] == '#') continue;
    if (word == "case") {
      cases.emplace_back();
      in >> cases.back().name;
      continue;
    }
    if (word == "end" || cases.empty()) continue;
    motion_case& c = cases.back();
    std::vector<double>* target = word == "times"                 ? &c.times
                                  : word == "keys"                ? &c.keys
                                  : word == "query_times"         ? &c.query_times
                                  : word == "slerp"               ? &c.slerp
                                  : word == "spline_rotation"     ? &c.spline_rotation
                                  : word == "spline_velocity"     ? &c.spline_velocity
                                  : word == "spline_acceleration" ? &c.spline_acceleration
                                                                  : nullptr;
    if (target == nullptr) continue;
    double v = 0;
    while (in >> v) target->push_back(v);
  }
  return cases;
}

}  // namespace quatkit_test
