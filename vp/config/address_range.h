// Address ranges [base, base + size) with arithmetic that never wraps: every
// validator and splitter computes an end through here, so a base near 2^64
// is an error, not an end of 0 that would pass checks and then hang a run.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "vp/config/units.h"

namespace vp {

struct AddressRange {
  uint64_t base = 0, size = 0;

  // One past the last byte; nullopt when base + size passes 2^64.
  std::optional<uint64_t> end() const {
    if (size > UINT64_MAX - base) return std::nullopt;
    return base + size;
  }
  // The range exists and ends at or below `limit`.
  bool ends_by(uint64_t limit) const {
    const auto e = end();
    return e && *e <= limit;
  }
  // The range exists and lies within `outer` (which must exist too).
  bool inside(const AddressRange& outer) const {
    const auto e = end(), outer_end = outer.end();
    return e && outer_end && base >= outer.base && *e <= *outer_end;
  }
  // "[0x00100000, 0x00200000)", or "[base, base + size past 2^64)".
  std::string text() const {
    const auto e = end();
    return "[" + format_hex(base) + ", " +
           (e ? format_hex(*e) : format_hex(base) + " + " + format_hex(size) + " past 2^64") + ")";
  }
};

}  // namespace vp
