#include "stats.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace vp {

void ExactHistogram::sort() const {
  if (!sorted_) {
    std::sort(samples_.begin(), samples_.end());
    sorted_ = true;
  }
}

uint64_t ExactHistogram::percentile(double p) const {
  if (samples_.empty()) return 0;
  sort();
  const double n = static_cast<double>(samples_.size());
  size_t rank = static_cast<size_t>(std::ceil(p / 100.0 * n));
  rank = std::clamp<size_t>(rank, 1, samples_.size());
  return samples_[rank - 1];
}

uint64_t ExactHistogram::max() const {
  if (samples_.empty()) return 0;
  sort();
  return samples_.back();
}

uint64_t ExactHistogram::min() const {
  if (samples_.empty()) return 0;
  sort();
  return samples_.front();
}

double ExactHistogram::mean() const {
  if (samples_.empty()) return 0.0;
  long double sum = 0;
  for (uint64_t s : samples_) sum += static_cast<long double>(s);
  return static_cast<double>(sum / static_cast<long double>(samples_.size()));
}

namespace {
constexpr unsigned kExactBits = 8;                      // values below 256 exactly
constexpr uint64_t kExact = uint64_t{1} << kExactBits;  // 256
constexpr uint64_t kSubBuckets = kExact / 2;            // 128 per power of two above
unsigned bit_width(uint64_t v) {
  unsigned n = 0;
  while (v) ++n, v >>= 1;
  return n;
}
}  // namespace

size_t Histogram::bucket_of(uint64_t value) {
  if (value < kExact) return static_cast<size_t>(value);
  const unsigned shift = bit_width(value) - kExactBits;  // 1 for [256, 512)
  return static_cast<size_t>(kExact + (shift - 1) * kSubBuckets + ((value >> shift) - kSubBuckets));
}

uint64_t Histogram::bucket_low(size_t bucket) {
  if (bucket < kExact) return bucket;
  const uint64_t above = bucket - kExact;
  const unsigned shift = static_cast<unsigned>(above / kSubBuckets) + 1;
  return (kSubBuckets + above % kSubBuckets) << shift;
}

uint64_t Histogram::bucket_width(size_t bucket) {
  if (bucket < kExact) return 1;
  return uint64_t{1} << ((bucket - kExact) / kSubBuckets + 1);
}

void Histogram::add(uint64_t sample) {
  const size_t b = bucket_of(sample);
  if (b >= buckets_.size()) buckets_.resize(b + 1, 0);
  ++buckets_[b];
  ++count_;
  min_ = std::min(min_, sample);
  max_ = std::max(max_, sample);
  sum_ += static_cast<long double>(sample);
}

uint64_t Histogram::percentile(double p) const {
  if (count_ == 0) return 0;
  const double n = static_cast<double>(count_);
  uint64_t rank = static_cast<uint64_t>(std::ceil(p / 100.0 * n));
  rank = std::clamp<uint64_t>(rank, 1, count_);
  uint64_t seen = 0;
  for (size_t b = 0; b < buckets_.size(); ++b) {
    seen += buckets_[b];
    if (seen >= rank) {
      const uint64_t middle = bucket_low(b) + bucket_width(b) / 2;
      return std::clamp(middle, min_, max_);
    }
  }
  return max_;
}

double Histogram::mean() const {
  return count_ ? static_cast<double>(sum_ / static_cast<long double>(count_)) : 0.0;
}

void StatsRegistry::claim(const std::string& path) {
  if (counters_.count(path) || histograms_.count(path) || values_.count(path)) {
    throw std::logic_error("statistic '" + path + "' registered twice");
  }
}

Counter& StatsRegistry::counter(const std::string& path) {
  claim(path);
  return *(counters_[path] = std::make_unique<Counter>());
}

Histogram& StatsRegistry::histogram(const std::string& path, double scale) {
  claim(path);
  auto& slot = histograms_[path];
  slot = {std::make_unique<Histogram>(), scale};
  return *slot.first;
}

void StatsRegistry::value(const std::string& path, std::function<nlohmann::json()> compute) {
  claim(path);
  values_[path] = std::move(compute);
}

namespace {
nlohmann::json::json_pointer pointer(const std::string& dotted) {
  std::string p = "/" + dotted;
  std::replace(p.begin(), p.end(), '.', '/');
  return nlohmann::json::json_pointer(p);
}
}  // namespace

nlohmann::json StatsRegistry::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [path, c] : counters_) out[pointer(path)] = c->value();
  for (const auto& [path, h] : histograms_) {
    const Histogram& hist = *h.first;
    const double scale = h.second;
    nlohmann::json j;
    j["count"] = hist.count();
    if (hist.count() == 0) {
      for (const char* k : {"mean", "min", "p50", "p99", "max"}) j[k] = nullptr;
    } else {
      j["mean"] = hist.mean() * scale;
      j["min"] = static_cast<double>(hist.min()) * scale;
      j["p50"] = static_cast<double>(hist.percentile(50)) * scale;
      j["p99"] = static_cast<double>(hist.percentile(99)) * scale;
      j["max"] = static_cast<double>(hist.max()) * scale;
    }
    j["percentile_relative_error"] = Histogram::kPercentileRelativeError;
    out[pointer(path)] = j;
  }
  for (const auto& [path, fn] : values_) out[pointer(path)] = fn();
  return out;
}

double megabytes_per_second(uint64_t bytes, double seconds) {
  return seconds > 0 ? static_cast<double>(bytes) / seconds / 1e6 : 0.0;
}

}  // namespace vp
