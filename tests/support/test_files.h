// Helpers for tests that need small files (unit and end-to-end alike): a fresh folder per
// test, readers and writers of text and images.
#pragma once
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tsun::testing {

// Time limits in the tests are set for the release build (`make test` checks them). Under
// AddressSanitizer (the sanitize preset, `make test-sanitize`) the same work takes several times
// longer (about 7x the CPU of a render), so there each limit is this many times larger.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TSUN_TESTS_UNDER_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define TSUN_TESTS_UNDER_ASAN 1
#endif
#ifdef TSUN_TESTS_UNDER_ASAN
inline constexpr double kTimeScale = 10;
#else
inline constexpr double kTimeScale = 1;
#endif

inline const std::filesystem::path& process_temp_root();

inline void remove_process_temp_root_if_passed() {
  if (!::testing::UnitTest::GetInstance()->Passed()) return;
  std::error_code ec;
  std::filesystem::remove_all(process_temp_root(), ec);
}

// One folder per test process (mkdtemp: test runs of two checkouts, or a release and a
// sanitized run, go side by side without writing into each other's files), removed when the
// process ends with every test passed; a failed test's files stay for a look.
inline const std::filesystem::path& process_temp_root() {
  static const std::filesystem::path root = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "tsun_test.XXXXXX").string();
    if (!::mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed for " + pattern);
    return std::filesystem::path(pattern);
  }();
  // Registered once `root` is made, so it runs before `root` is destroyed.
  static const bool registered = std::atexit(remove_process_temp_root_if_passed) == 0;
  (void)registered;
  return root;
}

// A fresh folder for the running test, named after it, in this process's folder.
inline std::filesystem::path temp_folder() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = process_temp_root() / (std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Flips the bits of `mask` in the byte at `offset` of a file, as a damaged disk or copy would.
inline void flip_bits(const std::filesystem::path& path, std::streamoff offset, char mask) {
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekg(offset);
  char c = 0;
  f.read(&c, 1);
  c = char(c ^ mask);
  f.seekp(offset);
  f.write(&c, 1);
}

inline std::string write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// Writes one channel of `values` (width x height) in `type`, tiled when tile > 0.
inline std::string write_image(const std::filesystem::path& path, int width, int height,
                               OIIO::TypeDesc type, const std::vector<float>& values,
                               int tile = 0) {
  OIIO::ImageSpec spec(width, height, 1, type);
  if (tile > 0) spec.tile_width = spec.tile_height = tile;
  auto out = OIIO::ImageOutput::create(path.string());
  EXPECT_TRUE(out && out->open(path.string(), spec)) << OIIO::geterror();
  // Integers are written in their own type, so the stored values are the given ones.
  bool ok = false;
  if (type == OIIO::TypeDesc::UINT16) {
    std::vector<uint16_t> v(values.begin(), values.end());
    ok = out->write_image(type, v.data());
  } else if (type == OIIO::TypeDesc::UINT8) {
    std::vector<uint8_t> v(values.begin(), values.end());
    ok = out->write_image(type, v.data());
  } else if (type == OIIO::TypeDesc::INT16) {
    std::vector<int16_t> v(values.begin(), values.end());
    ok = out->write_image(type, v.data());
  } else {
    ok = out->write_image(OIIO::TypeDesc::FLOAT, values.data());
  }
  EXPECT_TRUE(ok) << out->geterror();
  out->close();
  return path.string();
}

}  // namespace tsun::testing
