#include "tsun/output/atomic_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <random>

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

// One slot, for the life of a write. The path is published before the file is created (and
// withdrawn if creating it fails), so there is no moment when the file exists unregistered: a
// signal between the two finds a name with no file yet, and unlink() does nothing.
class Registered {
 public:
  Registered() {
    for (Slot& s : g_temporaries) {
      int expected = Free;
      if (s.state.compare_exchange_strong(expected, Filling)) {
        slot_ = &s;
        return;
      }
    }
  }
  void publish(const std::string& path) {
    if (!slot_ || path.size() + 1 > kPathBytes) return;
    slot_->state.store(Filling, std::memory_order_release);
    std::memcpy(slot_->path, path.c_str(), path.size() + 1);
    slot_->state.store(Ready, std::memory_order_release);
  }
  void withdraw() {
    if (slot_) slot_->state.store(Filling, std::memory_order_release);
  }
  ~Registered() {
    if (slot_) slot_->state.store(Free, std::memory_order_release);
  }
  Registered(const Registered&) = delete;
  Registered& operator=(const Registered&) = delete;

 private:
  Slot* slot_ = nullptr;
};

// Creates `.NAME.XXXXXX.tmp` in `folder` as mkstemp does (O_CREAT | O_EXCL, six random
// characters, retried on a clash) but publishing each name in `reg` before trying it. The
// mode is 0666 less the umask, as a plain open would give.
std::string create_temporary(const fs::path& folder, const std::string& name, Registered& reg) {
  static const char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  std::random_device random;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::string suffix(6, 'x');
    for (char& c : suffix) c = kChars[random() % (sizeof kChars - 1)];
    const std::string tmp = (folder / ("." + name + "." + suffix + ".tmp")).string();
    reg.publish(tmp);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return tmp;
    }
    const int err = errno;
    reg.withdraw();
    if (err != EEXIST)
      throw Failure(fmt::format("{}: cannot create a file in {}: {}", (folder / name).string(),
                                folder.string(), std::strerror(err)));
  }
  throw Failure(fmt::format("{}: cannot find a free temporary name in {}", (folder / name).string(),
                            folder.string()));
}

extern "C" void remove_temporaries_and_die(int sig) {
  for (Slot& s : g_temporaries)
    if (s.state.load(std::memory_order_acquire) == Ready) ::unlink(s.path);
  // End by the same signal, with its default action, so the parent sees what happened.
  ::signal(sig, SIG_DFL);
  ::raise(sig);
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
  Registered registered;
  const std::string tmp = create_temporary(folder, name, registered);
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
