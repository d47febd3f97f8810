#include "tracemark.h"

#include <algorithm>

#include "regs.h"

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {TRACEMARK_REGISTERS(SLAMVP_REGISTER)};
}

TraceMarker::TraceMarker(sc_core::sc_module_name name, const Services& services,
                         const std::string& cpu)
    : Device(name, services, kRegisters),
      track_(tracer_.track(cpu, "firmware")),
      markers_(stats_.counter(cpu + ".markers")) {
  regs_.on_write(TRACEMARK_NAME, [this](const RegisterEvent& e) {
    if (pending_.size() < 256) pending_ += static_cast<char>(e.data & 0xFF);
  });
  regs_.on_write(TRACEMARK_BEGIN, [this](const RegisterEvent& e) {
    open_[e.data] = Open{pending_, e.time};
    pending_.clear();
  });
  regs_.on_write(TRACEMARK_END, [this](const RegisterEvent& e) {
    auto it = open_.find(e.data);
    if (it == open_.end()) return;
    tracer_.complete(TraceCategory::Firmware, track_, it->second.name, it->second.start, e.time,
                     {{"id", static_cast<uint64_t>(e.data)}});
    open_.erase(it);
    markers_.add();
  });
  regs_.on_write(TRACEMARK_INSTANT, [this](const RegisterEvent& e) {
    tracer_.instant(TraceCategory::Firmware, track_, pending_, e.time,
                    {{"id", static_cast<uint64_t>(e.data)}});
    pending_.clear();
    markers_.add();
  });
  regs_.compute(TRACEMARK_OPEN,
                [this](const RegisterEvent&) { return static_cast<uint32_t>(open_.size()); });
}

void TraceMarker::finish(const sc_core::sc_time& end) {
  for (const auto& [id, open] : open_) {
    // The CPU runs ahead of SystemC time by up to a quantum: a slice it opened
    // after the run stopped ends where it began.
    tracer_.complete(TraceCategory::Firmware, track_, open.name, open.start,
                     std::max(open.start, end),
                     {{"id", static_cast<uint64_t>(id)}, {"unclosed", 1}});
  }
  open_.clear();
}

}  // namespace vp
