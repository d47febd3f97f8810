// The CPU's cache as a timing model: tags only, no data. Set-associative,
// write-back, write-allocate, least-recently-used replacement. The data stays
// in the DDR's storage (the CPU reaches it through DMI), so a dump or a DMA
// always sees what the firmware wrote; what this model decides is which
// accesses miss and so which line fills and write-backs go over the bus.
#pragma once

#include <cstdint>
#include <vector>

namespace vp {

class CacheModel {
 public:
  struct Outcome {
    bool hit = true;
    bool writeback = false;       // a dirty line was evicted: write it back first
    uint64_t writeback_line = 0;  // its address
    uint64_t fill_line = 0;       // on a miss: the line to read
  };

  // `size_bytes`, `ways` and `line_bytes` are powers of two, ways x line <= size.
  CacheModel(uint64_t size_bytes, unsigned ways, unsigned line_bytes);

  // One access to the line holding `address`. A miss allocates the line
  // (dirty if `write`) in place of the set's least recently used way.
  Outcome access(uint64_t address, bool write);

  uint64_t line_address(uint64_t address) const { return address & ~line_mask_; }
  unsigned line_bytes() const { return static_cast<unsigned>(line_mask_ + 1); }
  uint64_t sets() const { return sets_; }
  uint64_t hits() const { return hits_; }
  uint64_t misses() const { return misses_; }
  uint64_t writebacks() const { return writebacks_; }

 private:
  struct Way {
    uint64_t tag = 0;
    uint64_t last_use = 0;  // 0: invalid
    bool dirty = false;
  };
  uint64_t line_mask_;
  unsigned line_shift_;
  uint64_t sets_;
  unsigned set_bits_;
  unsigned ways_;
  std::vector<Way> ways_storage_;  // sets_ x ways_
  uint64_t use_clock_ = 0;
  uint64_t hits_ = 0, misses_ = 0, writebacks_ = 0;
};

}  // namespace vp
