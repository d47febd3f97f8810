// Messages follow SystemC's sc_report_handler conventions: a message type per
// component ("slamvp/bus"), SC_WARNING for surprises the run survives,
// SC_ERROR for faults that end the run. The handler installed here prints
// one line per message and turns errors into exceptions that the run loop
// catches, so a fault ends the run with its cause and a non-zero exit.
#pragma once

#include <string>
#include <systemc>

namespace vp {

// Message types.
inline constexpr const char* kMsgRun = "slamvp/run";
inline constexpr const char* kMsgBus = "slamvp/bus";
inline constexpr const char* kMsgMemory = "slamvp/memory";
inline constexpr const char* kMsgTraffic = "slamvp/traffic";
inline constexpr const char* kMsgCamera = "slamvp/camera";

// Installs the one-line handler. Warnings go to stderr unless `quiet`;
// infos are dropped unless `verbose`; errors and fatals throw sc_report.
void install_report_handler(bool quiet, bool verbose);

// Report helpers taking std::string.
void report_warning(const char* type, const std::string& message);
[[noreturn]] void report_error(const char* type, const std::string& message);

// The simulated time as text for messages: "at 12.345678 ms".
std::string time_text(const sc_core::sc_time& t);

}  // namespace vp
