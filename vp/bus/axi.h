// AXI attributes of a transaction, carried in one generic-payload extension
// (IEEE 1666 TLM-2.0 ignorable extension: a target that does not know it
// still sees a valid payload). Burst arithmetic follows the AXI3/AXI4
// specification (ARM IHI 0022): beats of 2^size bytes, INCR / WRAP / FIXED.
#pragma once

#include <cstdint>
#include <systemc>
#include <tlm>

namespace vp {

enum class AxiBurst : uint8_t { Fixed = 0, Incr = 1, Wrap = 2 };
enum class AxiLock : uint8_t { Normal = 0, Exclusive = 1, Locked = 2 };

struct AxiExtension : tlm::tlm_extension<AxiExtension> {
  uint32_t id = 0;
  AxiBurst burst = AxiBurst::Incr;
  uint16_t len = 0;   // AxLEN: beats - 1
  uint8_t size = 3;   // AxSIZE: log2(bytes per beat)
  uint8_t qos = 0;    // AxQOS: 0 (lowest) .. 15
  uint8_t cache = 0;  // AxCACHE
  uint8_t prot = 0;   // AxPROT
  AxiLock lock = AxiLock::Normal;

  unsigned beats() const { return static_cast<unsigned>(len) + 1; }
  unsigned beat_bytes() const { return 1u << size; }

  tlm::tlm_extension_base* clone() const override { return new AxiExtension(*this); }
  void copy_from(const tlm::tlm_extension_base& other) override {
    *this = static_cast<const AxiExtension&>(other);
  }
};

// The payload's AXI attributes, or those an AXI master would give it: INCR,
// beats of `bus_bytes`, as many beats as the length needs, QoS 0.
AxiExtension axi_attributes(const tlm::tlm_generic_payload& gp, unsigned bus_bytes);
// Those an AXI master on a `bus_bytes` port gives an access of `length` bytes at `address`.
AxiExtension incr_attributes(uint64_t address, unsigned length, unsigned bus_bytes);

// A piece of a transaction after splitting: [address, address + bytes).
struct BurstPiece {
  uint64_t address;
  unsigned bytes;
};

// Splits an INCR access of `bytes` at `address` so that no piece crosses a
// 4 KiB boundary or has more than `max_beats` beats of `beat_bytes` (AXI
// forbids the first; AXI3 limits INCR bursts to 16 beats). Pieces are in
// address order and cover the access exactly.
std::vector<BurstPiece> split_incr_burst(uint64_t address, unsigned bytes, unsigned beat_bytes,
                                         unsigned max_beats);
// The same into `pieces` (cleared first): a caller's reused vector, no
// allocation per transaction.
void split_incr_burst(uint64_t address, unsigned bytes, unsigned beat_bytes, unsigned max_beats,
                      std::vector<BurstPiece>& pieces);

// Data beats an access of `bytes` at `address` needs on a bus of
// `bus_bytes`: an unaligned start costs a partial first beat.
unsigned data_beats(uint64_t address, unsigned bytes, unsigned bus_bytes);

}  // namespace vp
