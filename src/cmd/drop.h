#pragma once
#include <string>
#include <vector>

namespace tsun {

struct DropOptions {
  std::string paper = "hsuan";  // preset name or .yaml file
  int steps = 150;              // runs exactly this many steps
  double humidity = 0.5;
  std::string ink = "fine";  // fine or coarse
  int size = 320;            // the sheet, square, papels
  double radius = 8;         // of the drop, papels
  double water = 3;          // per papel of the drop (a brush stroke lays up to 1)
  std::string output, preview, stats, ocio;
  std::vector<std::string> sets;  // paper.X=... or diffusion.X=...
};

// `tsun drop`: one drop of ink on a sheet, left to diffuse (thesis Fig 4.6).
int run_drop(const DropOptions& options);

}  // namespace tsun
