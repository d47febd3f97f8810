#include "axi.h"

#include <algorithm>

namespace vp {

AxiExtension axi_attributes(const tlm::tlm_generic_payload& gp, unsigned bus_bytes) {
  if (const auto* ext = gp.get_extension<AxiExtension>()) return *ext;
  AxiExtension a;
  unsigned size = 0;
  while ((2u << size) <= bus_bytes) ++size;
  a.size = static_cast<uint8_t>(size);
  const unsigned beats = data_beats(gp.get_address(), gp.get_data_length(), bus_bytes);
  a.len = static_cast<uint16_t>(beats ? beats - 1 : 0);
  return a;
}

unsigned data_beats(uint64_t address, unsigned bytes, unsigned bus_bytes) {
  if (bytes == 0) return 0;
  const uint64_t first = address / bus_bytes, last = (address + bytes - 1) / bus_bytes;
  return static_cast<unsigned>(last - first + 1);
}

std::vector<BurstPiece> split_incr_burst(uint64_t address, unsigned bytes, unsigned beat_bytes,
                                         unsigned max_beats) {
  std::vector<BurstPiece> pieces;
  uint64_t at = address;
  const uint64_t end = address + bytes;
  while (at < end) {
    const uint64_t page_end = (at / 4096 + 1) * 4096;
    // The burst's beats are aligned to beat_bytes; the first may be partial.
    const uint64_t beat_limit = (at / beat_bytes + max_beats) * beat_bytes;
    const uint64_t piece_end = std::min({end, page_end, beat_limit});
    pieces.push_back(BurstPiece{at, static_cast<unsigned>(piece_end - at)});
    at = piece_end;
  }
  return pieces;
}

}  // namespace vp
