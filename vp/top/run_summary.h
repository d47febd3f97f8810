// The run's summary on stdout (after "run directory:", not with -q): one
// screen of the figures metrics.json holds — frames, rate, latency, period,
// the trajectory error, the CPU, the DDR, every bus port and the busiest
// master, each IP — in aligned columns. Only metrics.json's numbers, so the
// summary and the file always agree (tests/integration/test_run_summary.cpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace vp {

std::string format_run_summary(const nlohmann::json& metrics);

}  // namespace vp
