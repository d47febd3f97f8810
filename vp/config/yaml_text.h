// A scenario file's text read with yaml-cpp 0.7, and what it reports vaguely
// or not at all said at its line and key: a tab in the indentation, a
// second document (it would be ignored), a token that starts no node
// (0.7's LoadAll loops forever on it), nesting beyond its depth limit, a
// syntax error under the key that encloses it, a top level that is not a
// mapping. Throws ScenarioError (loader.h).
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace vp::config {

// The document's root (undefined for an empty file).
YAML::Node parse_scenario_text(const std::string& file, const std::string& text);

// For a YAML syntax error at `error_line` (0-based), the dotted key path
// that encloses it, from the indentation of the lines above.
std::string enclosing_key_path(const std::string& text, int error_line);

}  // namespace vp::config
