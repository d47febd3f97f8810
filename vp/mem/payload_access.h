// Moving a generic payload's data to and from a memory's storage, shared by
// every memory model: byte enables, streaming width and debug access follow
// IEEE 1666-2011 (14.13-14.15, 11.3).
#pragma once

#include <systemc>
#include <tlm>

#include "host_memory.h"

namespace vp {

// Reads or writes the payload's data at its address (an offset into
// `storage`), honouring byte enables and a streaming width shorter than the
// data. Returns false, touching nothing, if the access is out of range.
bool apply_payload(HostMemory& storage, tlm::tlm_generic_payload& gp);

// transport_dbg: copies up to the payload's length from or to `storage` with
// no time, sets the response status, returns the bytes moved.
unsigned debug_transport(HostMemory& storage, tlm::tlm_generic_payload& gp);

// get_direct_mem_ptr of a memory model: the whole of `storage`, read and write,
// at the latencies DMI users are told (the model's unloaded ones). Returns true.
bool grant_dmi(HostMemory& storage, tlm::tlm_dmi& dmi, const sc_core::sc_time& read_latency,
               const sc_core::sc_time& write_latency);

}  // namespace vp
