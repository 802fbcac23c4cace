#include "tsun/core/image_io.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <mutex>

#include "tsun/core/error.h"
#include "tsun/version.h"

// Defined where the module's code is linked in (the tests); else resolved to nothing, and the
// module is loaded from its file.
extern "C" const tsun::ImageIo* tsun_image_io(const char* version, unsigned long size)
    __attribute__((weak));

namespace tsun {
namespace {
namespace fs = std::filesystem;

// lib/tsun/tsun_image.so beside the executable's bin/, in the build tree as installed.
std::string module_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return (exe.parent_path().parent_path() / "lib" / "tsun" / "tsun_image.so").string();
}

struct Loaded {
  const ImageIo* io = nullptr;
  double seconds = 0;  // the load's, on its own thread
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Loaded load_module(int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string path = module_path();
  // Never closed: the module, like OpenImageIO in it, is the process's until it exits.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw Failure(fmt::format("cannot load tsun's image module: {}", dlerror()));
  using Entry = const ImageIo* (*)(const char*, unsigned long);
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "tsun_image_io"));
  const ImageIo* io = entry ? entry(TSUN_VERSION, sizeof(ImageIo)) : nullptr;
  if (!io)
    throw Failure(fmt::format("{} is not the image module of this tsun ({})", path, TSUN_VERSION));
  io->configure(threads);
  return {io, seconds_since(t0)};
}

// The process's one module, loading or loaded. Its destructor, at exit, waits for a load still
// running (a command that failed before it needed an image).
struct Loader {
  std::mutex mutex;
  std::shared_future<Loaded> module;
  double waited_seconds = 0;
};

Loader& loader() {
  static Loader l;
  return l;
}

}  // namespace

void check_image_io() {
  if (tsun_image_io) return;
  if (std::error_code ec; !fs::exists(module_path(), ec))
    throw Failure(fmt::format("cannot load tsun's image module: {} is missing", module_path()));
}

void start_loading_image_io() {
  Loader& l = loader();
  const std::lock_guard<std::mutex> lock(l.mutex);
  if (l.module.valid()) return;
  // As many threads as tsun's own (--threads, else the cores this process may run on).
  const int threads =
      int(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  if (tsun_image_io) {  // linked in
    std::promise<Loaded> linked;
    const ImageIo* io = tsun_image_io(TSUN_VERSION, sizeof(ImageIo));
    io->configure(threads);
    linked.set_value({io, 0.0});
    l.module = linked.get_future().share();
    return;
  }
  check_image_io();
  // One thread (--threads 1): no helper thread, as elsewhere in tsun; the first image read or
  // write loads it.
  if (threads <= 1) {
    l.module = std::async(std::launch::deferred, load_module, threads).share();
    return;
  }
  // While the loader maps and binds the module's libraries, glibc lets no other dlopen run and
  // no thread start (both take its TLS lock). TBB dlopens libraries of its own (tbbbind,
  // libiomp5) when it starts, and starts its workers from the thread whose loop first needs
  // them: so it starts here, first, with a loop of more tasks than threads.
  tbb::parallel_for(
      0, 4 * tbb::this_task_arena::max_concurrency(), [](int) {}, tbb::simple_partitioner());
  l.module = std::async(std::launch::async, load_module, threads).share();
}

const ImageIo& image_io() {
  start_loading_image_io();
  Loader& l = loader();
  std::shared_future<Loaded> module;
  {
    const std::lock_guard<std::mutex> lock(l.mutex);
    module = l.module;
  }
  if (module.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
    const auto t0 = std::chrono::steady_clock::now();
    module.wait();
    const std::lock_guard<std::mutex> lock(l.mutex);
    l.waited_seconds += seconds_since(t0);
  }
  return *module.get().io;  // rethrows the load's Failure
}

ImageIoTimes image_io_times() {
  Loader& l = loader();
  const std::lock_guard<std::mutex> lock(l.mutex);
  ImageIoTimes times;
  times.waited_seconds = l.waited_seconds;
  if (l.module.valid() && l.module.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
    try {
      times.load_seconds = l.module.get().seconds;
    } catch (const std::exception&) {  // said where the module was asked for
    }
  }
  return times;
}

}  // namespace tsun
