// Why a target answered with an error: a text an initiator can put in its own
// report (the CPU adds it to its bus-error fault), so the one-line error names
// the cause, not only the response status.
#pragma once

#include <string>
#include <tlm>

namespace vp {

struct ErrorReason : tlm::tlm_extension<ErrorReason> {
  std::string text;
  tlm::tlm_extension_base* clone() const override { return new ErrorReason(*this); }
  void copy_from(const tlm::tlm_extension_base& e) override {
    text = static_cast<const ErrorReason&>(e).text;
  }
};

// Sets the response `status` and, where the payload can carry it, `text`:
// into the ErrorReason the initiator attached (an initiator that wants reasons
// attaches its own before sending and removes it after), or, on a payload with
// a memory manager, as an auto extension freed when the payload is released.
// Never as a new extension on a payload without a memory manager: IEEE
// 1666-2011 14.5 has whoever sets an extension on such a payload remove it,
// and a target cannot (the initiator reads the reason after the call).
inline void fail_with_reason(tlm::tlm_generic_payload& gp, tlm::tlm_response_status status,
                             const std::string& text) {
  gp.set_response_status(status);
  if (ErrorReason* reason = gp.get_extension<ErrorReason>()) {
    reason->text = text;
  } else if (gp.has_mm()) {
    auto* added = new ErrorReason;
    added->text = text;
    gp.set_auto_extension(added);
  }
}

inline std::string error_reason(const tlm::tlm_generic_payload& gp) {
  const ErrorReason* reason = gp.get_extension<ErrorReason>();
  return reason ? reason->text : std::string();
}

}  // namespace vp
