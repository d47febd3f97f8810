#include "register_info.h"

namespace vp {

const char* to_string(RegisterAccess a) {
  switch (a) {
    case RegisterAccess::RW:
      return "RW";
    case RegisterAccess::WO:
      return "WO";
    case RegisterAccess::RO:
      return "RO";
    case RegisterAccess::W1C:
      return "W1C";
    case RegisterAccess::RC:
      return "RC";
  }
  return "?";
}

namespace {
std::string hex(uint32_t v, int digits) {
  static const char* const x = "0123456789ABCDEF";
  std::string s = "0x";
  for (int d = digits - 1; d >= 0; --d) s += x[(v >> (4 * d)) & 0xF];
  return s;
}
}  // namespace

std::string markdown_table(const RegisterInfo* table, size_t entries) {
  std::string md =
      "| register | offset | access | reset | mask | meaning |\n|---|---|---|---|---|---|\n";
  for (size_t e = 0; e < entries; ++e) {
    const RegisterInfo& r = table[e];
    const std::string name = r.count > 1 ? std::string(r.name) + "[" + std::to_string(r.count) + "]"
                                         : std::string(r.name);
    const std::string offset =
        r.count > 1 ? hex(r.offset, 3) + " + " + hex(r.stride, 2) + " n" : hex(r.offset, 3);
    const bool masked = r.access != RegisterAccess::RO;
    md += "| `" + name + "` | " + offset + " | " + to_string(r.access) + " | " + hex(r.reset, 8) +
          " | " + (masked ? hex(r.mask, 8) : std::string("-")) + " | " + r.meaning + " |\n";
  }
  return md;
}

}  // namespace vp
