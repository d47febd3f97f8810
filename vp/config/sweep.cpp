#include "sweep.h"

#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <stdexcept>

namespace vp::config {

namespace {

std::string at(const std::string& file, const YAML::Mark& m, const std::string& path) {
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1) + ": " +
         path + ": ";
}

// A value as `--set` reads it: a scalar as written, anything else as flow YAML.
std::string as_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter out;
  out.SetMapFormat(YAML::Flow);
  out.SetSeqFormat(YAML::Flow);
  out << n;
  return out.c_str();
}

void read_axes(const YAML::Node& node, const std::string& file, const std::string& path,
               std::vector<SweepAxis>& axes, std::vector<std::string>& problems) {
  if (!node.IsMap()) {
    problems.push_back(at(file, node.Mark(), path) +
                       "expected a mapping of scenario keys to lists of values");
    return;
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.as<std::string>("");
    const YAML::Node list = it->second;
    if (!list.IsSequence() || list.size() == 0) {
      problems.push_back(at(file, list.Mark(), path + "." + key) +
                         "expected a non-empty list of values");
      continue;
    }
    SweepAxis axis{key, {}};
    for (const auto& v : list) axis.values.push_back(as_text(v));
    axes.push_back(std::move(axis));
  }
}

// Characters a directory name keeps; the rest become '_'.
std::string safe(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '-' || c == '+' || c == '_';
    out += keep ? c : '_';
  }
  return out;
}

// The shortest dotted suffix of each key that no other key ends with.
std::vector<std::string> short_keys(const std::vector<std::string>& keys) {
  std::vector<std::string> out;
  for (const std::string& k : keys) {
    std::string suffix = k;
    for (size_t pos = k.size(); pos != std::string::npos && pos > 0;) {
      pos = k.rfind('.', pos - 1);
      const std::string cand = pos == std::string::npos ? k : k.substr(pos + 1);
      bool unique = true;
      for (const std::string& other : keys) {
        if (&other == &k) continue;
        if (other == cand || (other.size() > cand.size() &&
                              other.compare(other.size() - cand.size(), cand.size(), cand) == 0 &&
                              other[other.size() - cand.size() - 1] == '.'))
          unique = false;
      }
      if (unique) {
        suffix = cand;
        break;
      }
    }
    out.push_back(suffix);
  }
  return out;
}

}  // namespace

std::vector<std::string> SweepSpec::keys() const {
  std::vector<std::string> out;
  for (const auto& a : grid) out.push_back(a.key);
  for (const auto& a : zip) out.push_back(a.key);
  return out;
}

std::vector<std::string> SweepPoint::overrides() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : values) out.push_back(k + "=" + v);
  return out;
}

SweepSpec parse_sweep(const YAML::Node& node, const std::string& file,
                      std::vector<std::string>& problems) {
  SweepSpec spec;
  if (node.IsNull()) return spec;
  if (!node.IsMap()) {
    problems.push_back(at(file, node.Mark(), "sweep") +
                       "expected a mapping with grid, zip and metrics");
    return spec;
  }
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = it->first.as<std::string>("");
    if (key == "grid") {
      read_axes(it->second, file, "sweep.grid", spec.grid, problems);
    } else if (key == "zip") {
      read_axes(it->second, file, "sweep.zip", spec.zip, problems);
    } else if (key == "metrics") {
      const YAML::Node list = it->second;
      bool ok = list.IsSequence();
      if (ok)
        for (const auto& m : list) ok = ok && m.IsScalar();
      if (!ok) {
        problems.push_back(at(file, list.Mark(), "sweep.metrics") +
                           "expected a list of metrics.json paths (frames.fps, ...)");
        continue;
      }
      for (const auto& m : list) spec.metrics.push_back(m.Scalar());
    } else {
      problems.push_back(at(file, it->first.Mark(), "sweep." + key) + "unknown key '" + key +
                         "' (known here: grid, zip, metrics)");
    }
  }
  if (!spec.zip.empty()) {
    for (const auto& a : spec.zip)
      if (a.values.size() != spec.zip.front().values.size())
        problems.push_back(at(file, node["zip"].Mark(), "sweep.zip") + "'" + a.key + "' has " +
                           std::to_string(a.values.size()) + " values, '" + spec.zip.front().key +
                           "' " + std::to_string(spec.zip.front().values.size()) +
                           ": zip lists go together and must be as long");
  }
  return spec;
}

SweepAxis parse_axis(const std::string& option, const std::string& text) {
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw std::invalid_argument(option + " " + text + ": expected KEY=VALUE1,VALUE2,...");
  SweepAxis axis{text.substr(0, eq), {}};
  std::string cur;
  int depth = 0;
  char quote = 0;
  for (char c : text.substr(eq + 1)) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == ',' && depth == 0) {
      axis.values.push_back(cur);
      cur.clear();
      continue;
    }
    cur += c;
  }
  axis.values.push_back(cur);
  for (const auto& v : axis.values)
    if (v.empty()) throw std::invalid_argument(option + " " + text + ": an empty value");
  return axis;
}

std::vector<SweepPoint> expand(const SweepSpec& spec) {
  std::set<std::string> seen;
  for (const auto& key : spec.keys())
    if (!seen.insert(key).second) throw std::invalid_argument("sweep: '" + key + "' swept twice");
  for (const auto* axes : {&spec.grid, &spec.zip})
    for (const auto& a : *axes) {
      std::set<std::string> values;
      for (const auto& v : a.values)
        if (!values.insert(v).second)
          throw std::invalid_argument("sweep: '" + a.key + "' lists the value '" + v + "' twice");
    }
  const size_t steps = spec.zip.empty() ? 1 : spec.zip.front().values.size();
  for (const auto& a : spec.zip)
    if (a.values.size() != steps)
      throw std::invalid_argument("sweep: zip '" + a.key + "' has " +
                                  std::to_string(a.values.size()) + " values, '" +
                                  spec.zip.front().key + "' " + std::to_string(steps));
  std::vector<std::vector<std::pair<std::string, std::string>>> points{{}};
  for (const auto& a : spec.grid) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& p : points)
      for (const auto& v : a.values) {
        next.push_back(p);
        next.back().emplace_back(a.key, v);
      }
    points = std::move(next);
  }
  if (!spec.zip.empty()) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& p : points)
      for (size_t i = 0; i < steps; ++i) {
        next.push_back(p);
        for (const auto& a : spec.zip) next.back().emplace_back(a.key, a.values[i]);
      }
    points = std::move(next);
  }
  const std::vector<std::string> shorts = short_keys(spec.keys());
  std::vector<SweepPoint> out;
  std::map<std::string, int> names;
  for (auto& values : points) {
    SweepPoint p;
    for (size_t i = 0; i < values.size(); ++i)
      p.name += (i ? "," : "") + safe(shorts[i]) + "=" + safe(values[i].second);
    if (p.name.empty()) p.name = "base";
    // Two values that read alike once made safe ("a/b", "a_b"): number the later ones.
    if (int n = names[p.name]++; n > 0) p.name += "~" + std::to_string(n);
    p.values = std::move(values);
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace vp::config
