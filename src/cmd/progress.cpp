#include "progress.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tsun/core/error.h"

namespace tsun {

Progress::Mode Progress::parse(const std::string& text, bool tty) {
  if (text == "alf") return Mode::Alf;
  if (text == "percent") return Mode::Percent;
  if (text == "none") return Mode::None;
  if (text == "bar") return Mode::Bar;
  if (text == "auto") return tty ? Mode::Bar : Mode::None;
  throw InputError(fmt::format("--progress '{}': use alf, percent, bar or none", text));
}

void Progress::update(double fraction, const std::string& label) {
  int percent = int(std::floor(std::clamp(fraction, 0.0, 1.0) * 100));
  const std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == Mode::None || percent == last_percent_) return;
  last_percent_ = percent;
  switch (mode_) {
    case Mode::Alf:
      fmt::print("ALF_PROGRESS {}%\n", percent);
      break;
    case Mode::Percent:
      fmt::print("{}% done\n", percent);
      break;
    case Mode::Bar: {
      int filled = percent * 30 / 100;
      fmt::print("\r[{}{}] {:3d}% {}\033[K", std::string(filled, '#'),
                 std::string(30 - filled, ' '), percent, label);
      break;
    }
    case Mode::None:
      break;
  }
  std::fflush(stdout);
}

void Progress::finish() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == Mode::Bar && last_percent_ >= 0) fmt::print("\n");
  std::fflush(stdout);
}

void Progress::line(const std::string& text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (mode_ == Mode::Bar) fmt::print("\r\033[K");
  fmt::print("{}\n", text);
  last_percent_ = -1;  // redraw the bar after the line
  std::fflush(stdout);
}
}  // namespace tsun
