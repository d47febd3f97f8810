#include "simctrl.h"

#include <cstring>
#include <exception>

#include "vp/bus/error_reason.h"

namespace vp {

SimControl::SimControl(sc_core::sc_module_name name, uint32_t mapping,
                       const std::array<uint32_t, SIMCTRL_PARAMS>& params)
    : sc_module(name), socket("socket"), mapping_(mapping), params_(params) {
  socket.register_b_transport(this, &SimControl::b_transport);
}

void SimControl::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  const uint64_t offset = gp.get_address();
  if (gp.get_data_length() != 4 || offset % 4 != 0) {
    gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    return;
  }
  uint32_t v = 0;
  std::memcpy(&v, gp.get_data_ptr(), 4);
  if (gp.is_write()) {
    switch (offset) {
      case SIMCTRL_EXIT:
        if (on_exit) on_exit(static_cast<int32_t>(v));
        break;
      case SIMCTRL_REPORT_FRAME:
        frame_ = v;
        break;
      case SIMCTRL_REPORT_ADDRESS:
        address_ = v;
        break;
      case SIMCTRL_REPORT_COUNT:
        count_ = v;
        break;
      case SIMCTRL_FRAME:
        done_frame_ = v;
        break;
      case SIMCTRL_FRAME_MATCHES:
        matches_ = v;
        break;
      case SIMCTRL_FRAME_DONE: {
        std::string problem;
        try {
          if (on_frame_done)
            problem =
                on_frame_done({done_frame_, matches_, v != 0, sc_core::sc_time_stamp() + delay});
        } catch (const std::exception& e) {
          problem = std::string("simctrl: frame done: ") + e.what();
        }
        if (!problem.empty()) {
          fail_with_reason(gp, tlm::TLM_GENERIC_ERROR_RESPONSE, problem);
          return;
        }
        break;
      }
      case SIMCTRL_REPORT_COMMIT: {
        std::string problem = v == SIMCTRL_REPORT_FEATURES || v == SIMCTRL_REPORT_TRACKS ||
                                      v == SIMCTRL_REPORT_CORRELATIONS
                                  ? std::string()
                                  : "simctrl: unknown report kind " + std::to_string(v);
        // This runs inside the CPU's MMIO access: a failure becomes the error
        // response's reason, never an exception through the ISS.
        try {
          if (problem.empty() && on_report)
            problem = on_report({v, frame_, address_, count_, sc_core::sc_time_stamp() + delay});
        } catch (const std::exception& e) {
          problem = std::string("simctrl: report: ") + e.what();
        }
        if (!problem.empty()) {
          fail_with_reason(gp, tlm::TLM_GENERIC_ERROR_RESPONSE, problem);
          return;
        }
        break;
      }
      default:
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
  } else {
    switch (offset) {
      case SIMCTRL_EXIT:
        v = 0;
        break;
      case SIMCTRL_ID:
        v = SIMCTRL_ID_VALUE;
        break;
      case SIMCTRL_MAPPING:
        v = mapping_;
        break;
      default:
        if (offset >= SIMCTRL_PARAM(0) && offset < SIMCTRL_PARAM(SIMCTRL_PARAMS)) {
          v = params_[(offset - SIMCTRL_PARAM(0)) / 4];
          break;
        }
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    std::memcpy(gp.get_data_ptr(), &v, 4);
  }
  gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

}  // namespace vp
