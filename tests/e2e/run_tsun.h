// Runs the built tsun command and collects its exit status and output.
#pragma once
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "test_files.h"

namespace tsun::e2e {

struct Result {
  int status = -1;
  std::string out, err;
};

// Temporary files (tsun's are .NAME.XXXXXX.tmp) anywhere under `dir`.
inline std::vector<std::filesystem::path> temporaries_in(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (it->path().extension() == ".tmp") found.push_back(it->path());
  return found;
}

// Runs tsun in `dir` (so a default output name lands there, never in the source or build
// tree), and checks after every run, whatever it wrote, that no temporary file is left.
// `timeout_seconds` > 0 runs it under timeout(1): a hang ends with status 124.
inline Result run(const std::string& args, const std::filesystem::path& dir,
                  int timeout_seconds = 0) {
  auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  // Surface caches go to the tests' shared cache (tests/CMakeLists.txt), not the user's
  // ~/.cache (unless a test says): every test renders the same few DEMs.
  const std::string cache = args.find("--cache") == std::string::npos
                                ? "TSUN_CACHE_DIR='" + std::string(TSUN_TEST_CACHE_DIR) + "' "
                                : std::string();
  const std::string limit =
      timeout_seconds > 0 ? "timeout " + std::to_string(timeout_seconds) + " " : std::string();
  std::string cmd = "cd '" + dir.string() + "' && " + cache + limit + std::string(TSUN_BINARY) +
                    " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  int raw = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = testing::read_bytes(out);
  r.err = testing::read_bytes(err);
  for (const auto& t : temporaries_in(dir))
    ADD_FAILURE() << "temporary left behind by 'tsun " << args << "': " << t;
  return r;
}

// Runs a tsun command that must be refused as bad input: exit status 2, one error line that
// mentions `must_mention`, `output` not written (and, as after every run, no temporary left).
inline void expect_refused_command(const std::string& command, const std::string& must_mention,
                                   const std::filesystem::path& dir, const std::string& output) {
  Result r = run(command, dir);
  EXPECT_EQ(r.status, 2) << command << "\n" << r.err;
  EXPECT_NE(r.err.find("tsun: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(must_mention), std::string::npos)
      << "expected '" << must_mention << "' in: " << r.err;
  // Our message is one line (libraries may print their own lines before it).
  std::string ours = r.err.substr(std::min(r.err.size(), r.err.find("tsun: error: ")));
  EXPECT_EQ(std::count(ours.begin(), ours.end(), '\n'), 1) << ours;
  EXPECT_FALSE(std::filesystem::exists(output)) << output;
}

// The text of `page` (README.md or a page under docs/, relative to the source folder) between
// <!-- NAME:begin --> and <!-- NAME:end --> is what `tsun COMMAND` prints: references generated
// from the declarations stay in step with them.
inline void expect_generated_section(const std::string& page, const std::string& name,
                                     const std::string& command, const std::filesystem::path& dir) {
  Result r = run(command, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = testing::read_bytes(std::string(TSUN_SOURCE_DIR) + "/" + page);
  ASSERT_FALSE(text.empty()) << page << " is missing or empty";
  const std::string begin = "<!-- " + name + ":begin -->\n", end = "<!-- " + name + ":end -->";
  const size_t a = text.find(begin), b = text.find(end);
  ASSERT_NE(a, std::string::npos) << page << " has no " << begin;
  ASSERT_NE(b, std::string::npos) << page << " has no " << end;
  ASSERT_LT(a, b) << page << ": " << end << " comes before " << begin;
  EXPECT_EQ(text.substr(a + begin.size(), b - a - begin.size()), r.out)
      << "regenerate the " << name << " section of " << page << " (build/bin/tsun " << command
      << ") with: tools/regen-docs.sh";
}

// An EXR read whole, as floats.
struct Exr {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;
  int channel(const std::string& name) const {
    for (int i = 0; i < spec.nchannels; ++i)
      if (spec.channelnames[i] == name) return i;
    return -1;
  }
  float at(size_t pixel, int c) const { return pixels[pixel * spec.nchannels + c]; }
};

inline Exr read_exr(const std::filesystem::path& p) {
  Exr e;
  auto in = OIIO::ImageInput::open(p.string());
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return e;
  e.spec = in->spec();
  e.pixels.resize(size_t(e.spec.width) * e.spec.height * e.spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, e.spec.nchannels, OIIO::TypeDesc::FLOAT, e.pixels.data()));
  return e;
}

// The recombination rule with a frame's own header colours (tsun:paperColor, tsun:inkColor):
// channel c of the beauty where the ink density is `ink`.
struct Recombination {
  float paper[3] = {0, 0, 0}, ink[3] = {0, 0, 0};
  bool found = false;
  double rgb(int c, double density) const {
    const double k = std::min(density, 1.0);
    return paper[c] * (1 - k) + ink[c] * k;
  }
};
inline Recombination recombination_of(const Exr& e) {
  Recombination r;
  const OIIO::ParamValue* paper = e.spec.find_attribute("tsun:paperColor");
  const OIIO::ParamValue* ink = e.spec.find_attribute("tsun:inkColor");
  r.found = paper && ink;
  for (int c = 0; r.found && c < 3; ++c)
    r.paper[c] = static_cast<const float*>(paper->data())[c],
    r.ink[c] = static_cast<const float*>(ink->data())[c];
  return r;
}

inline std::string sample_scene() {
  return std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river.yaml";
}

}  // namespace tsun::e2e
