// Simulation control (regs.h): a write to EXIT ends the run with the written
// value as the firmware's exit code; MAPPING and PARAM tell the firmware the
// scenario's software settings, PLATFORM the camera's geometry and the
// memory it may use; the REPORT registers hand a result list to
// the platform, FRAME_DONE the end of a frame's processing.
#pragma once

#include <array>
#include <functional>
#include <string>

#include "regs.h"
#include "vp/bus/device.h"

namespace vp {

class SimControl : public Device {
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
  struct Stage {
    uint32_t stage, frame;
    sc_core::sc_time begin, end;
  };
  std::function<void(int exit_code)> on_exit;
  // Each takes what the firmware hands over; returns why it cannot (empty: taken).
  std::function<std::string(const Report&)> on_report;
  std::function<std::string(const FrameDone&)> on_frame_done;
  std::function<std::string(const Stage&)> on_stage;

  // `platform`: the PLATFORM registers' values, SIMCTRL_PLATFORM_* order.
  SimControl(sc_core::sc_module_name name, const Services& services, uint32_t mapping,
             const std::array<uint32_t, SIMCTRL_PARAMS>& params,
             const std::array<uint32_t, SIMCTRL_PLATFORMS>& platform);

 private:
  std::array<sc_core::sc_time, SIMCTRL_STAGES> stage_begin_{};
  std::array<bool, SIMCTRL_STAGES> stage_open_{};
};

}  // namespace vp
