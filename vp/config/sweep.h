// A scenario's `sweep:` section and the points it stands for:
//
//   sweep:
//     grid:                      # the cartesian product of these lists
//       traffic.generators.0.rate: [0 MB/s, 400 MB/s, 800 MB/s]
//       platform.bus.arbitration: [round_robin, fixed_priority]
//     zip:                       # varied together, one value of each per step
//       camera.pclk_hz: [25 MHz, 50 MHz]
//       camera.fps: [30, 60]
//     metrics: [frames.fps, frames.latency_ms.p50]   # sweep.csv's columns
//
// A point is one value of every key; each becomes `--set key=value`. The
// keys themselves are checked when each point is loaded as a scenario.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}

namespace vp::config {

struct SweepAxis {
  std::string key;
  std::vector<std::string> values;  // each as `--set` takes it (flow YAML)
};

struct SweepSpec {
  std::vector<SweepAxis> grid;
  std::vector<SweepAxis> zip;  // all the same length
  std::vector<std::string> metrics;
  bool empty() const { return grid.empty() && zip.empty(); }
  // The keys in sweep.csv's order: the grid's, then the zip's.
  std::vector<std::string> keys() const;
};

struct SweepPoint {
  std::string name;  // a directory name: key=value pairs, keys as short as stays unique
  std::vector<std::pair<std::string, std::string>> values;  // key, value (flow YAML)
  std::vector<std::string> overrides() const;               // "key=value" for --set
};

// Reads the section; each problem is "FILE:LINE:COL: sweep.PATH: what" in `problems`.
SweepSpec parse_sweep(const YAML::Node& node, const std::string& file,
                      std::vector<std::string>& problems);

// `KEY=V1,V2,...` from the command line (`--grid`, `--zip`): values split at
// commas outside brackets and quotes. Throws std::invalid_argument naming the option.
SweepAxis parse_axis(const std::string& option, const std::string& text);

// Every point: the grid's product (its last key varying fastest), each with
// every step of the zip. Throws std::invalid_argument for zip lists of
// different lengths, a key swept twice, or a value listed twice for a key.
std::vector<SweepPoint> expand(const SweepSpec& spec);

}  // namespace vp::config
