#include "tsun/core/cache_file.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "tsun/core/error.h"
#include "tsun/output/atomic_file.h"

namespace tsun {

CacheFileReader::CacheFileReader(const std::string& path)
    : fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC)) {
  struct stat st {};
  if (fd_ >= 0 && ::fstat(fd_, &st) == 0) size_ = st.st_size;
}

CacheFileReader::~CacheFileReader() {
  if (fd_ >= 0) ::close(fd_);
}

size_t CacheFileReader::read_at(void* data, size_t bytes, off_t offset) const {
  size_t done = 0;
  while (done < bytes) {
    const ssize_t n =
        ::pread(fd_, static_cast<char*>(data) + done, bytes - done, offset + off_t(done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += size_t(n);
  }
  return done;
}

std::string read_cache_header(const CacheFileReader& in, void* header, size_t bytes,
                              const char (&magic)[8], const std::string& what) {
  if (in.size() < 0) return "cannot be read";
  if (in.read_at(header, bytes, 0) != bytes) return "truncated";
  if (std::memcmp(header, magic, 8) != 0) return "not a tsun " + what;
  return {};
}

void say_cache_state(const Log& log, const std::string& thing, const std::string& path,
                     CacheState state, const std::string& why) {
  switch (state) {
    case CacheState::Valid:
      log.info(fmt::format("{} from {}", thing, path));
      break;
    case CacheState::Missing:
      log.info(fmt::format("making the {} into {}", thing, path));
      break;
    case CacheState::Stale:
      log.warning(fmt::format("{} cache {} is stale ({}); making it again", thing, path, why));
      break;
    case CacheState::Corrupt:
      log.warning(fmt::format("{} cache {} is corrupt ({}); not using it, making it again", thing,
                              path, why));
      break;
  }
}

void keep_in_cache(const Log& log, const std::string& thing, const std::function<void()>& write) {
  try {
    write();
  } catch (const Failure& e) {
    log.warning(fmt::format("{}; the {} is made for this process only", e.what(), thing));
  }
}

void make_cache_folder_for(const std::string& path) {
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  if (folder.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec)
    throw Failure(
        fmt::format("{}: cannot make the cache folder: {}", folder.string(), ec.message()));
}

void write_cache_file(const std::string& path, const std::string& what,
                      const std::vector<std::pair<const void*, size_t>>& blocks) {
  make_cache_folder_for(path);
  write_atomically(path, [&](const std::string& tmp) {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0)
      throw Failure(fmt::format("{}: cannot write {}: {}", path, what, std::strerror(errno)));
    for (const auto& [data, size] : blocks) {
      const char* p = static_cast<const char*>(data);
      size_t left = size;
      while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          const int error = errno;
          ::close(fd);
          throw Failure(fmt::format("{}: cannot write {}: {}", path, what, std::strerror(error)));
        }
        p += n, left -= size_t(n);
      }
    }
    if (::close(fd) != 0)
      throw Failure(fmt::format("{}: cannot write {}: {}", path, what, std::strerror(errno)));
  });
}

}  // namespace tsun
