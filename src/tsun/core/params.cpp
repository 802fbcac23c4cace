#include "tsun/core/params.h"

#include <fmt/format.h>

#include "tsun/core/error.h"

namespace tsun {

ParamDecl ParamDecl::real(std::string name, double def, double min, double max, std::string doc) {
  return {std::move(name), ParamType::Float, def, min, max, std::move(doc), {}};
}
ParamDecl ParamDecl::integer(std::string name, int64_t def, int64_t min, int64_t max,
                             std::string doc) {
  return {std::move(name), ParamType::Int, def, double(min), double(max), std::move(doc), {}};
}
ParamDecl ParamDecl::boolean(std::string name, bool def, std::string doc) {
  return {std::move(name), ParamType::Bool, def, 0, 1, std::move(doc), {}};
}
ParamDecl ParamDecl::choice(std::string name, std::string def, std::vector<std::string> choices,
                            std::string doc) {
  return {std::move(name), ParamType::Choice, std::move(def), 0, 0,
          std::move(doc),  std::move(choices)};
}

ParamDecl ParamDecl::color(std::string name, Rgb def, std::string doc) {
  return {std::move(name), ParamType::Color, def, 0, 1, std::move(doc), {}};
}

ParamDecl ParamDecl::path(std::string name, std::string doc) {
  return {std::move(name), ParamType::Path, std::string(), 0, 0, std::move(doc), {}};
}

std::string to_string(ParamType type) {
  switch (type) {
    case ParamType::Float:
      return "float";
    case ParamType::Int:
      return "int";
    case ParamType::Bool:
      return "bool";
    case ParamType::Choice:
      return "choice";
    case ParamType::Color:
      return "color";
    case ParamType::Path:
      return "path";
  }
  return "?";
}

std::string range_of(const ParamDecl& p) {
  if (p.type == ParamType::Float || p.type == ParamType::Int || p.type == ParamType::Color)
    return fmt::format("[{:g}, {:g}]", p.min, p.max);
  if (p.type == ParamType::Choice) {
    std::string out;
    for (const std::string& c : p.choices) out += (out.empty() ? "" : "|") + c;
    return out;
  }
  return {};
}

std::string to_string(const ParamValue& value) {
  struct Visitor {
    std::string operator()(double v) const { return fmt::format("{:g}", v); }
    std::string operator()(int64_t v) const { return fmt::format("{}", v); }
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(const std::string& v) const { return v; }
    std::string operator()(const Rgb& v) const {
      return fmt::format("[{:g}, {:g}, {:g}]", v[0], v[1], v[2]);
    }
  };
  return std::visit(Visitor{}, value);
}

const ParamValue& ParamSet::get(const std::string& name) const {
  auto it = values_.find(name);
  // A style asking for a parameter it never declared is a bug in the style, not the scene.
  if (it == values_.end()) throw Failure(fmt::format("parameter '{}' was not declared", name));
  return it->second;
}
double ParamSet::real(const std::string& name) const {
  return std::get<double>(get(name));
}
int64_t ParamSet::integer(const std::string& name) const {
  return std::get<int64_t>(get(name));
}
bool ParamSet::boolean(const std::string& name) const {
  return std::get<bool>(get(name));
}
const std::string& ParamSet::choice(const std::string& name) const {
  return std::get<std::string>(get(name));
}
Rgb ParamSet::color(const std::string& name) const {
  return std::get<Rgb>(get(name));
}
const std::string& ParamSet::path(const std::string& name) const {
  return std::get<std::string>(get(name));
}

ParamSet defaults_of(const std::vector<ParamDecl>& decls) {
  ParamSet set;
  for (const ParamDecl& d : decls) set.set(d.name, d.default_value);
  return set;
}

std::string params_markdown_table(const std::vector<ParamDecl>& decls) {
  std::string s = "| parameter | type | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const ParamDecl& p : decls)
    s += fmt::format("| `{}` | {} | {} | {} | {} |\n", p.name, to_string(p.type),
                     to_string(p.default_value), range_of(p), p.doc);
  return s;
}

}  // namespace tsun
