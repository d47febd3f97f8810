// The protocol checker against a deliberately broken initiator and a target
// that answers as told: each rule broken is caught and named with its clause.
#include <gtest/gtest.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "vp/bus/axi.h"
#include "vp/bus/error_reason.h"
#include "vp/bus/protocol_checker.h"

using vp::ProtocolChecker;

namespace {

struct NullMm : tlm::tlm_mm_interface {
  void free(tlm::tlm_generic_payload*) override {}
};

// Sends whatever it is told to, and never answers responses (TLM_ACCEPTED).
struct BrokenInitiator : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<BrokenInitiator> socket;
  explicit BrokenInitiator(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    socket.register_nb_transport_bw(this, &BrokenInitiator::nb_transport_bw);
  }
  tlm::tlm_sync_enum nb_transport_bw(tlm::tlm_generic_payload&, tlm::tlm_phase&,
                                     sc_core::sc_time&) {
    return tlm::TLM_ACCEPTED;
  }
  tlm::tlm_sync_enum send(tlm::tlm_generic_payload& gp, tlm::tlm_phase phase) {
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    return socket->nb_transport_fw(gp, phase, delay);
  }
};

// Accepts requests and holds END_REQ back; responds only when asked.
struct ObedientTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<ObedientTarget> socket;
  bool complete_blocking = true;
  unsigned extra_debug_bytes = 0;
  explicit ObedientTarget(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    socket.register_nb_transport_fw(this, &ObedientTarget::nb_transport_fw);
    socket.register_b_transport(this, &ObedientTarget::b_transport);
    socket.register_transport_dbg(this, &ObedientTarget::transport_dbg);
  }
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload&, tlm::tlm_phase&,
                                     sc_core::sc_time&) {
    return tlm::TLM_ACCEPTED;
  }
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
    if (complete_blocking) gp.set_response_status(tlm::TLM_OK_RESPONSE);
  }
  unsigned transport_dbg(tlm::tlm_generic_payload& gp) {
    return gp.get_data_length() + extra_debug_bytes;
  }
  void respond(tlm::tlm_generic_payload& gp) {
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    tlm::tlm_phase phase = tlm::BEGIN_RESP;
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    socket->nb_transport_bw(gp, phase, delay);
  }
};

struct Bench {
  NullMm mm;
  uint8_t data[256] = {};
  BrokenInitiator initiator{"initiator"};
  ProtocolChecker checker;
  ObedientTarget target{"target"};
  explicit Bench(ProtocolChecker::Mode mode) : checker("checker", 8, 16, mode) {
    initiator.socket.bind(checker.target_socket);
    checker.initiator_socket.bind(target.socket);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
  }
  // A well-formed read of `length` bytes at `address`, with a memory manager.
  std::unique_ptr<tlm::tlm_generic_payload> read(uint64_t address, unsigned length) {
    auto gp = std::make_unique<tlm::tlm_generic_payload>(&mm);
    gp->set_command(tlm::TLM_READ_COMMAND);
    gp->set_address(address);
    gp->set_data_ptr(data);
    gp->set_data_length(length);
    gp->set_streaming_width(length);
    gp->set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    gp->acquire();
    return gp;
  }
  // The payload owns the extension from here on (it frees it when destroyed).
  void axi(tlm::tlm_generic_payload& gp, vp::AxiBurst burst, unsigned beats, unsigned size_log2,
           vp::AxiLock lock = vp::AxiLock::Normal) {
    auto* ext = new vp::AxiExtension;
    ext->burst = burst;
    ext->len = static_cast<uint16_t>(beats - 1);
    ext->size = static_cast<uint8_t>(size_log2);
    ext->lock = lock;
    gp.set_extension(ext);
  }
};

}  // namespace

TEST(ProtocolChecker, CatchesEachRuleABrokenInitiatorBreaks) {
  Bench b(ProtocolChecker::Mode::Record);
  std::vector<std::unique_ptr<tlm::tlm_generic_payload>> keep;
  auto expect_only = [&](const char* rule, size_t& seen) {
    ASSERT_GT(b.checker.violations().size(), seen) << rule << " not caught";
    for (size_t i = seen; i < b.checker.violations().size(); ++i)
      EXPECT_EQ(b.checker.violations()[i].rule, rule);
    seen = b.checker.violations().size();
  };
  size_t seen = 0;

  // A correct request: no violation; the target holds END_REQ back.
  keep.push_back(b.read(0x1000, 32));
  b.initiator.send(*keep.back(), tlm::BEGIN_REQ);
  EXPECT_TRUE(b.checker.violations().empty());

  // 15.2.6 e): a second BEGIN_REQ before END_REQ of the first.
  keep.push_back(b.read(0x2000, 32));
  b.initiator.send(*keep.back(), tlm::BEGIN_REQ);
  expect_only("bp.request_exclusion", seen);

  // 15.2.6 f): the target answers both without waiting for END_RESP.
  b.target.respond(*keep[0]);
  EXPECT_EQ(b.checker.violations().size(), seen);
  b.target.respond(*keep[1]);
  expect_only("bp.response_exclusion", seen);

  // From here on, a fresh checker state per case would hide nothing: each
  // case below breaks one further rule.
  auto fresh = [&](uint64_t address, unsigned length) {
    keep.push_back(b.read(address, length));
    return keep.back().get();
  };
  // 14.17 e): request sent with its response status already set.
  tlm::tlm_generic_payload* gp = fresh(0x3000, 32);
  gp->set_response_status(tlm::TLM_OK_RESPONSE);
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  b.initiator.socket->b_transport(*gp, delay);
  expect_only("gp.response_initial", seen);

  // 14.12 d): a read of 0 bytes.
  gp = fresh(0x3000, 0);
  gp->set_streaming_width(1);
  b.initiator.socket->b_transport(*gp, delay);
  expect_only("gp.data_length", seen);

  // 14.17: the target leaves the response status INCOMPLETE.
  b.target.complete_blocking = false;
  gp = fresh(0x3000, 16);
  b.initiator.socket->b_transport(*gp, delay);
  expect_only("gp.response_final", seen);
  b.target.complete_blocking = true;

  // 15.2.4: END_RESP for a transaction that never had BEGIN_RESP.
  gp = fresh(0x4000, 16);
  b.initiator.send(*gp, tlm::END_RESP);
  expect_only("bp.phase_sequence", seen);

  // 15.2.3 c): BEGIN_RESP sent on the forward path.
  gp = fresh(0x4100, 16);
  b.initiator.send(*gp, tlm::BEGIN_RESP);
  expect_only("bp.phase_path", seen);

  // 14.5 i): nb_transport without a memory manager (and nothing else wrong:
  // the earlier requests have been answered, so no exclusion applies).
  tlm::tlm_generic_payload plain;
  plain.set_command(tlm::TLM_READ_COMMAND);
  plain.set_data_ptr(b.data);
  plain.set_data_length(8);
  plain.set_streaming_width(8);
  b.initiator.socket->b_transport(plain, delay);  // fine for b_transport
  EXPECT_EQ(b.checker.violations().size(), seen);
  tlm::tlm_phase phase = tlm::END_RESP;
  b.initiator.socket->nb_transport_fw(plain, phase, delay);
  EXPECT_TRUE(b.checker.violated("bp.memory_manager"));
  seen = b.checker.violations().size();

  // AXI A3.4.1: a burst across 4 KiB, 32 beats, 16-byte beats on an 8-byte bus, a misaligned WRAP.
  const auto burst = [&](uint64_t address, unsigned length, vp::AxiBurst kind, unsigned beats,
                         unsigned size_log2, const char* rule) {
    gp = fresh(address, length);
    b.axi(*gp, kind, beats, size_log2);
    b.initiator.socket->b_transport(*gp, delay);
    expect_only(rule, seen);
  };
  burst(0x0ff0, 32, vp::AxiBurst::Incr, 4, 3, "axi.4k");
  burst(0x5000, 256, vp::AxiBurst::Incr, 32, 3, "axi.burst_length");
  burst(0x6000, 32, vp::AxiBurst::Incr, 2, 4, "axi.size");
  burst(0x7004, 32, vp::AxiBurst::Wrap, 4, 3, "axi.wrap_alignment");
  burst(0x8000, 64, vp::AxiBurst::Incr, 4, 3, "axi.data_length");  // 64 bytes in 4 beats of 8
  // A7.2.4: an exclusive access of 24 bytes (not a power of two).
  gp = fresh(0x9000, 24);
  b.axi(*gp, vp::AxiBurst::Incr, 3, 3, vp::AxiLock::Exclusive);
  b.initiator.socket->b_transport(*gp, delay);
  expect_only("axi.exclusive", seen);

  // 11.2.5: a DMI descriptor that is not in its initial state.
  tlm::tlm_dmi dmi;
  dmi.set_start_address(0x100);
  gp = fresh(0xa000, 4);
  b.initiator.socket->get_direct_mem_ptr(*gp, dmi);
  expect_only("dmi.descriptor", seen);

  // 11.3.4: debug transport returning more bytes than asked.
  b.target.extra_debug_bytes = 4;
  gp = fresh(0xb000, 8);
  b.initiator.socket->transport_dbg(*gp);
  expect_only("dbg.count", seen);

  std::set<std::string> rules;
  for (const auto& v : b.checker.violations()) rules.insert(v.rule);
  EXPECT_GE(rules.size(), 15u);
}

TEST(ProtocolChecker, InReportModeAViolationEndsTheRunNamingRuleAndClause) {
  Bench b(ProtocolChecker::Mode::Report);
  auto gp = b.read(0x1000, 32);
  gp->set_response_status(tlm::TLM_OK_RESPONSE);
  sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
  try {
    b.initiator.socket->b_transport(*gp, delay);
    FAIL() << "the violation should have been reported as an error";
  } catch (const sc_core::sc_report& r) {
    EXPECT_EQ(std::string(r.get_msg_type()), "slamvp/protocol");
    EXPECT_EQ(
        std::string(r.get_msg()),
        "checker: gp.response_initial (IEEE 1666-2011 14.17 e)): request sent with response status "
        "TLM_OK_RESPONSE in b_transport; read of 32 bytes at 0x00001000 at 0 s");
  }
}

TEST(ProtocolChecker, AWellBehavedExchangePassesEveryRule) {
  Bench b(ProtocolChecker::Mode::Record);
  for (uint64_t k = 0; k < 4; ++k) {
    auto gp = b.read(0x1000 + 64 * k, 64);
    b.axi(*gp, vp::AxiBurst::Incr, 8, 3);
    b.initiator.send(*gp, tlm::BEGIN_REQ);
    b.target.respond(*gp);  // BEGIN_RESP implies END_REQ
    b.initiator.send(*gp, tlm::END_RESP);
  }
  EXPECT_TRUE(b.checker.violations().empty()) << b.checker.violations().front().rule;
  EXPECT_EQ(b.checker.checked_transactions(), 4u);
}

namespace {
// A target that fails every access with a reason, the old way (an extension of
// its own on whatever payload it gets) or the fail_with_reason way.
struct ReasoningTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<ReasoningTarget> socket;
  bool own_extension = false;
  explicit ReasoningTarget(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    socket.register_b_transport(this, &ReasoningTarget::b_transport);
  }
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
    if (own_extension) {
      auto* reason = new vp::ErrorReason;
      reason->text = "refused";
      gp.set_extension(reason);
      gp.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
    } else {
      vp::fail_with_reason(gp, tlm::TLM_GENERIC_ERROR_RESPONSE, "refused");
    }
  }
};

struct ReasonBench : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<ReasonBench> socket{"initiator"};
  ProtocolChecker checker{"checker", 8, 16, ProtocolChecker::Mode::Record};
  ReasoningTarget target{"target"};
  uint8_t data[4] = {};
  ReasonBench() : sc_module("bench") {
    socket.bind(checker.target_socket);
    checker.initiator_socket.bind(target.socket);
  }
  // One write without memory manager; `reason`: the initiator's own room for a reason.
  tlm::tlm_response_status write(vp::ErrorReason* reason) {
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_WRITE_COMMAND);
    gp.set_data_ptr(data);
    gp.set_data_length(4);
    gp.set_streaming_width(4);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    if (reason) gp.set_extension(reason);
    sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
    socket->b_transport(gp, delay);
    if (reason) gp.clear_extension(reason);
    return gp.get_response_status();  // an extension left by the target is freed with gp
  }
};
}  // namespace

TEST(ProtocolChecker, CatchesAnExtensionATargetLeavesOnAPayloadWithoutMemoryManager) {
  ReasonBench b;
  b.target.own_extension = true;
  b.write(nullptr);
  EXPECT_TRUE(b.checker.violated("gp.extension_left"));
}

TEST(ProtocolChecker, FailWithReasonFillsOnlyTheInitiatorsOwnExtension) {
  ReasonBench b;
  // No room given: the error, no reason, nothing left on the payload.
  EXPECT_EQ(b.write(nullptr), tlm::TLM_GENERIC_ERROR_RESPONSE);
  // The initiator's own extension: the reason arrives in it.
  vp::ErrorReason reason;
  EXPECT_EQ(b.write(&reason), tlm::TLM_GENERIC_ERROR_RESPONSE);
  EXPECT_EQ(reason.text, "refused");
  EXPECT_TRUE(b.checker.violations().empty()) << b.checker.violations()[0].what;
}
