// The styles tsun knows: a closed list built in one place, each with its parameter table.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tsun/core/params.h"
#include "tsun/style/style.h"

namespace tsun {

struct StyleInfo {
  std::string name;     // as written in scene files: `style: outline`
  std::string layer;    // EXR layer name, e.g. "outline" -> outline.Y
  std::string summary;  // one line for `tsun styles`
  std::vector<ParamDecl> params;
  std::function<std::unique_ptr<Style>(const ParamSet&)> create;
  bool needs_surface = false;  // reads FrameView::surface (streamlines, ridges)

  // Every declared parameter at its default: where a scene's own values start from.
  ParamSet defaults() const;
};

class StyleRegistry {
 public:
  // Throws Failure on a duplicate name or layer, a parameter without documentation, or a
  // default outside its range: a bad style is found when it is registered.
  void add(StyleInfo info);
  const StyleInfo* find(const std::string& name) const;
  std::vector<std::string> names() const;
  const std::vector<StyleInfo>& styles() const { return styles_; }

 private:
  std::vector<StyleInfo> styles_;
};

// The styles compiled into tsun (one per folder under plugins/styles/).
StyleRegistry builtin_styles();

}  // namespace tsun
