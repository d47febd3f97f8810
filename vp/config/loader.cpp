#include "loader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "binder.h"
#include "sweep.h"

namespace vp::config {

ScenarioError::ScenarioError(std::vector<std::string> lines)
    : std::runtime_error(lines.empty() ? std::string("invalid scenario") : lines.front()),
      lines_(std::move(lines)) {}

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

namespace fs = std::filesystem;

size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diag = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? sep : "") + items[i];
  return out;
}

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

std::string with_article(const std::string& noun) {
  return (std::string("aeiou").find(noun[0]) != std::string::npos ? "an " : "a ") + noun;
}

std::string describe_node(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    default:
      return "an undefined value";
  }
}

std::string format_limit(Kind kind, long double v) {
  switch (kind) {
    case Kind::Duration:
      return format_duration(Duration{static_cast<uint64_t>(v)});
    case Kind::Frequency:
      return format_frequency(Frequency{static_cast<uint64_t>(v)});
    case Kind::ByteSize:
      return format_byte_size(ByteSize{static_cast<uint64_t>(v)});
    case Kind::Address:
      return format_hex(static_cast<uint64_t>(v));
    case Kind::Real:
      return format_real(static_cast<double>(v));
    default: {
      std::ostringstream s;
      s << static_cast<long long>(v);
      return s.str();
    }
  }
}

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

// For a YAML syntax error, the key path that encloses the error line, worked
// out from the indentation of the lines above it.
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
  return join(keys, ".");
}

class Emitter : public Binder {
 public:
  explicit Emitter(YAML::Emitter& out) : out_(out) {}

  void value(const FieldSpec& s) override {
    out_ << YAML::Key << s.key << YAML::Value;
    switch (s.kind) {
      case Kind::Uint:
        out_ << *static_cast<uint64_t*>(s.target);
        break;
      case Kind::Int:
        out_ << *static_cast<int64_t*>(s.target);
        break;
      case Kind::Real:
        out_ << format_real(*static_cast<double*>(s.target));
        break;
      case Kind::Bool:
        out_ << (*static_cast<bool*>(s.target) ? "true" : "false");
        break;
      case Kind::String:
      case Kind::Choice:
      case Kind::File: {
        const auto& v = *static_cast<std::string*>(s.target);
        if (v.empty())
          out_ << YAML::Null;
        else
          out_ << YAML::DoubleQuoted << v;
        break;
      }
      case Kind::ChoiceList:
      case Kind::NameList: {
        out_ << YAML::Flow << YAML::BeginSeq;
        for (const auto& v : *static_cast<std::vector<std::string>*>(s.target)) out_ << v;
        out_ << YAML::EndSeq;
        break;
      }
      case Kind::Duration:
        out_ << format_duration(*static_cast<Duration*>(s.target));
        break;
      case Kind::Frequency:
        out_ << format_frequency(*static_cast<Frequency*>(s.target));
        break;
      case Kind::ByteSize:
        out_ << format_byte_size(*static_cast<ByteSize*>(s.target));
        break;
      case Kind::Address:
        out_ << format_hex(*static_cast<uint64_t*>(s.target));
        break;
    }
    if (*s.doc) out_ << YAML::Comment(s.doc);
  }

  void section(const char* key, const char* doc,
               const std::function<void(Binder&)>& body) override {
    out_ << YAML::Key << key;
    if (*doc) out_ << YAML::Comment(doc);
    out_ << YAML::Value << YAML::BeginMap;
    body(*this);
    out_ << YAML::EndMap;
  }

  void list(const char* key, const char* doc, const ListAccess& access) override {
    out_ << YAML::Key << key;
    if (access.size() == 0) {
      out_ << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
      if (*doc) out_ << YAML::Comment(doc);
      return;
    }
    if (*doc) out_ << YAML::Comment(doc);
    out_ << YAML::Value;
    out_ << YAML::BeginSeq;
    for (size_t i = 0; i < access.size(); ++i) {
      out_ << YAML::BeginMap;
      access.bind_element(*this, i);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
  }

 private:
  YAML::Emitter& out_;
};

// Walks the bindings of a default scenario and lists every key.
class Reference : public Binder {
 public:
  explicit Reference(std::ostringstream& out, std::string prefix = {})
      : out_(out), prefix_(std::move(prefix)) {}

  void value(const FieldSpec& s) override {
    YAML::Emitter e;
    e << YAML::BeginMap;
    FieldSpec quiet = s;
    quiet.doc = "";
    Emitter(e).value(quiet);
    e << YAML::EndMap;
    std::string shown = e.c_str();
    shown = shown.substr(shown.find(':') + 1);
    while (!shown.empty() && shown.front() == ' ') shown.erase(0, 1);
    out_ << prefix_ << s.key << "  (" << kind_name(s.kind);
    if (!s.choices.empty()) out_ << ": " << join(s.choices, "|");
    if (s.has_min || s.has_max) {
      out_ << ", " << (s.has_min ? format_limit(s.kind, s.min) : std::string("-")) << " .. "
           << (s.has_max ? format_limit(s.kind, s.max) : std::string("-"));
    }
    out_ << ")  default: " << (s.required ? std::string("(required)") : shown) << "\n      "
         << s.doc << "\n";
  }

  void section(const char* key, const char*, const std::function<void(Binder&)>& body) override {
    Reference inner(out_, prefix_ + key + ".");
    body(inner);
  }

  void list(const char* key, const char* doc, const ListAccess& access) override {
    out_ << prefix_ << key << "  (list)  " << doc << "\n";
    // Show the keys of one default element.
    access.resize(1);
    Reference inner(out_, prefix_ + key + ".N.");
    access.bind_element(inner, 0);
    access.resize(0);
  }

 private:
  std::ostringstream& out_;
  std::string prefix_;
};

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

std::string resolved_yaml(const Document& scenario) {
  const std::unique_ptr<Document> copy = scenario.copy();  // binders take mutable references
  YAML::Emitter out;
  out.SetIndent(2);
  out << YAML::Comment("scenario '" + scenario.name + "' as run: every key, defaults filled in");
  out << YAML::BeginMap;
  Emitter emitter(out);
  copy->bind(emitter);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::string key_reference(const Document& document) {
  const std::unique_ptr<Document> defaults = document.fresh();
  std::ostringstream out;
  Reference ref(out);
  defaults->bind(ref);
  return out.str();
}

}  // namespace vp::config
