// Typed, declared parameters: a style states each of its parameters once (type, default, range,
// one line of documentation) and the scene reader, `tsun styles` and the docs all read that.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace tsun {

enum class ParamType { Float, Int, Bool, Choice, Color, Path };

using Rgb = std::array<double, 3>;  // a colour as the artist picks it (sRGB-encoded), 0..1
using ParamValue = std::variant<double, int64_t, bool, std::string, Rgb>;

struct ParamDecl {
  std::string name;
  ParamType type = ParamType::Float;
  ParamValue default_value;
  double min = 0;  // inclusive range, for Float and Int
  double max = 0;
  std::string doc;
  std::vector<std::string> choices;  // for Choice

  static ParamDecl real(std::string name, double def, double min, double max, std::string doc);
  static ParamDecl integer(std::string name, int64_t def, int64_t min, int64_t max,
                           std::string doc);
  static ParamDecl boolean(std::string name, bool def, std::string doc);
  static ParamDecl choice(std::string name, std::string def, std::vector<std::string> choices,
                          std::string doc);
  static ParamDecl color(std::string name, Rgb def, std::string doc);
  // A file, given relative to the file that names it; empty for none.
  static ParamDecl path(std::string name, std::string doc);
};

std::string to_string(ParamType type);
// "[min, max]" for numbers, "a|b|c" for choices, empty for booleans.
std::string range_of(const ParamDecl& decl);
std::string to_string(const ParamValue& value);
// A Markdown table of the declarations: parameter, type, default, range, meaning.
std::string params_markdown_table(const std::vector<ParamDecl>& decls);

// The values one style instance was given, defaults filled in.
class ParamSet {
 public:
  void set(const std::string& name, ParamValue value) { values_[name] = std::move(value); }
  double real(const std::string& name) const;
  int64_t integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) > 0; }
  const std::string& choice(const std::string& name) const;
  Rgb color(const std::string& name) const;
  const std::string& path(const std::string& name) const;
  const std::map<std::string, ParamValue>& values() const { return values_; }

 private:
  const ParamValue& get(const std::string& name) const;
  std::map<std::string, ParamValue> values_;
};

// Every declared parameter at its default.
ParamSet defaults_of(const std::vector<ParamDecl>& decls);

}  // namespace tsun
