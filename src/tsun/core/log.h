// Where tsun's warnings and notes go. The host (the command, a test, a DCC) owns the Log and
// passes it down; the library never prints on its own.
#pragma once
#include <functional>
#include <string>
#include <utility>

namespace tsun {

class Log {
 public:
  enum class Level { Info, Warning };
  using Sink = std::function<void(Level, const std::string&)>;

  Log() = default;
  explicit Log(Sink sink) : sink_(std::move(sink)) {}

  void info(const std::string& message) const { emit(Level::Info, message); }
  void warning(const std::string& message) const { emit(Level::Warning, message); }

 private:
  void emit(Level level, const std::string& message) const {
    if (sink_) sink_(level, message);
  }
  Sink sink_;
};

}  // namespace tsun
