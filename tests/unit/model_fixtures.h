// Small helpers for model tests: an initiator whose socket tests call
// directly, a recording target, and an AT memory behind a bus master.
#pragma once

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <cstring>
#include <systemc>
#include <tlm>
#include <vector>

#include "tests/support/device_bench.h"
#include "tests/support/services.h"
#include "vp/bus/axi_master.h"
#include "vp/bus/transaction_timing.h"

namespace test {

struct TestInitiator : sc_core::sc_module {
  tlm_utils::simple_initiator_socket<TestInitiator> socket;
  explicit TestInitiator(sc_core::sc_module_name n) : sc_module(n), socket("socket") {}

  // One blocking access; returns the annotated delay.
  sc_core::sc_time access(tlm::tlm_command cmd, uint64_t address, uint8_t* data, unsigned length,
                          tlm::tlm_response_status* status = nullptr,
                          sc_core::sc_time delay = sc_core::SC_ZERO_TIME,
                          vp::TransactionTiming* ext = nullptr) {
    tlm::tlm_generic_payload gp;
    gp.set_command(cmd);
    gp.set_address(address);
    gp.set_data_ptr(data);
    gp.set_data_length(length);
    gp.set_streaming_width(length);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    if (ext) gp.set_extension(ext);
    socket->b_transport(gp, delay);
    if (ext) gp.clear_extension(ext);
    if (status) *status = gp.get_response_status();
    return delay;
  }
};

struct RecordingTarget : sc_core::sc_module {
  tlm_utils::simple_target_socket<RecordingTarget> socket;
  std::vector<uint64_t> addresses;
  explicit RecordingTarget(sc_core::sc_module_name n) : sc_module(n), socket("socket") {
    socket.register_b_transport(this, &RecordingTarget::b_transport);
    socket.register_transport_dbg(this, &RecordingTarget::transport_dbg);
  }
  void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
    addresses.push_back(gp.get_address());
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
  }
  unsigned transport_dbg(tlm::tlm_generic_payload& gp) {
    addresses.push_back(gp.get_address());
    return gp.get_data_length();
  }
};

// Memory behind an AT master (TLM base protocol): takes every transaction at
// BEGIN_REQ and answers 10 ns later with BEGIN_RESP, or never if !answer.
struct AtMemory : sc_core::sc_module {
  tlm_utils::simple_target_socket<AtMemory> socket;
  std::vector<uint8_t> bytes;
  bool answer = true;
  size_t writes = 0;
  std::vector<std::pair<uint64_t, unsigned>> write_log;  // address, length of each write
  explicit AtMemory(sc_core::sc_module_name n, size_t size = 1 << 16)
      : sc_module(n), socket("socket"), bytes(size, 0) {
    socket.register_nb_transport_fw(this, &AtMemory::nb_transport_fw);
  }
  tlm::tlm_sync_enum nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& delay) {
    if (phase != tlm::BEGIN_REQ) return tlm::TLM_ACCEPTED;
    if (gp.is_write()) {
      ++writes;
      write_log.push_back({gp.get_address(), gp.get_data_length()});
      std::memcpy(&bytes.at(gp.get_address()), gp.get_data_ptr(), gp.get_data_length());
    } else {
      std::memcpy(gp.get_data_ptr(), &bytes.at(gp.get_address()), gp.get_data_length());
    }
    if (!answer) {
      phase = tlm::END_REQ;
      return tlm::TLM_UPDATED;
    }
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    phase = tlm::BEGIN_RESP;
    delay = sc_core::sc_time(10, sc_core::SC_NS);
    return tlm::TLM_UPDATED;
  }
};

// A DMA engine (VDMA, AXI DMA) on the shared services, its AXI master on an
// AtMemory of 64 KiB, its registers on a port; elaborated.
template <class Engine, class Config>
struct EngineBench {
  ServiceSet shared;
  Engine engine;
  AtMemory memory{"memory"};
  RegisterPort cpu;
  explicit EngineBench(const Config& config, const char* name = "engine")
      : engine(name, shared.services, config, 8), cpu(engine) {
    engine.master.socket.bind(memory.socket);
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
  }
};

// An AT master on an AxiMasterPort that issues a script of equal accesses as
// fast as its port accepts them: `count` accesses of `bytes`, reads and
// writes in the order `ops` gives ("R", "W", "WR": alternating), from `base` on, `stride` apart and
// back to `base` after `span` bytes (0: never), the first at `start`. Each completion appends `tag`
// to a log shared by the masters of a test and records its time.
struct ScriptedMaster : sc_core::sc_module {
  struct Script {
    char tag = 'A';
    std::string ops = "R";
    uint64_t base = 0, stride = 0x1000, span = 0;
    unsigned count = 1, bytes = 32, outstanding = 8;
    sc_core::sc_time start = sc_core::SC_ZERO_TIME;
  };
  Script script;
  vp::AxiMasterPort port;
  std::string* log;
  std::vector<sc_core::sc_time> done_at;
  std::vector<uint8_t> data;
  ScriptedMaster(sc_core::sc_module_name n, const Script& s, vp::StatsRegistry& stats,
                 vp::Tracer& tracer, std::string* shared_log)
      : sc_module(n),
        script(s),
        port("port", std::string(1, s.tag), 8, s.outstanding, stats, tracer, std::string(1, s.tag)),
        log(shared_log),
        data(static_cast<size_t>(s.bytes) * s.count) {
    SC_HAS_PROCESS(ScriptedMaster);
    SC_THREAD(run);
  }
  void run() {
    wait(script.start);
    for (unsigned i = 0; i < script.count; ++i) {
      uint64_t offset = i * script.stride;
      if (script.span) offset %= script.span;
      uint8_t* bytes = data.data() + static_cast<size_t>(i) * script.bytes;
      auto done = [this](const tlm::tlm_generic_payload&, const sc_core::sc_time& at) {
        if (log) *log += script.tag;
        done_at.push_back(at);
      };
      if (script.ops[i % script.ops.size()] == 'W') {
        port.write(script.base + offset, bytes, script.bytes, done);
      } else {
        port.read(script.base + offset, bytes, script.bytes, done);
      }
    }
  }
};

}  // namespace test
