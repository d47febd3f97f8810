// The statistics registry: every simulated figure in metrics.json is
// registered here by the component that measures it, under a dotted path
// ("bus.masters.cpu.bytes"). Host-dependent figures are not registered here;
// the run adds them under "host" itself.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vp {

class Counter {
 public:
  void add(uint64_t n = 1) { value_ += n; }
  uint64_t value() const { return value_; }

 private:
  uint64_t value_ = 0;
};

// Keeps every sample, so percentiles are exact (nearest-rank: the p-th
// percentile is the smallest sample with at least p% of samples <= it).
class Histogram {
 public:
  void add(uint64_t sample) {
    samples_.push_back(sample);
    sorted_ = false;
  }
  size_t count() const { return samples_.size(); }
  uint64_t percentile(double p) const;
  uint64_t max() const;
  uint64_t min() const;
  double mean() const;

 private:
  void sort() const;
  mutable std::vector<uint64_t> samples_;
  mutable bool sorted_ = true;
};

class StatsRegistry {
 public:
  Counter& counter(const std::string& path);
  // Samples are integers in the histogram's native unit; `scale` converts
  // them to the unit in the path's name (ps samples, "latency_ns": 1e-3).
  Histogram& histogram(const std::string& path, double scale = 1.0);
  // A figure computed when metrics are written (rates, ratios, constants).
  void value(const std::string& path, std::function<nlohmann::json()> compute);

  // All figures as nested JSON objects, keys sorted: deterministic output.
  nlohmann::json to_json() const;

 private:
  void claim(const std::string& path);
  std::map<std::string, std::unique_ptr<Counter>> counters_;
  std::map<std::string, std::pair<std::unique_ptr<Histogram>, double>> histograms_;
  std::map<std::string, std::function<nlohmann::json()>> values_;
};

// Bytes per simulated second in MB/s (10^6 bytes per second); 0 over no time.
double megabytes_per_second(uint64_t bytes, double seconds);

}  // namespace vp
