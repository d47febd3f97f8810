#include "report.h"

#include <cstdio>
#include <stdexcept>

#include "clock.h"

namespace vp {

namespace {
bool g_quiet = false;
bool g_verbose = false;

void one_line_handler(const sc_core::sc_report& report, const sc_core::sc_actions& actions) {
  (void)actions;
  switch (report.get_severity()) {
    case sc_core::SC_INFO:
      if (g_verbose)
        std::fprintf(stderr, "slamvp: info: %s: %s\n", report.get_msg_type(), report.get_msg());
      return;
    case sc_core::SC_WARNING:
      if (!g_quiet)
        std::fprintf(stderr, "slamvp: warning: %s: %s\n", report.get_msg_type(), report.get_msg());
      return;
    default:
      // Error or fatal: the run loop catches this and reports it once.
      throw report;
  }
}
}  // namespace

void install_report_handler(bool quiet, bool verbose) {
  g_quiet = quiet;
  g_verbose = verbose;
  sc_core::sc_report_handler::set_handler(one_line_handler);
}

void report_warning(const char* type, const std::string& message) {
  SC_REPORT_WARNING(type, message.c_str());
}

void report_error(const char* type, const std::string& message) {
  SC_REPORT_ERROR(type, message.c_str());
  throw std::logic_error(message);  // not reached: the handler throws
}

std::string time_text(const sc_core::sc_time& t) {
  return "at " + format_duration(Duration{to_ps(t)});
}

}  // namespace vp
