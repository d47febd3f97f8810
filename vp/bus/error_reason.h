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

// Sets the response `status` and attaches `text` (freed with the payload).
inline void fail_with_reason(tlm::tlm_generic_payload& gp, tlm::tlm_response_status status,
                             const std::string& text) {
  gp.set_response_status(status);
  ErrorReason* reason = gp.get_extension<ErrorReason>();
  if (!reason) {
    reason = new ErrorReason;
    gp.set_extension(reason);
  }
  reason->text = text;
}

inline std::string error_reason(const tlm::tlm_generic_payload& gp) {
  const ErrorReason* reason = gp.get_extension<ErrorReason>();
  return reason ? reason->text : std::string();
}

}  // namespace vp
