#include "simctrl.h"

#include <exception>

namespace vp {

namespace {
constexpr RegisterInfo kRegisters[] = {SIMCTRL_REGISTERS(SLAMVP_REGISTER)};

// What the platform says of a hand-over; this runs inside the CPU's MMIO
// access, so a failure becomes the error response's reason, never an
// exception through the ISS.
template <typename Take>
void hand_over(const char* what, Take take) {
  std::string problem;
  try {
    problem = take();
  } catch (const std::exception& e) {
    problem = std::string("simctrl: ") + what + ": " + e.what();
  }
  if (!problem.empty()) throw RegisterError(problem);
}
}  // namespace

SimControl::SimControl(sc_core::sc_module_name name, const Services& services, uint32_t mapping,
                       const std::array<uint32_t, SIMCTRL_PARAMS>& params,
                       const std::array<uint32_t, SIMCTRL_PLATFORMS>& platform)
    : Device(name, services, kRegisters) {
  regs_.set_reset_value(SIMCTRL_MAPPING, mapping);
  for (unsigned i = 0; i < SIMCTRL_PARAMS; ++i) regs_.set_reset_value(SIMCTRL_PARAM(i), params[i]);
  for (unsigned i = 0; i < SIMCTRL_PLATFORMS; ++i)
    regs_.set_reset_value(SIMCTRL_PLATFORM(i), platform[i]);
  regs_.on_write(SIMCTRL_EXIT, [this](const RegisterEvent& e) {
    if (on_exit) on_exit(static_cast<int32_t>(e.data));
  });
  regs_.on_write(SIMCTRL_FRAME_DONE, [this](const RegisterEvent& e) {
    hand_over("frame done", [&] {
      const FrameDone done{regs_.get(SIMCTRL_FRAME), regs_.get(SIMCTRL_FRAME_MATCHES), e.data != 0,
                           e.time};
      return on_frame_done ? on_frame_done(done) : std::string();
    });
  });
  regs_.on_write(SIMCTRL_STAGE_BEGIN, [this](const RegisterEvent& e) {
    if (e.data >= SIMCTRL_STAGES)
      throw RegisterError("simctrl: unknown stage " + std::to_string(e.data));
    stage_begin_[e.data] = e.time;
    stage_open_[e.data] = true;
  });
  regs_.on_write(SIMCTRL_STAGE_END, [this](const RegisterEvent& e) {
    if (e.data >= SIMCTRL_STAGES)
      throw RegisterError("simctrl: unknown stage " + std::to_string(e.data));
    if (!stage_open_[e.data])
      throw RegisterError("simctrl: stage " + std::to_string(e.data) + " ends without a begin");
    stage_open_[e.data] = false;
    hand_over("stage", [&] {
      const Stage stage{e.data, regs_.get(SIMCTRL_STAGE_FRAME), stage_begin_[e.data], e.time};
      return on_stage ? on_stage(stage) : std::string();
    });
  });
  regs_.on_write(SIMCTRL_REPORT_COMMIT, [this](const RegisterEvent& e) {
    if (e.data < SIMCTRL_REPORT_FEATURES || e.data > SIMCTRL_REPORT_POSE)
      throw RegisterError("simctrl: unknown report kind " + std::to_string(e.data));
    hand_over("report", [&] {
      const Report report{e.data, regs_.get(SIMCTRL_REPORT_FRAME),
                          regs_.get(SIMCTRL_REPORT_ADDRESS), regs_.get(SIMCTRL_REPORT_COUNT),
                          e.time};
      return on_report ? on_report(report) : std::string();
    });
  });
}

}  // namespace vp
