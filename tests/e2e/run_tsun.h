// Runs the built tsun command and collects its exit status and output.
#pragma once
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "test_files.h"

namespace tsun::e2e {

struct Result {
  int status = -1;
  std::string out, err;
};

inline Result run(const std::string& args, const std::filesystem::path& dir) {
  auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  std::string cmd = std::string(TSUN_BINARY) + " " + args + " >" + out.string() + " 2>" +
                    err.string() + " </dev/null";
  int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = testing::read_bytes(out);
  r.err = testing::read_bytes(err);
  return r;
}

inline std::string sample_scene() {
  return std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river.yaml";
}

}  // namespace tsun::e2e
