// Typed reading of YAML files the user wrote (scenes, stroke lists, presets). Every value is
// checked with the place it came from, a line and column in the file or the --set that gave
// it, so a typo fails loudly at its position instead of rendering the wrong picture.
#pragma once
#include <array>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

#include "tsun/core/error.h"
#include "tsun/core/math.h"
#include "tsun/core/params.h"
#include "tsun/core/yaml_fwd.h"

namespace tsun {

// "key.path=value" from the command line.
struct Override {
  std::string path;
  std::string value;
};

// Parses a YAML file; syntax errors throw InputError at their line and column. An empty file
// is an error naming `what` ("scene file", "strokes file").
YAML::Node load_yaml_file(const std::string& path, const std::string& what);

// Puts one --set value into the tree, creating maps on the way; a bad path or value throws
// InputError naming the --set.
void apply_override(YAML::Node& root, const Override& o);

// "a, b, c".
std::string join(const std::vector<std::string>& items);

class YamlReader {
 public:
  explicit YamlReader(std::string file, std::vector<Override> overrides = {})
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  SourceLocation where(const YAML::Node& n, const std::string& path) const;
  [[noreturn]] void fail(const YAML::Node& n, const std::string& path,
                         const std::string& message) const;

  // Refuses any key of the map not in `allowed`.
  void keys(const YAML::Node& map, const std::string& path,
            const std::vector<std::string>& allowed) const;
  void keys(const YAML::Node& map, const std::string& path,
            std::initializer_list<const char*> allowed) const {
    keys(map, path, std::vector<std::string>(allowed.begin(), allowed.end()));
  }

  double real(const YAML::Node& n, const std::string& path, double min, double max) const;
  int64_t integer(const YAML::Node& n, const std::string& path, int64_t min, int64_t max) const;
  bool boolean(const YAML::Node& n, const std::string& path) const;
  std::string string(const YAML::Node& n, const std::string& path) const;
  std::string choice(const YAML::Node& n, const std::string& path,
                     const std::vector<std::string>& choices) const;
  std::array<double, 3> triple(const YAML::Node& n, const std::string& path, double min,
                               double max) const;
  V3d vec3(const YAML::Node& n, const std::string& path) const;
  V2f vec2(const YAML::Node& n, const std::string& path, double min, double max) const;

  // One declared parameter's value, checked against its type and range.
  ParamValue param(const YAML::Node& n, const std::string& path, const ParamDecl& decl) const;
  // Every key of `map` except those in `skip` must be one of `decls`; their values go into
  // `into`. `owner` names what has these parameters, for the error ("style 'outline'").
  void params(const YAML::Node& map, const std::string& path, const std::vector<ParamDecl>& decls,
              const std::string& owner, ParamSet& into,
              const std::vector<std::string>& skip = {}) const;

  const std::string& file() const { return file_; }

 private:
  const YAML::Node& scalar(const YAML::Node& n, const std::string& path, const char* want) const;
  std::string file_;
  std::vector<Override> overrides_;
};

}  // namespace tsun
