#include "document.h"

#include <stdexcept>

namespace vp::config {

std::string SourceMap::where(const std::string& path) const {
  std::string p = path;
  while (true) {
    auto it = where_.find(p);
    // A section made by an override is not where a key left at its default
    // lives: --set camera.width=1 says nothing about camera.h_total.
    const bool override_of_another_key =
        p != path && it != where_.end() && it->second.compare(0, 6, "--set ") == 0;
    if (it != where_.end() && !override_of_another_key) return it->second;
    auto dot = p.rfind('.');
    if (dot == std::string::npos) break;
    p.resize(dot);
  }
  return file_;
}

ComponentConfigs::ComponentConfigs(const ComponentConfigs& other) {
  *this = other;
}

ComponentConfigs& ComponentConfigs::operator=(const ComponentConfigs& other) {
  if (this == &other) return *this;
  configs_.clear();
  for (const auto& [name, config] : other.configs_) configs_.emplace_back(name, config->clone());
  return *this;
}

void ComponentConfigs::add(const std::string& name, std::unique_ptr<ComponentConfig> config) {
  if (find(name)) throw std::logic_error("component configuration '" + name + "' added twice");
  configs_.emplace_back(name, std::move(config));
}

ComponentConfig* ComponentConfigs::find(const std::string& name) {
  for (auto& [n, c] : configs_)
    if (n == name) return c.get();
  return nullptr;
}

const ComponentConfig* ComponentConfigs::find(const std::string& name) const {
  return const_cast<ComponentConfigs*>(this)->find(name);
}

}  // namespace vp::config
