// Simulation control (regs.h): a write to EXIT ends the run with the written
// value as the firmware's exit code; MAPPING and PARAM tell the firmware the
// scenario's software settings; the REPORT registers hand a result list to
// the platform, FRAME_DONE the end of a frame's processing.
#pragma once

#include <tlm_utils/simple_target_socket.h>

#include <array>
#include <functional>
#include <string>
#include <systemc>
#include <tlm>

#include "regs.h"

namespace vp {

class SimControl : public sc_core::sc_module {
 public:
  struct Report {
    uint32_t kind, frame, address, count;
    sc_core::sc_time at;  // the firmware's time of the commit
  };
  struct FrameDone {
    uint32_t frame, matches;
    bool processed;
    sc_core::sc_time at;
  };
  tlm_utils::simple_target_socket<SimControl> socket;
  std::function<void(int exit_code)> on_exit;
  // Each takes what the firmware hands over; returns why it cannot (empty: taken).
  std::function<std::string(const Report&)> on_report;
  std::function<std::string(const FrameDone&)> on_frame_done;

  SimControl(sc_core::sc_module_name name, uint32_t mapping,
             const std::array<uint32_t, SIMCTRL_PARAMS>& params);

 private:
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
  uint32_t mapping_;
  std::array<uint32_t, SIMCTRL_PARAMS> params_;
  uint32_t frame_ = 0, address_ = 0, count_ = 0;
  uint32_t done_frame_ = 0, matches_ = 0;
};

}  // namespace vp
