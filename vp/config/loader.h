// Loading a scenario file: YAML -> typed structs, strictly. Every problem is
// reported as "LOCATION: path.to.key: what is wrong", where LOCATION is
// FILE:LINE:COL for keys in the file and "--set k=v" for overrides.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "document.h"

namespace vp::config {

// All problems found in a scenario, one line each. Thrown before anything is
// simulated; the CLI prints the lines and exits with code 2.
class ScenarioError : public std::runtime_error {
 public:
  explicit ScenarioError(std::vector<std::string> lines);
  const std::vector<std::string>& lines() const { return lines_; }

 private:
  std::vector<std::string> lines_;
};

// Reads `file` into `document`, applies each "path.to.key=value" of
// `overrides` in order, checks every key, type, range and referenced file,
// then the document's cross-key rules. Throws ScenarioError listing every
// problem found.
void load_document(Document& document, const std::string& file,
                   const std::vector<std::string>& overrides = {});

// The `sweep:` section of a scenario file (sweep.h); empty when it has none.
// Throws ScenarioError naming file and line.
struct SweepSpec;
SweepSpec load_sweep(const std::string& file);

// The document as YAML with every default filled in, keys in declaration
// order, each with its documentation as a comment. Loading it gives the same
// document back.
std::string resolved_yaml(const Document& document);

// A reference of every key of documents like `document`: path, kind, default, limits, meaning.
std::string key_reference(const Document& document);

}  // namespace vp::config
