#include "axi.h"

#include <algorithm>

namespace vp {

AxiExtension axi_attributes(const tlm::tlm_generic_payload& gp, unsigned bus_bytes) {
  if (const auto* ext = gp.get_extension<AxiExtension>()) return *ext;
  return incr_attributes(gp.get_address(), gp.get_data_length(), bus_bytes);
}

AxiExtension incr_attributes(uint64_t address, unsigned length, unsigned bus_bytes) {
  AxiExtension a;
  unsigned size = 0;
  while ((2u << size) <= bus_bytes) ++size;
  a.size = static_cast<uint8_t>(size);
  const unsigned beats = data_beats(address, length, bus_bytes);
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
  split_incr_burst(address, bytes, beat_bytes, max_beats, pieces);
  return pieces;
}

void split_incr_burst(uint64_t address, unsigned bytes, unsigned beat_bytes, unsigned max_beats,
                      std::vector<BurstPiece>& pieces) {
  // Counted in bytes left, not up to an end address, so that a burst at the
  // top of the 64-bit space cannot wrap into an endless loop.
  pieces.clear();
  uint64_t at = address;
  uint64_t left = bytes;
  while (left > 0) {
    const uint64_t to_page_end = 4096 - at % 4096;
    // The burst's beats are aligned to beat_bytes; the first may be partial.
    const uint64_t to_beat_limit = uint64_t{max_beats} * beat_bytes - at % beat_bytes;
    const uint64_t piece = std::min({left, to_page_end, to_beat_limit});
    pieces.push_back(BurstPiece{at, static_cast<unsigned>(piece)});
    at += piece;
    left -= piece;
  }
}

}  // namespace vp
