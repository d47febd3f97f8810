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
// Memory grows with the samples: for figures bounded by the run's frames.
class ExactHistogram {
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

// Streaming, in bounded memory (HDR-histogram style log-linear buckets), for
// figures with a sample per bus transaction: values below 256 are counted
// exactly; above, each power of two is split into 128 equal buckets. A
// percentile (nearest rank) is the middle of the bucket holding that rank,
// within kPercentileRelativeError of the exact sample (half a bucket over
// its lower edge: 2^(k-1) / (128 * 2^k) = 1/256), and within [min, max].
// count, min, max and mean are exact. At most 7,424 buckets (58 KiB).
class Histogram {
 public:
  static constexpr double kPercentileRelativeError = 1.0 / 256.0;

  void add(uint64_t sample);
  uint64_t count() const { return count_; }
  uint64_t percentile(double p) const;
  uint64_t max() const { return count_ ? max_ : 0; }
  uint64_t min() const { return count_ ? min_ : 0; }
  double mean() const;

  // The bucket of a value, and the values a bucket holds: [low, low + width).
  static size_t bucket_of(uint64_t value);
  static uint64_t bucket_low(size_t bucket);
  static uint64_t bucket_width(size_t bucket);

 private:
  std::vector<uint64_t> buckets_;
  uint64_t count_ = 0;
  uint64_t min_ = UINT64_MAX, max_ = 0;
  long double sum_ = 0;  // exact below 2^64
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
