#include "tsun/output/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "tsun/core/error.h"

namespace tsun {
namespace fs = std::filesystem;
namespace {

// The temporaries being written, for the signal handler. This is the one piece of global
// mutable state in tsun, and it has to be: a signal handler gets no argument to find them by.
// It is kept async-signal-safe: a fixed array of fixed-size slots (no allocation), each with an
// atomic state; a writer claims a free slot (Free -> Filling), copies the path, then publishes
// it (Ready, release). The handler only reads Ready slots (acquire) and calls unlink(), which
// is async-signal-safe. A path longer than a slot, or a write when every slot is taken, is
// still written; it is only not removed by a signal. Lock-free atomics on int are required.
constexpr int kSlots = 64;
constexpr size_t kPathBytes = 4096;
enum SlotState : int { Free = 0, Filling = 1, Ready = 2 };
struct Slot {
  std::atomic<int> state{Free};
  char path[kPathBytes];
};
Slot g_temporaries[kSlots];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

// One registration, for the life of a write.
class Registered {
 public:
  explicit Registered(const std::string& path) {
    if (path.size() + 1 > kPathBytes) return;
    for (Slot& s : g_temporaries) {
      int expected = Free;
      if (s.state.compare_exchange_strong(expected, Filling)) {
        std::memcpy(s.path, path.c_str(), path.size() + 1);
        s.state.store(Ready, std::memory_order_release);
        slot_ = &s;
        return;
      }
    }
  }
  ~Registered() {
    if (slot_) slot_->state.store(Free, std::memory_order_release);
  }
  Registered(const Registered&) = delete;
  Registered& operator=(const Registered&) = delete;

 private:
  Slot* slot_ = nullptr;
};

extern "C" void remove_temporaries_and_die(int sig) {
  for (Slot& s : g_temporaries)
    if (s.state.load(std::memory_order_acquire) == Ready) ::unlink(s.path);
  // End by the same signal, with its default action, so the parent sees what happened.
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}

// The permissions a plain open() would have given: mkstemp makes 0600.
// Read from /proc (umask() would set it, racing with other threads); 022 if unknown.
mode_t default_mode() {
  mode_t mask = 022;
  if (FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f))
      if (std::strncmp(line, "Umask:", 6) == 0) mask = mode_t(std::strtol(line + 6, nullptr, 8));
    std::fclose(f);
  }
  return 0666 & ~mask;
}

void fsync_path(const std::string& path, int flags, const std::string& what) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0)
    throw Failure(fmt::format("{}: cannot open to flush: {}", what, std::strerror(errno)));
  const int ok = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // A folder on some file systems cannot be fsynced (EINVAL): the rename stands anyway.
  if (ok != 0 && err != EINVAL && err != EROFS)
    throw Failure(fmt::format("{}: cannot flush to disk: {}", what, std::strerror(err)));
}

// Temporaries of `name` left by a killed process, an hour old or more (a frame's write takes
// seconds; another host may be writing its own right now, so younger ones stay).
void remove_stale_temporaries(const fs::path& folder, const std::string& name) {
  std::error_code ec;
  const std::string prefix = "." + name + ".";
  const auto now = fs::file_time_type::clock::now();
  for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string f = it->path().filename().string();
    if (f.size() != prefix.size() + 6 + 4 || f.rfind(prefix, 0) != 0 ||
        f.compare(f.size() - 4, 4, ".tmp") != 0)
      continue;
    std::error_code e2;
    const auto t = fs::last_write_time(it->path(), e2);
    if (!e2 && now - t > std::chrono::hours(1)) fs::remove(it->path(), e2);
  }
}

}  // namespace

void install_temporary_cleanup() {
  struct sigaction sa {};
  sa.sa_handler = remove_temporaries_and_die;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(sig, &sa, nullptr);
}

void write_atomically(const std::string& path,
                      const std::function<void(const std::string&)>& write) {
  fs::path final_path(path);
  const fs::path folder =
      final_path.parent_path().empty() ? fs::path(".") : final_path.parent_path();
  const std::string name = final_path.filename().string();
  remove_stale_temporaries(folder, name);
  std::string tmp = (folder / ("." + name + ".XXXXXX.tmp")).string();
  const int fd = ::mkstemps(tmp.data(), 4);
  if (fd < 0)
    throw Failure(fmt::format("{}: cannot create a file in {}: {}", path, folder.string(),
                              std::strerror(errno)));
  ::fchmod(fd, default_mode());
  ::close(fd);
  Registered registered(tmp);
  try {
    write(tmp);
    fsync_path(tmp, O_RDONLY, path);
    std::error_code ec;
    fs::rename(tmp, final_path, ec);
    if (ec) throw Failure(fmt::format("{}: cannot rename into place: {}", path, ec.message()));
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  fsync_path(folder.string(), O_RDONLY | O_DIRECTORY, folder.string());
}

}  // namespace tsun
