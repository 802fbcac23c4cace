// Progress a farm manager or a person can read: `alf` prints ALF_PROGRESS n% (Tractor,
// Alfred), `percent` prints "n% done" (a Deadline-style regex), `bar` redraws a bar on a terminal.
#pragma once
#include <cstdio>
#include <mutex>
#include <string>

namespace tsun {

class Progress {
 public:
  enum class Mode { None, Alf, Percent, Bar };
  explicit Progress(Mode mode) : mode_(mode) {}
  static Mode parse(const std::string& text, bool stdout_is_terminal);

  // fraction of the whole job in [0, 1]; label says what is happening now.
  void update(double fraction, const std::string& label);
  void finish();
  // A line of output ("wrote ..."): on a terminal bar, clears the bar first.
  void line(const std::string& text);
  // Each call is whole: a first render's surface analysis reports from its own thread.

 private:
  std::mutex mutex_;
  Mode mode_;
  int last_percent_ = -1;
};

}  // namespace tsun
