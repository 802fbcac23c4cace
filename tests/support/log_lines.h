// A Log that keeps what it is told, for tests that check what tsun says.
#pragma once
#include <string>
#include <vector>

#include "tsun/core/log.h"

namespace tsun::testing {

struct LogLines {
  std::vector<std::string> info, warnings;
  Log log() {
    return Log([this](Log::Level l, const std::string& m) {
      (l == Log::Level::Info ? info : warnings).push_back(m);
    });
  }
};

}  // namespace tsun::testing
