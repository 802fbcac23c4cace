// What every fuzz target shares: the input written to a file of the reader's extension (tsun's
// readers take paths), and the rule that bad input may only end in InputError (exit 2). Any
// other exception, a crash, or a sanitizer report is a finding.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "tsun/core/error.h"

namespace tsun::fuzz {

// One file per process and extension, rewritten for every input.
inline std::string as_file(const uint8_t* data, size_t size, const std::string& ext) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("tsun-fuzz-" + std::to_string(getpid()) + ext))
                               .string();
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), long(size));
  return path;
}

// Runs `read`; InputError is the expected way to refuse, anything else aborts (a finding).
template <typename F>
void expect_only_input_errors(F&& read) {
  try {
    read();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tsun fuzz: not an InputError: %s\n", e.what());
    std::abort();
  }
}

// The first byte picks one of `n` formats; the rest is the file.
inline size_t pick(const uint8_t*& data, size_t& size, size_t n) {
  if (size == 0) return 0;
  const size_t k = data[0] % n;
  ++data, --size;
  return k;
}

}  // namespace tsun::fuzz
