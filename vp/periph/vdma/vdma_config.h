// The AXI VDMA (scenario section platform.vdma).
// The struct's member initialisers are the defaults; bind() declares each key.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vp/config/binder.h"
#include "vp/config/units.h"

namespace vp {

// The AXI VDMA's write channel (S2MM): camera stream -> frame buffers in DDR.
struct VdmaConfig {
  bool enabled = false;
  std::string port = "hp0";       // the bus port its AXI master drives
  ByteSize line_buffer{4096};     // stream FIFO (C_S2MM_LINEBUFFER_DEPTH 512 x 64 bit)
  uint64_t max_burst_beats = 16;  // C_S2MM_MAX_BURST_LENGTH
  uint64_t outstanding = 8;       // writes in flight at most
  // A frame whose geometry is not the one programmed (PG020's SOF early/late,
  // EOL early/late) ends the run, naming both sizes; false: only VDMASR's
  // error bits and ErrIrq, as the hardware.
  bool stop_on_geometry_error = true;
};

// A second AXI VDMA for an RGB-D camera's depth stream (platform.depth_vdma):
// the same engine on its own port (HP1 by default), with its own bandwidth.
struct DepthVdmaConfig : VdmaConfig {
  DepthVdmaConfig() { port = "hp1"; }
};

namespace config {
void bind(Binder& b, VdmaConfig& c);
void bind(Binder& b, DepthVdmaConfig& c);
}  // namespace config

}  // namespace vp
