#include "tsun/style/registry.h"

#include <fmt/format.h>

#include "tsun/core/error.h"

namespace tsun {

ParamSet StyleInfo::defaults() const {
  return defaults_of(params);
}

void StyleRegistry::add(StyleInfo info) {
  for (const StyleInfo& s : styles_)
    if (s.name == info.name || s.layer == info.layer)
      throw Failure(fmt::format("style '{}' registered twice (or its layer '{}' is taken)",
                                info.name, info.layer));
  if (!info.create) throw Failure(fmt::format("style '{}' has no factory", info.name));
  for (const ParamDecl& p : info.params) {
    if (p.doc.empty())
      throw Failure(
          fmt::format("style '{}': parameter '{}' has no documentation", info.name, p.name));
    if (p.type == ParamType::Float) {
      double v = std::get<double>(p.default_value);
      if (v < p.min || v > p.max)
        throw Failure(
            fmt::format("style '{}': default of '{}' is out of its range", info.name, p.name));
    }
  }
  styles_.push_back(std::move(info));
}

const StyleInfo* StyleRegistry::find(const std::string& name) const {
  for (const StyleInfo& s : styles_)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::string> StyleRegistry::names() const {
  std::vector<std::string> out;
  for (const StyleInfo& s : styles_) out.push_back(s.name);
  return out;
}

}  // namespace tsun
