// What a run-summary line reads of metrics.json, for the run summary
// (vp/top/run_summary.h) and the components' own lines
// (ComponentSection::summary): a number at a path that may be missing, and
// printf-style text.
#pragma once

#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>

namespace vp::summary {

// The value at `path`, or nullptr when any step is missing or null.
const nlohmann::json* at(const nlohmann::json& j, std::initializer_list<const char*> path);
bool has_number(const nlohmann::json& j, std::initializer_list<const char*> path);
// The number at `path` (has_number must hold).
double number(const nlohmann::json& j, std::initializer_list<const char*> path);
std::string printf_text(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace vp::summary
