// Reading a TUM trajectory file (trajectory.tum, groundtruth.tum) in tests.
#pragma once

#include <Eigen/Geometry>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/process.h"

namespace test {

// A TUM trajectory line: its timestamp text, translation, quaternion x y z w.
struct TumPose {
  std::string stamp;
  Eigen::Vector3d t;
  Eigen::Quaterniond q;
  std::string text;  // the line after the timestamp
};

inline std::vector<TumPose> read_tum(const std::string& path) {
  std::vector<TumPose> out;
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    TumPose p;
    double x, y, z, w;
    fields >> p.stamp >> p.t.x() >> p.t.y() >> p.t.z() >> x >> y >> z >> w;
    p.q = Eigen::Quaterniond(w, x, y, z);
    p.text = line.substr(p.stamp.size());
    out.push_back(p);
  }
  return out;
}

}  // namespace test
