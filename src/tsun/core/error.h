// Errors tsun reports to its user. InputError is the user's fault (bad scene, bad file, bad
// usage): the command exits with status 2 and writes nothing. Failure is anything else (exit 1).
#pragma once
#include <stdexcept>
#include <string>

namespace tsun {

// A place in a file the user wrote. line and column count from 1; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// "file:line:col: message", leaving out the parts that are unknown.
std::string format_located(const SourceLocation& where, const std::string& message);

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  InputError(const SourceLocation& where, const std::string& message)
      : std::runtime_error(format_located(where, message)) {}
};

class Failure : public std::runtime_error {
 public:
  explicit Failure(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tsun
