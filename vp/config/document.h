// What the loader fills from a scenario file, independent of what the file
// describes: a root whose keys a bind() function declares, where each key
// came from, the cross-key rules, and the configurations of components a
// platform registers (their sections, looked up by name).
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "binder.h"

namespace vp::config {

// Where each key of a loaded scenario came from: "file:line:col" for keys in
// the file, "--set k=v" for overrides. Keys left at their default are absent.
class SourceMap {
 public:
  void set(const std::string& path, const std::string& location) { where_[path] = location; }
  // The most specific known origin of `path` (falls back to its parents, then
  // to the scenario file itself).
  std::string where(const std::string& path) const;
  // Whether the scenario (file or --set) gave `path` itself.
  bool has(const std::string& path) const { return where_.count(path) != 0; }
  void set_file(std::string file) { file_ = std::move(file); }

 private:
  std::string file_;
  std::map<std::string, std::string> where_;
};

// Problems found by cross-key rules, one line each in the loader's format,
// located at the key that has to change.
class Problems {
 public:
  explicit Problems(const SourceMap& source) : source_(source) {}
  void add(const std::string& path, const std::string& what) {
    lines_.push_back(source_.where(path) + ": " + path + ": " + what);
  }
  std::vector<std::string> take() { return std::move(lines_); }

 private:
  const SourceMap& source_;
  std::vector<std::string> lines_;
};

// One component's configuration, held without the scenario knowing its type.
class ComponentConfig {
 public:
  virtual ~ComponentConfig() = default;
  virtual void bind(Binder& b) = 0;
  virtual std::unique_ptr<ComponentConfig> clone() const = 0;
  virtual bool enabled() const = 0;
};

namespace detail {
template <class T>
void bind_config(Binder& b, T& v) {
  bind(b, v);  // the component's own, found by argument-dependent lookup
}
}  // namespace detail

// A component's config struct T (with `bool enabled` and a bind(Binder&, T&)).
template <class T>
class ConfigOf : public ComponentConfig {
 public:
  T value;
  void bind(Binder& b) override { detail::bind_config(b, value); }
  std::unique_ptr<ComponentConfig> clone() const override {
    return std::make_unique<ConfigOf<T>>(*this);
  }
  bool enabled() const override { return value.enabled; }
};

// The configurations of the registered components, by name, in registration order.
class ComponentConfigs {
 public:
  ComponentConfigs() = default;
  ComponentConfigs(const ComponentConfigs& other);
  ComponentConfigs& operator=(const ComponentConfigs& other);
  ComponentConfigs(ComponentConfigs&&) = default;
  ComponentConfigs& operator=(ComponentConfigs&&) = default;

  void add(const std::string& name, std::unique_ptr<ComponentConfig> config);
  ComponentConfig* find(const std::string& name);
  const ComponentConfig* find(const std::string& name) const;
  bool enabled(const std::string& name) const {
    const ComponentConfig* c = find(name);
    return c && c->enabled();
  }
  // The config struct of component `name` (throws std::out_of_range if absent or not a T).
  template <class T>
  T& get(const std::string& name) {
    auto* c = dynamic_cast<ConfigOf<T>*>(find(name));
    if (!c) throw std::out_of_range("no component configuration '" + name + "' of that type");
    return c->value;
  }
  template <class T>
  const T& get(const std::string& name) const {
    return const_cast<ComponentConfigs*>(this)->get<T>(name);
  }

 private:
  std::vector<std::pair<std::string, std::unique_ptr<ComponentConfig>>> configs_;
};

// The root of a scenario file.
class Document {
 public:
  virtual ~Document() = default;
  std::string name;  // the file's stem
  std::string file;  // the file as given
  SourceMap source;

  virtual void bind(Binder& b) = 0;
  // The same kind of document with every default (for defaults and the key reference).
  virtual std::unique_ptr<Document> fresh() const = 0;
  virtual std::unique_ptr<Document> copy() const = 0;
  // Values derived from others when the scenario leaves them out (run after
  // loading, before validate); each problem one line.
  virtual std::vector<std::string> derive() { return {}; }
  // The rules that involve more than one key; each problem one line.
  virtual std::vector<std::string> validate() const { return {}; }
};

}  // namespace vp::config
