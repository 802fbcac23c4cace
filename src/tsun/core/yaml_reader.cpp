#include "tsun/core/yaml_reader.h"

#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace tsun {
namespace {

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return fmt::format("'{}'", n.Scalar());
    default:
      return "nothing";
  }
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// Every key of every map in `root` must be a scalar (yaml-cpp throws a bare BadConversion, exit 1,
// on `{[1, 2]: 3}` when a reader asks for the key as a string). The walk keeps its own stack and
// a node budget: aliases share nodes, so a "billion laughs" file, or one whose alias sits inside
// its own anchor (a cycle), is refused, not walked for ever. The budget counts every node looked
// at, as it is reached, so the queue stays within it too. (Counted only when taken off the queue,
// a cycle of ten-item lists first queued ten times the budget: 3.7 s and 1 GiB to its refusal,
// 19 s under ASan, which the text fuzzer reported as a timeout.)
void check_keys_are_scalars(const YAML::Node& root, const std::string& file) {
  constexpr size_t kMaxNodes = 1000 * 1000;
  std::vector<YAML::Node> todo{root};
  size_t reached = 1;
  const auto queue = [&](const YAML::Node& n) {
    if (++reached > kMaxNodes)
      throw InputError({file, 0, 0}, fmt::format("more than {} YAML nodes (aliases nested too "
                                                 "deep, or inside their own anchor?)",
                                                 kMaxNodes));
    if (n.IsMap() || n.IsSequence()) todo.push_back(n);  // only these can hold a key
  };
  while (!todo.empty()) {
    const YAML::Node n = todo.back();
    todo.pop_back();
    if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it) {
        if (!it->first.IsScalar()) {
          const YAML::Mark m = it->first.Mark();
          throw InputError({file, m.is_null() ? 0 : m.line + 1, m.is_null() ? 0 : m.column + 1},
                           fmt::format("a key must be a plain name, not {}", kind_of(it->first)));
        }
        queue(it->second);
      }
    } else if (n.IsSequence()) {
      for (auto it = n.begin(); it != n.end(); ++it) queue(*it);
    }
  }
}

}  // namespace

YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
  if (!std::filesystem::exists(path)) throw InputError({path, 0, 0}, "no such file");
  if (std::filesystem::is_directory(path))
    throw InputError({path, 0, 0}, fmt::format("is a folder, not a {}", what));
  std::ifstream in(path);
  if (!in) throw InputError({path, 0, 0}, "cannot be read");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    if (e.mark.is_null()) throw InputError({path, 0, 0}, e.msg);
    throw InputError({path, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  check_keys_are_scalars(root, path);
  if (root.IsNull()) throw InputError({path, 0, 0}, fmt::format("the {} is empty", what));
  if (!root.IsMap())
    throw InputError({path, 1, 1}, fmt::format("a {} must be a map of keys", what));
  return root;
}

void apply_override(YAML::Node& root, const Override& o) {
  YAML::Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw InputError({fmt::format("--set {}={}", o.path, o.value), 0, 0},
                     fmt::format("the value is not valid YAML: {}", e.msg));
  }
  if (!value.IsDefined() || value.IsNull()) value = YAML::Node(o.value);
  check_keys_are_scalars(value, fmt::format("--set {}={}", o.path, o.value));
  std::vector<std::string> parts;
  std::stringstream ss(o.path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  YAML::Node node = root;
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::string& part = parts[i];
    if (part.empty()) throw InputError({"--set " + o.path, 0, 0}, "empty key in the path");
    YAML::Node next;
    if (node.IsSequence()) {
      // At most 9 digits, so std::stoul cannot overflow (it throws out_of_range: exit 1).
      if (!is_index(part) || part.size() > 9 || std::stoul(part) >= node.size())
        throw InputError(
            {fmt::format("--set {}={}", o.path, o.value), 0, 0},
            fmt::format("'{}' is not an index of that list (it has {} items)", part, node.size()));
      next.reset(node[std::stoul(part)]);
    } else {
      if (node.IsScalar())
        throw InputError({fmt::format("--set {}={}", o.path, o.value), 0, 0},
                         fmt::format("'{}' is a value, not a map", parts[i - 1]));
      next.reset(node[part]);
    }
    if (i + 1 == parts.size()) {
      next = value;  // assigns into the tree (yaml-cpp nodes are references)
    } else if (!next.IsDefined() || next.IsNull()) {
      next = YAML::Node(YAML::NodeType::Map);
    }
    node.reset(next);
  }
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

SourceLocation YamlReader::where(const YAML::Node& n, const std::string& path) const {
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (path == it->path || path.rfind(it->path + ".", 0) == 0)
      return {fmt::format("--set {}={}", it->path, it->value), 0, 0};
  }
  if (!n.IsDefined() || n.Mark().is_null()) return {file_, 0, 0};
  return {file_, n.Mark().line + 1, n.Mark().column + 1};
}

void YamlReader::fail(const YAML::Node& n, const std::string& path,
                      const std::string& message) const {
  throw InputError(where(n, path), message);
}

void YamlReader::keys(const YAML::Node& map, const std::string& path,
                      const std::vector<std::string>& allowed) const {
  if (!map.IsMap()) fail(map, path, fmt::format("{} must be a map, got {}", path, kind_of(map)));
  for (auto it = map.begin(); it != map.end(); ++it) {
    std::string key = it->first.as<std::string>();
    bool known = false;
    for (const std::string& a : allowed) known = known || key == a;
    if (!known) {
      std::string full = path.empty() ? key : path + "." + key;
      fail(it->first, full, fmt::format("unknown key '{}' (known here: {})", full, join(allowed)));
    }
  }
}

const YAML::Node& YamlReader::scalar(const YAML::Node& n, const std::string& path,
                                     const char* want) const {
  if (!n.IsScalar()) fail(n, path, fmt::format("{} must be {}, got {}", path, want, kind_of(n)));
  return n;
}

double YamlReader::real(const YAML::Node& n, const std::string& path, double min,
                        double max) const {
  scalar(n, path, "a number");
  double v = 0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(n, path, fmt::format("{} must be a number, got {}", path, kind_of(n)));
  }
  if (!std::isfinite(v) || v < min || v > max)
    fail(n, path, fmt::format("{} = {} is out of range [{:g}, {:g}]", path, n.Scalar(), min, max));
  return v;
}

int64_t YamlReader::integer(const YAML::Node& n, const std::string& path, int64_t min,
                            int64_t max) const {
  scalar(n, path, "an integer");
  long long v = 0;
  try {
    v = n.as<long long>();
  } catch (const YAML::Exception&) {
    fail(n, path, fmt::format("{} must be an integer, got {}", path, kind_of(n)));
  }
  if (v < min || v > max)
    fail(n, path, fmt::format("{} = {} is out of range [{}, {}]", path, v, min, max));
  return v;
}

bool YamlReader::boolean(const YAML::Node& n, const std::string& path) const {
  scalar(n, path, "true or false");
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    fail(n, path, fmt::format("{} must be true or false, got {}", path, kind_of(n)));
  }
}

std::string YamlReader::string(const YAML::Node& n, const std::string& path) const {
  return scalar(n, path, "a string").Scalar();
}

std::string YamlReader::choice(const YAML::Node& n, const std::string& path,
                               const std::vector<std::string>& choices) const {
  std::string v = string(n, path);
  for (const auto& c : choices)
    if (v == c) return v;
  fail(n, path, fmt::format("{} = '{}' is not one of: {}", path, v, join(choices)));
}

std::array<double, 3> YamlReader::triple(const YAML::Node& n, const std::string& path, double min,
                                         double max) const {
  if (!n.IsSequence() || n.size() != 3)
    fail(n, path, fmt::format("{} must be a list of 3 numbers, got {}", path, kind_of(n)));
  std::array<double, 3> v{};
  for (size_t i = 0; i < 3; ++i) v[i] = real(n[i], fmt::format("{}[{}]", path, i), min, max);
  return v;
}

V3d YamlReader::vec3(const YAML::Node& n, const std::string& path) const {
  auto t = triple(n, path, -1e12, 1e12);
  return V3d(t[0], t[1], t[2]);
}

V2f YamlReader::vec2(const YAML::Node& n, const std::string& path, double min, double max) const {
  if (!n.IsSequence() || n.size() != 2)
    fail(n, path, fmt::format("{} must be a list of 2 numbers, got {}", path, kind_of(n)));
  return V2f(float(real(n[0], path + "[0]", min, max)), float(real(n[1], path + "[1]", min, max)));
}

ParamValue YamlReader::param(const YAML::Node& n, const std::string& path,
                             const ParamDecl& decl) const {
  switch (decl.type) {
    case ParamType::Float:
      return real(n, path, decl.min, decl.max);
    case ParamType::Int:
      return integer(n, path, int64_t(decl.min), int64_t(decl.max));
    case ParamType::Bool:
      return boolean(n, path);
    case ParamType::Choice:
      return choice(n, path, decl.choices);
    case ParamType::Color:
      return triple(n, path, 0, 1);
    case ParamType::Path: {
      // Relative to the file that names it (or the current folder for a --set).
      const std::string value = string(n, path);
      const SourceLocation at = where(n, path);
      std::filesystem::path p(value);
      if (!value.empty() && p.is_relative() && at.file == file_)
        p = std::filesystem::path(file_).parent_path() / p;
      if (!value.empty() && !std::filesystem::exists(p))
        fail(n, path, fmt::format("{}: no such file '{}'", path, p.string()));
      return p.lexically_normal().string();
    }
  }
  return {};
}

void YamlReader::params(const YAML::Node& map, const std::string& path,
                        const std::vector<ParamDecl>& decls, const std::string& owner,
                        ParamSet& into, const std::vector<std::string>& skip) const {
  if (!map.IsMap()) fail(map, path, fmt::format("{} must be a map, got {}", path, kind_of(map)));
  for (auto it = map.begin(); it != map.end(); ++it) {
    std::string key = it->first.as<std::string>();
    bool skipped = false;
    for (const std::string& s : skip) skipped = skipped || s == key;
    if (skipped) continue;
    std::string kpath = path.empty() ? key : path + "." + key;
    const ParamDecl* decl = nullptr;
    for (const ParamDecl& d : decls)
      if (d.name == key) decl = &d;
    if (!decl) {
      std::vector<std::string> names = skip;  // the other keys that are allowed here
      for (const ParamDecl& d : decls) names.push_back(d.name);
      fail(it->first, kpath,
           fmt::format("{} has no parameter '{}' (it has: {})", owner, key, join(names)));
    }
    into.set(key, param(it->second, kpath, *decl));
  }
}

}  // namespace tsun
