#include "document.h"

#include <stdexcept>

namespace vp::config {

std::string SourceMap::where(const std::string& path) const {
  std::string p = path;
  while (true) {
    auto it = where_.find(p);
    if (it != where_.end()) return it->second;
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
