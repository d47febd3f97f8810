#include "cache_model.h"

namespace vp {

namespace {
unsigned log2_of(uint64_t v) {
  unsigned n = 0;
  while ((uint64_t{1} << n) < v) ++n;
  return n;
}
}  // namespace

CacheModel::CacheModel(uint64_t size_bytes, unsigned ways, unsigned line_bytes)
    : line_mask_(line_bytes - 1u),
      line_shift_(log2_of(line_bytes)),
      sets_(size_bytes / (uint64_t{ways} * line_bytes)),
      set_bits_(log2_of(sets_)),
      ways_(ways),
      ways_storage_(sets_ * ways) {}

CacheModel::Outcome CacheModel::access(uint64_t address, bool write) {
  const uint64_t line = address >> line_shift_;
  const uint64_t set = line & (sets_ - 1);
  const uint64_t tag = line >> set_bits_;
  Way* const first = &ways_storage_[set * ways_];
  ++use_clock_;
  Way* victim = first;
  for (Way* w = first; w != first + ways_; ++w) {
    if (w->last_use != 0 && w->tag == tag) {
      w->last_use = use_clock_;
      w->dirty = w->dirty || write;
      ++hits_;
      return Outcome{};
    }
    if (w->last_use < victim->last_use) victim = w;  // invalid ways (0) go first
  }
  ++misses_;
  Outcome out;
  out.hit = false;
  out.fill_line = line << line_shift_;
  if (victim->last_use != 0 && victim->dirty) {
    out.writeback = true;
    out.writeback_line = ((victim->tag << set_bits_) | set) << line_shift_;
    ++writebacks_;
  }
  *victim = Way{tag, use_clock_, write};
  return out;
}

}  // namespace vp
