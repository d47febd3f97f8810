#include "yaml_text.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <sstream>
#include <tuple>
#include <vector>

#include "loader.h"
#include "messages.h"

namespace vp::config {

namespace {

// Where each YAML document of a stream starts and where its first node is,
// from yaml-cpp's event parser. The documents are counted with a loop of our
// own: yaml-cpp 0.7's LoadAll loops forever, allocating, when a document
// makes no progress (a stray ',' at the top level: jbeder/yaml-cpp#1040,
// fixed upstream by PR #1319, not in Debian 12's 0.7).
struct DocumentMarks : YAML::EventHandler {
  struct Document {
    YAML::Mark start, first_node;
    bool has_node = false;
  };
  std::vector<Document> documents;

  void OnDocumentStart(const YAML::Mark& mark) override { documents.push_back({mark, mark}); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (!documents.empty() && !documents.back().has_node) {
      documents.back().first_node = mark;
      documents.back().has_node = true;
    }
  }
};

}  // namespace

std::string enclosing_key_path(const std::string& text, int error_line) {
  std::vector<std::string> lines;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) lines.push_back(l);
  std::vector<std::string> keys;
  int limit = 1 << 30;
  for (int i = std::min(error_line, static_cast<int>(lines.size()) - 1); i >= 0; --i) {
    const std::string& l = lines[i];
    size_t indent = l.find_first_not_of(' ');
    if (indent == std::string::npos || l[indent] == '#') continue;
    size_t key_start = indent;
    if (l[indent] == '-') key_start = l.find_first_not_of(' ', indent + 1);
    if (key_start == std::string::npos) continue;
    if (static_cast<int>(indent) >= limit) continue;
    size_t colon = l.find(':', key_start);
    if (colon == std::string::npos) {
      if (static_cast<int>(indent) < limit && l[indent] != '-') limit = static_cast<int>(indent);
      continue;
    }
    std::string key = l.substr(key_start, colon - key_start);
    if (key.find_first_of(" {[\"'") != std::string::npos) continue;
    keys.push_back(key);
    limit = static_cast<int>(indent);
    if (indent == 0) break;
  }
  std::reverse(keys.begin(), keys.end());
  return messages::join(keys, ".");
}

YAML::Node parse_scenario_text(const std::string& file, const std::string& text) {
  // Tabs in indentation: yaml-cpp would say only "illegal map value".
  {
    std::istringstream lines(text);
    std::string line;
    for (int number = 0; std::getline(lines, line); ++number) {
      const size_t indent = line.find_first_not_of(" \t");
      const size_t tab = line.find('\t');
      if (tab != std::string::npos && (indent == std::string::npos || tab < indent)) {
        // The section the line is in (the line's own key would carry the tab).
        const std::string path = number > 0 ? enclosing_key_path(text, number - 1) : "";
        throw ScenarioError({file + ":" + std::to_string(number + 1) + ":" +
                             std::to_string(tab + 1) + ": " +
                             (path.empty() ? "(top level)" : path) +
                             ": a tab in the indentation (YAML indents with spaces)"});
      }
    }
  }
  YAML::Node root;
  try {
    // At most two documents are parsed: the scenario and, if there is
    // one, the second that would be silently ignored.
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentMarks marks;
    while (marks.documents.size() < 2 && parser.HandleNextDocument(marks)) {
    }
    if (marks.documents.size() == 2) {
      const auto& [first, second] = std::tie(marks.documents[0], marks.documents[1]);
      const YAML::Mark m = second.start.pos == first.start.pos ? first.start : second.first_node;
      const std::string at = file + ":" + std::to_string(m.line + 1) + ":" +
                             std::to_string(m.column + 1) + ": (top level): ";
      if (second.start.pos == first.start.pos) {
        // yaml-cpp read nothing: a token that starts no node (it would load as null).
        const char token = static_cast<size_t>(m.pos) < text.size() ? text[m.pos] : ' ';
        throw ScenarioError(
            {at + "malformed YAML: '" + std::string(1, token) + "' where a node should start"});
      }
      // "---" or "..." and more: the rest would be silently ignored.
      throw ScenarioError(
          {at + "a second YAML document: a scenario is one document (remove the '---' or "
                "'...' before it)"});
    }
    if (!marks.documents.empty()) root = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {
    throw ScenarioError({file + ":" + std::to_string(e.mark.line + 1) + ":" +
                         std::to_string(e.mark.column + 1) + ": (top level): nested more than " +
                         std::to_string(e.depth()) + " levels deep (yaml-cpp's limit)"});
  } catch (const YAML::ParserException& e) {
    std::string path = enclosing_key_path(text, e.mark.line);
    throw ScenarioError({file + ":" + std::to_string(e.mark.line + 1) + ":" +
                         std::to_string(e.mark.column + 1) + ": " +
                         (path.empty() ? "(top level)" : path) + ": malformed YAML: " + e.msg});
  }
  if (root.IsDefined() && !root.IsNull() && !root.IsMap()) {
    throw ScenarioError(
        {file + ":" + std::to_string(root.Mark().line + 1) + ":" +
         std::to_string(root.Mark().column + 1) +
         ": (top level): a scenario is a mapping of sections (platform, camera, traffic, run)"});
  }
  return root;
}

}  // namespace vp::config
