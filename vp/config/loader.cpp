#include "loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "binder.h"
#include "messages.h"
#include "sweep.h"
#include "yaml_text.h"

namespace vp::config {

ScenarioError::ScenarioError(std::vector<std::string> lines)
    : std::runtime_error(lines.empty() ? std::string("invalid scenario") : lines.front()),
      lines_(std::move(lines)) {}

namespace {

namespace fs = std::filesystem;
using messages::describe_node;
using messages::edit_distance;
using messages::format_limit;
using messages::join;
using messages::with_article;

// Shared state of one load: where things came from and what went wrong.
struct LoadContext {
  std::string file;                              // as given by the user
  fs::path base_dir;                             // referenced files are relative to it
  std::map<std::string, std::string> overrides;  // path -> "--set path=value"
  YAML::Node defaults;                           // the default scenario, when an override needs it
  const Document* document = nullptr;            // what is being loaded
  SourceMap* source = nullptr;
  std::vector<std::string> problems;
  std::vector<std::pair<int, int>> positions;  // (line, column) of each problem; (-1, -1) for --set

  void add(const std::string& text, int line = -1, int column = -1) {
    problems.push_back(text);
    positions.emplace_back(line, column);
  }
  // Problems in the order of the file (overrides first), each once.
  std::vector<std::string> sorted() const {
    std::vector<size_t> order(problems.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t a, size_t b) { return positions[a] < positions[b]; });
    std::vector<std::string> out;
    for (size_t i : order) {
      if (std::find(out.begin(), out.end(), problems[i]) == out.end()) out.push_back(problems[i]);
    }
    return out;
  }

  std::string override_origin(const std::string& path) const {
    // An override below this path (--set camera.width.x=1 makes camera.width a mapping).
    auto below = overrides.lower_bound(path + ".");
    if (below != overrides.end() && below->first.compare(0, path.size() + 1, path + ".") == 0) {
      return below->second;
    }
    std::string p = path;
    while (true) {
      auto it = overrides.find(p);
      if (it != overrides.end()) return it->second;
      auto dot = p.rfind('.');
      if (dot == std::string::npos) return {};
      p.resize(dot);
    }
  }

  std::string location(const std::string& path, const YAML::Mark& mark) const {
    std::string origin = override_origin(path);
    if (!origin.empty()) return origin;
    if (mark.is_null()) return file;
    return file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }

  void problem(const std::string& path, const YAML::Mark& mark, const std::string& what) {
    const bool from_file = override_origin(path).empty() && !mark.is_null();
    add(location(path, mark) + ": " + (path.empty() ? "(top level)" : path) + ": " + what,
        from_file ? mark.line : -1, from_file ? mark.column : -1);
  }
};

class Loader : public Binder {
 public:
  // `node` is the mapping for `path` (may be undefined/null: every key takes its default).
  Loader(LoadContext& ctx, const YAML::Node& node, std::string path, YAML::Mark where)
      : ctx_(ctx), path_(std::move(path)), where_(where) {
    if (!node.IsDefined() || node.IsNull()) return;
    if (!node.IsMap()) {
      ctx_.problem(path_, node.Mark(), "expected a mapping of keys, got " + describe_node(node));
      return;
    }
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) {
        ctx_.problem(path_, it->first.Mark(), "keys must be plain names");
        continue;
      }
      const std::string key = it->first.Scalar();
      auto dup = std::find_if(entries_.begin(), entries_.end(),
                              [&](const Entry& e) { return e.key == key; });
      if (dup != entries_.end()) {
        ctx_.problem(
            child(key.c_str()), it->first.Mark(),
            "duplicate key (first given at line " + std::to_string(dup->key_mark.line + 1) + ")");
        continue;
      }
      entries_.push_back(Entry{key, it->first.Mark(), it->second, false});
    }
  }

  // Unknown keys: everything in the mapping that no binding asked for.
  void finish() {
    for (const Entry& e : entries_) {
      if (e.used) continue;
      if (e.key == "<<") {
        ctx_.problem(child(e.key.c_str()), e.key_mark,
                     "YAML merge keys (<<) are not supported: write the keys out");
        continue;
      }
      std::string what = "unknown key '" + e.key + "'";
      std::string best;
      size_t best_distance = 3;
      for (const auto& k : known_) {
        size_t d = edit_distance(e.key, k);
        if (d < best_distance) best_distance = d, best = k;
      }
      if (!best.empty()) {
        what += " (did you mean '" + best + "'?)";
      } else {
        what += " (known here: " + join(known_, ", ") + ")";
      }
      ctx_.problem(child(e.key.c_str()), e.key_mark, what);
    }
  }

  void value(const FieldSpec& s) override {
    known_.emplace_back(s.key);
    Entry* e = take(s.key);
    const std::string path = child(s.key);
    if (!e) {
      if (s.required) ctx_.problem(path, where_, "required key is missing");
      return;
    }
    ctx_.source->set(path, ctx_.location(path, e->value.Mark()));
    const YAML::Node& n = e->value;
    const YAML::Mark mark = n.Mark();

    if (s.kind == Kind::ChoiceList || s.kind == Kind::NameList) {
      const bool names = s.kind == Kind::NameList;
      if (!n.IsSequence()) {
        ctx_.problem(path, mark,
                     "expected a list such as [" + (names ? "name" : join(s.choices, ", ")) +
                         "], got " + describe_node(n));
        return;
      }
      std::vector<std::string> out;
      for (size_t i = 0; i < n.size(); ++i) {
        const bool ok =
            n[i].IsScalar() && (names ? !n[i].Scalar().empty() : is_choice(s, n[i].Scalar()));
        if (!ok) {
          ctx_.problem(path + "." + std::to_string(i), n[i].Mark(),
                       (names ? std::string("expected a name")
                              : "expected one of " + join(s.choices, ", ")) +
                           ", got " + describe_node(n[i]));
          return;
        }
        out.push_back(n[i].Scalar());
      }
      *static_cast<std::vector<std::string>*>(s.target) = out;
      return;
    }
    if (n.IsNull() && s.kind == Kind::String && !s.required) {
      *static_cast<std::string*>(s.target) =
          "";  // an optional string left unset (how resolved YAML shows it)
      return;
    }
    if (!n.IsScalar()) {
      ctx_.problem(path, mark,
                   "expected " + with_article(kind_name(s.kind)) + ", got " + describe_node(n));
      return;
    }
    const std::string& text = n.Scalar();
    std::string why;
    // Parse, check the limits (in the field's own unit), store.
    auto assign = [&](auto parsed, auto numeric_of) {
      using T = typename decltype(parsed)::value_type;
      if (!parsed) return ctx_.problem(path, mark, why);
      if (!in_range(s, numeric_of(*parsed), path, mark)) return;
      *static_cast<T*>(s.target) = *parsed;
    };
    auto plain = [](auto v) { return static_cast<long double>(v); };
    switch (s.kind) {
      case Kind::Uint:
      case Kind::Address:
        return assign(parse_uint(text, &why), plain);
      case Kind::Int:
        return assign(parse_int(text, &why), plain);
      case Kind::Real:
        return assign(parse_real(text, &why), plain);
      case Kind::Bool:
        return assign(parse_bool(text, &why), [](bool) { return 0.0L; });
      case Kind::Duration:
        return assign(parse_duration(text, &why),
                      [](Duration d) { return static_cast<long double>(d.ps); });
      case Kind::Frequency:
        return assign(parse_frequency(text, &why),
                      [](Frequency f) { return static_cast<long double>(f.hz); });
      case Kind::ByteSize:
        return assign(parse_byte_size(text, &why),
                      [](ByteSize b) { return static_cast<long double>(b.bytes); });
      case Kind::String:
        if (text.empty()) return ctx_.problem(path, mark, "must not be empty");
        *static_cast<std::string*>(s.target) = text;
        return;
      case Kind::Choice:
        if (!is_choice(s, text)) {
          return ctx_.problem(path, mark,
                              "expected one of " + join(s.choices, ", ") + ", got '" + text + "'");
        }
        *static_cast<std::string*>(s.target) = text;
        return;
      case Kind::File: {
        if (text.empty()) return ctx_.problem(path, mark, "must name a file");
        fs::path p = fs::path(text).is_absolute() ? fs::path(text) : ctx_.base_dir / text;
        p = fs::absolute(p).lexically_normal();
        std::error_code ec;
        if (!fs::exists(p, ec)) {
          return ctx_.problem(path, mark,
                              "file '" + text + "' not found (looked for " + p.string() + ")");
        }
        if (!fs::is_regular_file(p, ec)) {
          return ctx_.problem(path, mark, "'" + p.string() + "' is not a regular file");
        }
        *static_cast<std::string*>(s.target) = p.string();
        return;
      }
      case Kind::ChoiceList:
      case Kind::NameList:
        break;
    }
  }

  void section(const char* key, const char*, const std::function<void(Binder&)>& body) override {
    known_.emplace_back(key);
    Entry* e = take(key);
    const std::string path = child(key);
    YAML::Node node = e ? e->value : YAML::Node();
    if (e) ctx_.source->set(path, ctx_.location(path, e->value.Mark()));
    Loader inner(ctx_, node, path, e ? e->value.Mark() : where_);
    body(inner);
    inner.finish();
  }

  void list(const char* key, const char*, const ListAccess& access) override {
    known_.emplace_back(key);
    Entry* e = take(key);
    if (!e || e->value.IsNull()) return;
    const std::string path = child(key);
    const YAML::Node& n = e->value;
    ctx_.source->set(path, ctx_.location(path, n.Mark()));
    if (!n.IsSequence()) {
      ctx_.problem(path, n.Mark(), "expected a list, got " + describe_node(n));
      return;
    }
    // A list in the file replaces the default list: every item starts from
    // the element defaults, not from the default list's items.
    access.resize(0);
    access.resize(n.size());
    for (size_t i = 0; i < n.size(); ++i) {
      const std::string item_path = path + "." + std::to_string(i);
      ctx_.source->set(item_path, ctx_.location(item_path, n[i].Mark()));
      if (!n[i].IsMap()) {
        ctx_.problem(item_path, n[i].Mark(),
                     "expected a mapping of keys, got " + describe_node(n[i]));
        continue;
      }
      Loader inner(ctx_, n[i], item_path, n[i].Mark());
      access.bind_element(inner, i);
      inner.finish();
    }
  }

 private:
  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    YAML::Node value;
    bool used;
  };

  Entry* take(const char* key) {
    for (Entry& e : entries_) {
      if (e.key == key) {
        e.used = true;
        return &e;
      }
    }
    return nullptr;
  }

  std::string child(const char* key) const { return path_.empty() ? key : path_ + "." + key; }

  static bool is_choice(const FieldSpec& s, const std::string& v) {
    return std::find(s.choices.begin(), s.choices.end(), v) != s.choices.end();
  }

  bool in_range(const FieldSpec& s, long double v, const std::string& path,
                const YAML::Mark& mark) {
    if (s.has_min && v < s.min) {
      ctx_.problem(
          path, mark,
          format_limit(s.kind, v) + " is below the minimum " + format_limit(s.kind, s.min));
      return false;
    }
    if (s.has_max && v > s.max) {
      ctx_.problem(
          path, mark,
          format_limit(s.kind, v) + " is above the maximum " + format_limit(s.kind, s.max));
      return false;
    }
    return true;
  }

  LoadContext& ctx_;
  std::string path_;
  YAML::Mark where_;
  std::vector<Entry> entries_;
  std::vector<std::string> known_;
};

// The node at dotted `path` in the default scenario written as YAML (undefined if none).
YAML::Node default_node(LoadContext& ctx, const std::string& path) {
  if (ctx.defaults.IsNull()) {
    ctx.defaults = YAML::Load(resolved_yaml(*ctx.document->fresh()));
  }
  YAML::Node cur;
  cur.reset(ctx.defaults);
  std::stringstream ss(path);
  for (std::string seg; std::getline(ss, seg, '.');) {
    const YAML::Node& c = cur;
    YAML::Node next = c.IsSequence() && std::all_of(seg.begin(), seg.end(), ::isdigit)
                          ? c[std::stoul(seg)]
                          : (c.IsMap() ? c[seg] : YAML::Node());
    if (!next.IsDefined()) return YAML::Node();
    cur.reset(next);
  }
  return cur;
}

// Applies one "path.to.key=value" to the document; the value is parsed as YAML
// so lists and mappings can be set too.
void apply_override(YAML::Node& root, const std::string& assignment, LoadContext& ctx) {
  const std::string origin = "--set " + assignment;
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    ctx.add(origin + ": expected path.to.key=value");
    return;
  }
  const std::string path = assignment.substr(0, eq);
  std::vector<std::string> segments;
  std::stringstream ss(path);
  for (std::string seg; std::getline(ss, seg, '.');) segments.push_back(seg);
  if (path.back() == '.' || std::any_of(segments.begin(), segments.end(),
                                        [](const std::string& s) { return s.empty(); })) {
    ctx.add(origin + ": " + path + ": empty key in path");
    return;
  }
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    ctx.add(origin + ": " + path + ": malformed value: " + e.msg);
    return;
  }

  if (!root.IsDefined() || root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  YAML::Node cur;
  cur.reset(root);
  std::string walked;
  for (size_t i = 0; i < segments.size(); ++i) {
    const std::string& seg = segments[i];
    walked += (walked.empty() ? "" : ".") + seg;
    const bool leaf = i + 1 == segments.size();
    if (cur.IsSequence()) {
      std::string why;
      auto index = parse_uint(seg, &why);
      if (!index || seg.rfind("0x", 0) == 0) {
        ctx.add(origin + ": " + walked + ": this is a list; expected an index, got '" + seg + "'");
        return;
      }
      if (*index > cur.size()) {
        ctx.add(origin + ": " + walked + ": index " + seg +
                " is past the end of the list (it has " + std::to_string(cur.size()) +
                " items; index " + std::to_string(cur.size()) + " adds one)");
        return;
      }
      if (*index == cur.size())
        cur.push_back(leaf ? value : YAML::Node(YAML::NodeType::Map));
      else if (leaf)
        cur[*index] = value;
      if (!leaf) {
        YAML::Node next = cur[*index];
        if (next.IsNull()) cur[*index] = YAML::Node(YAML::NodeType::Map);
        cur.reset(cur[*index]);
      }
    } else if (cur.IsMap()) {
      const YAML::Node& const_cur = cur;
      YAML::Node existing = const_cur[seg];
      if (leaf) {
        cur[seg] = value;
      } else {
        if (!existing.IsDefined() || existing.IsNull()) {
          // A numeric next segment ("traffic.0.name") goes into a list: the
          // default list when there is one (so --set platform.bus.ports.0.priority=1
          // changes one default port), else a new one. Otherwise a section.
          const std::string& next_seg = segments[i + 1];
          const bool numeric = std::all_of(next_seg.begin(), next_seg.end(), ::isdigit);
          YAML::Node fallback = default_node(ctx, walked);
          if (fallback.IsSequence() && !numeric) {
            ctx.add(origin + ": " + walked + "." + next_seg +
                    ": this is a list; expected an index, got '" + next_seg + "'");
            return;
          }
          if (numeric && fallback.IsSequence())
            cur[seg] = YAML::Clone(fallback);
          else
            cur[seg] = YAML::Node(numeric ? YAML::NodeType::Sequence : YAML::NodeType::Map);
        }
        YAML::Node next = cur[seg];
        if (next.IsScalar()) {
          ctx.add(origin + ": " + walked + ": is a value, not a section");
          return;
        }
        cur.reset(next);
      }
    } else {
      ctx.add(origin + ": " + walked + ": is a value, not a section");
      return;
    }
  }
  ctx.overrides[path] = origin;
}

}  // namespace

void load_document(Document& scenario, const std::string& file,
                   const std::vector<std::string>& overrides) {
  scenario.file = file;
  scenario.name = fs::path(file).stem().string();
  scenario.source.set_file(file);

  LoadContext ctx;
  ctx.file = file;
  ctx.base_dir = fs::absolute(fs::path(file)).parent_path();
  ctx.document = &scenario;
  ctx.source = &scenario.source;

  std::error_code ec;
  if (!fs::exists(file, ec)) throw ScenarioError({file + ": scenario file not found"});
  if (!fs::is_regular_file(file, ec)) throw ScenarioError({file + ": not a regular file"});

  std::ifstream in(file, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (!in.good() && !in.eof()) throw ScenarioError({file + ": cannot read the scenario file"});
  const std::string text = buffer.str();

  YAML::Node root = parse_scenario_text(file, text);
  for (const auto& assignment : overrides) apply_override(root, assignment, ctx);
  // `sweep:` is read by `slamvp sweep` (sweep.h); a run checks its shape and
  // runs the scenario as written.
  if (root.IsMap() && root["sweep"]) {
    std::vector<std::string> problems;
    parse_sweep(root["sweep"], file, problems);
    for (const auto& p : problems) ctx.add(p, root["sweep"].Mark().line);
    root.remove("sweep");
  }

  Loader loader(ctx, root, "", YAML::Mark());
  scenario.bind(loader);
  loader.finish();
  if (!ctx.problems.empty()) throw ScenarioError(ctx.sorted());

  auto derived = scenario.derive();
  if (!derived.empty()) throw ScenarioError(derived);
  auto cross = scenario.validate();
  if (!cross.empty()) throw ScenarioError(cross);
}

SweepSpec load_sweep(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw ScenarioError({file + ": " + e.msg});
  }
  std::vector<std::string> problems;
  SweepSpec spec;
  if (root.IsMap() && root["sweep"]) spec = parse_sweep(root["sweep"], file, problems);
  if (!problems.empty()) throw ScenarioError(problems);
  return spec;
}

}  // namespace vp::config
