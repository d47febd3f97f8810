// The loader's words for what is wrong: the known key nearest a misspelt
// one, an article, a YAML node as the user wrote it, a limit in its key's
// unit.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>
#include <vector>

#include "binder.h"

namespace vp::config::messages {

// Levenshtein distance: the "did you mean" of an unknown key.
size_t edit_distance(const std::string& a, const std::string& b);
std::string join(const std::vector<std::string>& items, const char* sep);
std::string with_article(const std::string& noun);  // "a key", "an address"
std::string describe_node(const YAML::Node& n);     // "a mapping", "'5 ms'", ...
std::string format_limit(Kind kind, long double v);

}  // namespace vp::config::messages
