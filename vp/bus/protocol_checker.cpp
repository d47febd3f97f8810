#include "protocol_checker.h"

#include <sstream>

#include "axi.h"
#include "vp/config/units.h"
#include "vp/kernel/report.h"

namespace vp {

namespace {
bool is_power_of_two(uint64_t v) {
  return v && (v & (v - 1)) == 0;
}
}  // namespace

ProtocolChecker::ProtocolChecker(sc_core::sc_module_name name, unsigned bus_bytes,
                                 unsigned max_burst_beats, Mode mode, bool burst_rules)
    : sc_module(name),
      target_socket("target_socket"),
      initiator_socket("initiator_socket"),
      bus_bytes_(bus_bytes),
      max_burst_beats_(max_burst_beats),
      mode_(mode),
      burst_rules_(burst_rules) {
  target_socket.bind(*this);
  initiator_socket.bind(*this);
}

bool ProtocolChecker::violated(const std::string& rule) const {
  for (const Violation& v : violations_) {
    if (v.rule == rule) return true;
  }
  return false;
}

void ProtocolChecker::fail(const tlm::tlm_generic_payload& gp, const char* rule, const char* clause,
                           const std::string& what) {
  violations_.push_back(Violation{rule, clause, what});
  if (mode_ == Mode::Record) return;
  std::ostringstream msg;
  msg << name() << ": " << rule << " (" << (rule[0] == 'a' ? "AMBA AXI " : "IEEE 1666-2011 ")
      << clause << "): " << what << "; "
      << (gp.is_read()    ? "read"
          : gp.is_write() ? "write"
                          : "ignore")
      << " of " << gp.get_data_length() << " bytes at " << format_hex(gp.get_address()) << " "
      << time_text(sc_core::sc_time_stamp());
  report_error("slamvp/protocol", msg.str());
}

void ProtocolChecker::check_request(const tlm::tlm_generic_payload& gp, const char* where) {
  ++checked_;
  const bool access = gp.get_command() != tlm::TLM_IGNORE_COMMAND;
  if (access && !gp.get_data_ptr())
    fail(gp, "gp.data_ptr", "14.11 e)", std::string("no data pointer in ") + where);
  if (access && gp.get_data_length() == 0)
    fail(gp, "gp.data_length", "14.12 d)", std::string("data length 0 in ") + where);
  if (gp.get_byte_enable_ptr() && gp.get_byte_enable_length() == 0) {
    fail(gp, "gp.byte_enable_length", "14.14 f)", "byte enable pointer with byte enable length 0");
  }
  if (gp.get_streaming_width() == 0)
    fail(gp, "gp.streaming_width", "14.15 f)", "streaming width 0");
  if (gp.is_dmi_allowed()) fail(gp, "gp.dmi_allowed", "14.16", "dmi_allowed set by the initiator");
  if (gp.get_response_status() != tlm::TLM_INCOMPLETE_RESPONSE) {
    fail(gp, "gp.response_initial", "14.17 e)",
         std::string("request sent with response status ") + gp.get_response_string() + " in " +
             where);
  }
  check_axi(gp);
}

void ProtocolChecker::check_axi(const tlm::tlm_generic_payload& gp) {
  const auto* axi = gp.get_extension<AxiExtension>();
  if (!axi) return;  // not an AXI transaction: the base protocol rules only
  const uint64_t address = gp.get_address();
  const unsigned beats = axi->beats(), size = axi->beat_bytes(), length = gp.get_data_length();
  if (size > bus_bytes_) {
    fail(gp, "axi.size", "A3.4.1",
         std::to_string(size) + "-byte beats on a " + std::to_string(bus_bytes_) + "-byte bus");
  }
  if (!burst_rules_) return;
  switch (axi->burst) {
    case AxiBurst::Incr: {
      if (beats > max_burst_beats_) {
        fail(gp, "axi.burst_length", "A3.4.1",
             "INCR burst of " + std::to_string(beats) + " beats, above " +
                 std::to_string(max_burst_beats_));
      }
      // The last byte the burst may touch: aligned start + beats * size.
      const uint64_t end = (address / size) * size + static_cast<uint64_t>(beats) * size;
      if (address / 4096 != (end - 1) / 4096)
        fail(gp, "axi.4k", "A3.4.1", "INCR burst crosses a 4 KiB boundary");
      if (length > end - address) {
        fail(gp, "axi.data_length", "A3.4.1",
             std::to_string(length) + " bytes do not fit " + std::to_string(beats) + " beats of " +
                 std::to_string(size));
      }
      break;
    }
    case AxiBurst::Wrap:
      if (beats != 2 && beats != 4 && beats != 8 && beats != 16) {
        fail(gp, "axi.burst_length", "A3.4.1", "WRAP burst of " + std::to_string(beats) + " beats");
      }
      if (address % size != 0)
        fail(gp, "axi.wrap_alignment", "A3.4.1", "WRAP start not aligned to the beat size");
      if (length > static_cast<uint64_t>(beats) * size) {
        fail(gp, "axi.data_length", "A3.4.1", "data longer than the WRAP burst");
      }
      break;
    case AxiBurst::Fixed:
      if (beats > 16)
        fail(gp, "axi.burst_length", "A3.4.1",
             "FIXED burst of " + std::to_string(beats) + " beats");
      break;
  }
  if (axi->lock == AxiLock::Exclusive) {
    const uint64_t total = static_cast<uint64_t>(beats) * size;
    if (!is_power_of_two(total) || total > 128 || address % total != 0) {
      fail(gp, "axi.exclusive", "A7.2.4",
           "exclusive access of " + std::to_string(total) +
               " bytes at an address not aligned to it, or not a power of 2 up to 128");
    }
  }
}

void ProtocolChecker::check_unmodified(const tlm::tlm_generic_payload& gp, const State& s,
                                       const char* where) {
  if (gp.get_command() != s.command || gp.get_data_length() != s.length ||
      gp.get_data_ptr() != s.data) {
    fail(gp, "gp.modified", "14.7",
         std::string("command, data length or data pointer changed by ") + where);
  }
}

void ProtocolChecker::check_time(const tlm::tlm_generic_payload& gp, State& s,
                                 const sc_core::sc_time& delay, const char* where) {
  const sc_core::sc_time t = sc_core::sc_time_stamp() + delay;
  if (t < s.time)
    fail(gp, "bp.timing", "15.2.7 c)", std::string("time annotation going backwards in ") + where);
  s.time = t;
}

void ProtocolChecker::finished(const tlm::tlm_generic_payload& gp, const char* where,
                               bool check_response) {
  if (check_response && gp.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE) {
    fail(gp, "gp.response_final", "14.17",
         std::string("response still TLM_INCOMPLETE_RESPONSE at ") + where);
  }
  if (request_in_progress_ == &gp) request_in_progress_ = nullptr;
  if (response_in_progress_ == &gp) response_in_progress_ = nullptr;
  states_.remove(&gp);
}

tlm::tlm_sync_enum ProtocolChecker::nb_transport_fw(tlm::tlm_generic_payload& gp,
                                                    tlm::tlm_phase& phase,
                                                    sc_core::sc_time& delay) {
  if (!gp.has_mm())
    fail(gp, "bp.memory_manager", "14.5 i)", "nb_transport_fw with no memory manager");
  State& s = states_.find_or_add(&gp);
  const tlm::tlm_phase sent = phase;
  if (phase == tlm::BEGIN_REQ) {
    if (s.phase == tlm::BEGIN_REQ || s.phase == tlm::END_REQ || s.phase == tlm::BEGIN_RESP) {
      fail(gp, "bp.phase_sequence", "15.2.4", "BEGIN_REQ for a transaction already in flight");
    }
    if (s.blocking)
      fail(gp, "bp.blocking_in_nb", "15.2.10 c)", "nb_transport_fw during b_transport");
    check_request(gp, "nb_transport_fw");
    if (request_in_progress_) {
      fail(gp, "bp.request_exclusion", "15.2.6 e)",
           "BEGIN_REQ before END_REQ of the previous request");
    }
    request_in_progress_ = &gp;
    s.phase = tlm::BEGIN_REQ;
    s.command = gp.get_command();
    s.length = gp.get_data_length();
    s.data = gp.get_data_ptr();
    s.time = sc_core::SC_ZERO_TIME;
  } else if (phase == tlm::END_RESP) {
    if (s.phase != tlm::BEGIN_RESP)
      fail(gp, "bp.phase_sequence", "15.2.4", "END_RESP without BEGIN_RESP");
    s.phase = tlm::END_RESP;
  } else if (phase == tlm::END_REQ || phase == tlm::BEGIN_RESP) {
    fail(gp, "bp.phase_path", "15.2.3 c)",
         std::string(phase.get_name()) + " sent on the forward path");
  }
  check_time(gp, s, delay, "nb_transport_fw");

  const tlm::tlm_sync_enum status = initiator_socket->nb_transport_fw(gp, phase, delay);

  State* const after = states_.find(&gp);
  if (!after) return status;
  if (status == tlm::TLM_UPDATED) {
    backward_phase(gp, phase, delay, "the return from nb_transport_fw");
  } else if (status == tlm::TLM_COMPLETED) {
    check_unmodified(gp, *after, "nb_transport_fw");
    finished(gp, "TLM_COMPLETED from nb_transport_fw");
  } else if (sent == tlm::END_RESP) {
    finished(gp, "END_RESP", false);  // the response was checked at BEGIN_RESP
  }
  return status;
}

void ProtocolChecker::backward_phase(tlm::tlm_generic_payload& gp, const tlm::tlm_phase& phase,
                                     const sc_core::sc_time& delay, const char* where) {
  State& s = states_.find_or_add(&gp);
  if (phase == tlm::END_REQ) {
    if (s.phase != tlm::BEGIN_REQ)
      fail(gp, "bp.phase_sequence", "15.2.4", std::string("END_REQ out of sequence in ") + where);
    if (request_in_progress_ == &gp) request_in_progress_ = nullptr;
    s.phase = tlm::END_REQ;
  } else if (phase == tlm::BEGIN_RESP) {
    if (s.phase != tlm::BEGIN_REQ && s.phase != tlm::END_REQ) {
      fail(gp, "bp.phase_sequence", "15.2.4",
           std::string("BEGIN_RESP out of sequence in ") + where);
    }
    if (request_in_progress_ == &gp) request_in_progress_ = nullptr;  // BEGIN_RESP implies END_REQ
    if (response_in_progress_ && response_in_progress_ != &gp) {
      fail(gp, "bp.response_exclusion", "15.2.6 f)",
           "BEGIN_RESP before END_RESP of the previous response");
    }
    response_in_progress_ = &gp;
    if (gp.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE) {
      fail(gp, "gp.response_final", "14.17",
           std::string("BEGIN_RESP with TLM_INCOMPLETE_RESPONSE in ") + where);
    }
    check_unmodified(gp, s, where);
    s.phase = tlm::BEGIN_RESP;
  } else if (phase == tlm::END_RESP) {
    if (s.phase != tlm::BEGIN_RESP)
      fail(gp, "bp.phase_sequence", "15.2.4", "END_RESP without BEGIN_RESP");
    finished(gp, "END_RESP");
    return;
  } else if (phase == tlm::BEGIN_REQ) {
    fail(gp, "bp.phase_path", "15.2.3 c)",
         std::string("BEGIN_REQ sent on the backward path (") + where + ")");
  }
  check_time(gp, s, delay, where);
}

tlm::tlm_sync_enum ProtocolChecker::nb_transport_bw(tlm::tlm_generic_payload& gp,
                                                    tlm::tlm_phase& phase,
                                                    sc_core::sc_time& delay) {
  if (!gp.has_mm())
    fail(gp, "bp.memory_manager", "14.5 i)", "nb_transport_bw with no memory manager");
  backward_phase(gp, phase, delay, "nb_transport_bw");
  const tlm::tlm_sync_enum status = target_socket->nb_transport_bw(gp, phase, delay);
  if (!states_.find(&gp)) return status;
  if (status == tlm::TLM_COMPLETED || (status == tlm::TLM_UPDATED && phase == tlm::END_RESP)) {
    finished(gp, "the initiator's end of response", false);
  } else if (status == tlm::TLM_UPDATED && phase == tlm::BEGIN_REQ) {
    fail(gp, "bp.phase_path", "15.2.3 c)", "BEGIN_REQ returned on the backward path");
  }
  return status;
}

void ProtocolChecker::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
  State& s = states_.find_or_add(&gp);
  if (s.phase == tlm::BEGIN_REQ || s.phase == tlm::END_REQ || s.phase == tlm::BEGIN_RESP) {
    fail(gp, "bp.blocking_in_nb", "15.2.10 c)", "b_transport during an nb_transport sequence");
  }
  check_request(gp, "b_transport");
  s.blocking = true;
  s.command = gp.get_command();
  s.length = gp.get_data_length();
  s.data = gp.get_data_ptr();
  // Whoever sets an extension on a payload without a memory manager removes
  // it again: one the target side added must be gone when it returns.
  std::vector<tlm::tlm_extension_base*> extensions;
  if (!gp.has_mm())
    for (unsigned i = 0; i < tlm::max_num_extensions(); ++i)
      extensions.push_back(gp.get_extension(i));
  initiator_socket->b_transport(gp, delay);
  for (unsigned i = 0; i < extensions.size(); ++i) {
    if (!extensions[i] && gp.get_extension(i)) {
      fail(gp, "gp.extension_left", "14.5 aa)",
           "the target side set an extension on a payload without memory manager and left it "
           "there");
      break;
    }
  }
  check_unmodified(gp, states_.find_or_add(&gp), "b_transport");
  finished(gp, "the return from b_transport");
}

bool ProtocolChecker::get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
  if (dmi.get_dmi_ptr() || !dmi.is_none_allowed() || dmi.get_start_address() != 0 ||
      dmi.get_end_address() != ~sc_dt::uint64(0)) {
    fail(gp, "dmi.descriptor", "11.2.5", "DMI descriptor not in its initial state");
  }
  const bool granted = initiator_socket->get_direct_mem_ptr(gp, dmi);
  if (granted &&
      (gp.get_address() < dmi.get_start_address() || gp.get_address() > dmi.get_end_address())) {
    fail(gp, "dmi.range", "11.2.5", "granted DMI region does not contain the requested address");
  }
  return granted;
}

unsigned int ProtocolChecker::transport_dbg(tlm::tlm_generic_payload& gp) {
  if (gp.get_data_length() > 0 && !gp.get_data_ptr()) {
    fail(gp, "dbg.data_ptr", "11.3.4 l)", "debug transaction without data pointer");
  }
  const unsigned n = initiator_socket->transport_dbg(gp);
  if (n > gp.get_data_length())
    fail(gp, "dbg.count", "11.3.4", "debug transport returned more bytes than asked");
  return n;
}

void ProtocolChecker::invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end) {
  target_socket->invalidate_direct_mem_ptr(start, end);
}

}  // namespace vp
