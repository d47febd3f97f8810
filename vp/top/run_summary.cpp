#include "run_summary.h"

#include <vector>

#include "vp/scenario/components.h"
#include "vp/scenario/summary.h"

namespace vp {

namespace {

using nlohmann::json;

using summary::at;
using summary::has_number;
using summary::number;
using summary::printf_text;

constexpr int kLabel = 15;  // the label column

void line(std::string& out, const std::string& label, const std::string& text) {
  out += printf_text("%-*s%s\n", kLabel, label.c_str(), text.c_str());
}

}  // namespace

std::string format_run_summary(const json& m) {
  std::string out;
  // The run.
  {
    std::string text =
        printf_text("%s: %s", at(m, {"scenario"}) ? m["scenario"].get<std::string>().c_str() : "?",
                    at(m, {"status"}) ? m["status"].get<std::string>().c_str() : "?");
    if (at(m, {"end_reason"})) text += " (end: " + m["end_reason"].get<std::string>() + ")";
    if (has_number(m, {"sim_time_s"}))
      text += printf_text(", %.6f s simulated", number(m, {"sim_time_s"}));
    if (has_number(m, {"host", "wall_time_s"}))
      text += printf_text(" in %.3f s", number(m, {"host", "wall_time_s"}));
    if (has_number(m, {"host", "realtime_factor"}))
      text += printf_text(" (%.4gx real time)", number(m, {"host", "realtime_factor"}));
    line(out, "run", text);
  }
  // Frames.
  if (const json* f = at(m, {"frames"})) {
    std::string text =
        printf_text("%llu done, %llu skipped of %llu started",
                    static_cast<unsigned long long>(f->value("count", uint64_t{0})),
                    static_cast<unsigned long long>(f->value("skipped", uint64_t{0})),
                    static_cast<unsigned long long>(f->value("started", uint64_t{0})));
    if (has_number(*f, {"fps"})) text += printf_text("; %.3f fps", number(*f, {"fps"}));
    line(out, "frames", text);
    if (has_number(*f, {"latency_ms", "p50"}))
      line(out, "latency",
           printf_text("p50 %.3f ms, p99 %.3f ms, max %.3f ms", number(*f, {"latency_ms", "p50"}),
                       number(*f, {"latency_ms", "p99"}), number(*f, {"latency_ms", "max"})));
    if (has_number(*f, {"period_ms", "mean"}))
      line(out, "period",
           printf_text("mean %.3f ms, std %.3f ms, p99 %.3f ms", number(*f, {"period_ms", "mean"}),
                       number(*f, {"period_ms", "std"}), number(*f, {"period_ms", "p99"})));
  }
  // The trajectory against the truth.
  if (has_number(m, {"slam", "ate_m", "rmse"})) {
    std::string text = printf_text("rmse %.3f mm", number(m, {"slam", "ate_m", "rmse"}) * 1e3);
    if (has_number(m, {"slam", "ate_rmse_percent_of_path"}) &&
        has_number(m, {"slam", "path_length_m"}))
      text += printf_text(", %.3f %% of the %.3f m path",
                          number(m, {"slam", "ate_rmse_percent_of_path"}),
                          number(m, {"slam", "path_length_m"}));
    if (has_number(m, {"slam", "alignment", "scale"}))
      text += printf_text(" (Sim(3) scale %.4f)", number(m, {"slam", "alignment", "scale"}));
    line(out, "ate", text);
  }
  // The CPU.
  if (has_number(m, {"cpu", "idle_fraction"}))
    line(out, "cpu",
         printf_text("busy %.2f %%, %.3f M instructions",
                     (1.0 - number(m, {"cpu", "idle_fraction"})) * 100.0,
                     number(m, {"cpu", "instructions"}) * 1e-6));
  // The DDR.
  if (has_number(m, {"ddr", "bandwidth_MBps"})) {
    std::string text = printf_text("%.3f MB/s", number(m, {"ddr", "bandwidth_MBps"}));
    if (has_number(m, {"ddr", "utilization"}))
      text += printf_text(", %.2f %% busy", number(m, {"ddr", "utilization"}) * 100.0);
    if (has_number(m, {"ddr", "row_hit_rate"}))
      text += printf_text(", row hits %.2f %%", number(m, {"ddr", "row_hit_rate"}) * 100.0);
    line(out, "ddr", text);
  }
  // The bus: every port, and the master that moved the most.
  if (const json* ports = at(m, {"bus", "ports"}); ports && ports->is_object()) {
    line(out, "bus", printf_text("%-8s %8s %12s", "port", "busy %", "MB/s"));
    for (const auto& [name, p] : ports->items()) {
      if (!has_number(p, {"utilization"}) || !has_number(p, {"bandwidth_MBps"})) continue;
      line(out, "",
           printf_text("%-8s %8.2f %12.3f", name.c_str(), number(p, {"utilization"}) * 100.0,
                       number(p, {"bandwidth_MBps"})));
    }
  }
  if (const json* masters = at(m, {"bus", "masters"}); masters && masters->is_object()) {
    const json* busiest = nullptr;
    std::string busiest_name;
    for (const auto& [name, master] : masters->items()) {
      if (!has_number(master, {"bytes"})) continue;
      if (!busiest || number(master, {"bytes"}) > number(*busiest, {"bytes"})) {
        busiest = &master;
        busiest_name = name;
      }
    }
    if (busiest && number(*busiest, {"bytes"}) > 0) {
      std::string text =
          printf_text("%s: %.3f MB/s", busiest_name.c_str(), number(*busiest, {"bandwidth_MBps"}));
      if (has_number(*busiest, {"latency_ns", "mean"}))
        text += printf_text(", latency mean %.3f ns", number(*busiest, {"latency_ns", "mean"}));
      line(out, "busiest", text);
    }
  }
  // The components the scenario has (the DMA engines, the IPs), each by its own line.
  for (const ComponentSection& c : component_sections()) {
    const json* figures = at(m, {c.name});
    if (!c.summary || !figures) continue;
    const std::string text = c.summary(*figures);
    if (!text.empty()) line(out, c.name, text);
  }
  return out;
}

}  // namespace vp
