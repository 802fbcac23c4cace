// Faults a farm meets: a task killed (SIGKILL) while it writes a frame, a task asked to stop
// (SIGINT, SIGTERM), a full disk and a folder it cannot write to. Frames appear whole or not
// at all; a stop is quick and leaves no temporary; a failure names the path and exits 1.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "run_tsun.h"

extern char** environ;

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// A shot quick to render but with a real write: the outline only, small frames.
const std::string kShot =
    " --set render.width=480 --set render.height=270 --set 'styles=[{style: outline}]'"
    " --set output.preview="
    " --progress none";

// Starts `tsun ARGS` (split on spaces; no quoting needed here) with stdout and stderr to files.
pid_t start(const std::vector<std::string>& args, const fs::path& dir) {
  std::vector<std::string> argv{TSUN_BINARY};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c;
  for (std::string& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  posix_spawn_file_actions_addopen(&io, 1, (dir / "stdout.txt").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&io, 2, (dir / "stderr.txt").c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const std::string cache = "TSUN_CACHE_DIR=" + (dir / "cache").string();
  std::vector<char*> env;
  for (char** e = environ; *e; ++e) env.push_back(*e);
  std::string cache_env = cache;
  env.push_back(cache_env.data());
  env.push_back(nullptr);
  EXPECT_EQ(posix_spawn(&pid, c[0], &io, nullptr, c.data(), env.data()), 0);
  posix_spawn_file_actions_destroy(&io);
  return pid;
}

std::vector<std::string> shot_args(const fs::path& out_pattern, const std::string& frames) {
  std::vector<std::string> a{"render", sample_scene(), "-f", frames, "-o", out_pattern.string()};
  for (const char* set :
       {"render.width=480", "render.height=270", "styles=[{style: outline}]", "output.preview="})
    a.insert(a.end(), {"--set", set});
  a.insert(a.end(), {"--progress", "none"});
  return a;
}

// Waits for a temporary file to appear in `dir` (the write of a frame has begun) while `pid`
// runs; true if one did.
bool wait_for_temporary(pid_t pid, const fs::path& dir, double seconds) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().extension() == ".tmp") return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;  // it finished first
    std::this_thread::sleep_for(std::chrono::microseconds(300));
  }
  return false;
}

bool complete_exr(const fs::path& p) {
  auto in = OIIO::ImageInput::open(p.string());
  if (!in) return false;
  std::vector<float> px(size_t(in->spec().width) * in->spec().height * in->spec().nchannels);
  return in->read_image(0, 0, 0, in->spec().nchannels, OIIO::TypeDesc::FLOAT, px.data());
}

TEST(Faults, KilledWhileWritingLeavesNoFrameAndSkipExistingCompletes) {
  auto dir = testing::temp_folder();
  const fs::path out = dir / "out";
  fs::create_directories(out);
  bool caught = false;
  for (int attempt = 0; attempt < 5 && !caught; ++attempt) {
    const pid_t pid = start(shot_args(out / "f.####.exr", "1-3"), dir);
    caught = wait_for_temporary(pid, out, 120);
    if (caught) kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (caught) EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    if (!caught) fs::remove_all(out), fs::create_directories(out);
  }
  ASSERT_TRUE(caught) << "never saw a frame being written";
  // Whatever is at a final name is a whole frame; a killed write may leave only its temporary.
  size_t frames = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() == ".tmp") {
      EXPECT_EQ(name.rfind(".f.", 0), 0u) << name;
      fs::remove(e.path());  // SIGKILL cannot be caught: the next write of it would clear it
      continue;
    }
    ++frames;
    EXPECT_TRUE(complete_exr(e.path())) << name << " is at its final path but not whole";
  }
  EXPECT_LT(frames, 3u);
  Result r = run("render " + sample_scene() + " -f 1-3 -o " + (out / "f.####.exr").string() +
                     kShot + " --skip-existing",
                 dir);
  ASSERT_EQ(r.status, 0) << r.err;
  for (int f = 1; f <= 3; ++f)
    EXPECT_TRUE(complete_exr(out / ("f.000" + std::to_string(f) + ".exr"))) << f;
}

// A kill between a frame's EXR and its preview left the EXR alone: --skip-existing must finish
// that frame (it skipped it for good before), and still skip the frames that are whole.
TEST(Faults, SkipExistingFinishesAFrameWhosePreviewIsMissing) {
  auto dir = testing::temp_folder();
  const std::string args = "render " + sample_scene() + " -f 1-2 -o " +
                           (dir / "f.####.exr").string() + " --preview " +
                           (dir / "f.####.png").string() + kShot + " --skip-existing";
  ASSERT_EQ(run(args, dir).status, 0);
  fs::remove(dir / "f.0002.png");
  const auto frame1 = fs::last_write_time(dir / "f.0001.exr");
  Result r = run(args, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "f.0002.png"));
  EXPECT_EQ(fs::last_write_time(dir / "f.0001.exr"), frame1) << "a whole frame was rendered again";
}

// SIGINT and SIGTERM: out within a second, non-zero, temporaries removed, no partial frame.
void expect_quick_clean_stop(int sig, bool while_writing) {
  auto dir = testing::temp_folder();
  const fs::path out = dir / ("out" + std::to_string(sig));
  fs::create_directories(out);
  bool sent = false;
  // Sent while rendering, 1.5 s in: enough frames that the render is still going then (three
  // of these small frames take about a second now).
  const std::string frames = while_writing ? "1-3" : "1-24";
  for (int attempt = 0; attempt < 5 && !sent; ++attempt) {
    const pid_t pid = start(shot_args(out / "f.####.exr", frames), dir);
    if (while_writing) {
      sent = wait_for_temporary(pid, out, 120);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(1500));
      sent = true;
    }
    const auto t0 = Clock::now();
    if (sent) kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!sent) continue;
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    EXPECT_LT(seconds, 1.0) << "took " << seconds << " s to stop";
    EXPECT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) != 0));
  }
  ASSERT_TRUE(sent) << "never saw a frame being written";
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".tmp") << "temporary left: " << e.path();
    if (e.path().extension() == ".exr") EXPECT_TRUE(complete_exr(e.path())) << e.path();
  }
}

TEST(Faults, SigtermWhileWritingStopsAtOnceAndCleansUp) {
  expect_quick_clean_stop(SIGTERM, true);
}

TEST(Faults, SigintWhileWritingStopsAtOnceAndCleansUp) {
  expect_quick_clean_stop(SIGINT, true);
}

TEST(Faults, SigintWhileRenderingStopsAtOnce) {
  expect_quick_clean_stop(SIGINT, false);
}

// A full disk, simulated by a file size limit (writes then fail with EFBIG, as with ENOSPC):
// status 1, one error line naming the output, nothing at the final path, no temporary.
TEST(Faults, FullDiskFailsWithStatusOneAndLeavesNothing) {
  auto dir = testing::temp_folder();
  const std::string out = (dir / "f.exr").string();
  // 16 blocks of 512 bytes: the frame (hundreds of KB) cannot fit; SIGXFSZ ignored, so the
  // write fails with EFBIG instead of killing tsun.
  testing::write_text(dir / "full.sh", "cd '" + dir.string() + "'\nulimit -f 16\ntrap '' XFSZ\n" +
                                           "TSUN_CACHE_DIR='" + (dir / "cache").string() + "' " +
                                           TSUN_BINARY + " render " + sample_scene() + " -f 1 -o " +
                                           out + kShot + " 2>err.txt\n");
  const int raw = std::system(("bash " + (dir / "full.sh").string()).c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 1);
  const std::string err = testing::read_bytes(dir / "err.txt");
  EXPECT_NE(err.find("tsun: error: " + out), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_TRUE(temporaries_in(dir).empty());
}

// A folder tsun may not create files in (/proc: even root cannot): status 1, naming the path.
TEST(Faults, UnwritableFolderFailsWithStatusOne) {
  auto dir = testing::temp_folder();
  Result r = run("render " + sample_scene() + " -f 1 -o /proc/tsun_f.exr" + kShot, dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("tsun: error: /proc/tsun_f.exr"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/proc/tsun_f.exr"));
}

// The executable finds the code that calls OpenImageIO (lib/tsun/tsun_image.so) beside its
// bin/, as installed. Without it, or with a file that is not this build's module, a render says
// so before it paints anything (status 1, the path named, no frame); with it copied beside, the
// copied executable renders.
TEST(Faults, AnExecutableWithoutItsImageModuleSaysSoAndWritesNothing) {
  auto dir = testing::temp_folder();
  const fs::path built(TSUN_BINARY);
  const fs::path module = built.parent_path().parent_path() / "lib" / "tsun" / "tsun_image.so";
  ASSERT_TRUE(fs::exists(module));
  fs::create_directories(dir / "bin");
  fs::copy_file(built, dir / "bin" / "tsun");
  const fs::path copied_module = dir / "lib" / "tsun" / "tsun_image.so";
  auto render = [&](const std::string& out) {
    const std::string cmd = "cd '" + dir.string() + "' && TSUN_CACHE_DIR='" +
                            (dir / "cache").string() + "' '" + (dir / "bin" / "tsun").string() +
                            "' render " + sample_scene() + " -f 1 -o " + out + kShot +
                            " 2>err.txt >/dev/null";
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  };
  auto err = [&] { return testing::read_bytes(dir / "err.txt"); };

  EXPECT_EQ(render("missing.exr"), 1);
  EXPECT_NE(err().find("tsun: error: cannot load tsun's image module: " + copied_module.string() +
                       " is missing"),
            std::string::npos)
      << err();
  EXPECT_EQ(err().find("making"), std::string::npos) << "it worked first: " << err();
  EXPECT_FALSE(fs::exists(dir / "missing.exr"));

  // A shared library that is not tsun's module (the C library's math).
  fs::create_directories(copied_module.parent_path());
  fs::copy_file("/lib/x86_64-linux-gnu/libm.so.6", copied_module);
  EXPECT_EQ(render("foreign.exr"), 1);
  EXPECT_NE(err().find(copied_module.string() + " is not the image module of this tsun"),
            std::string::npos)
      << err();
  EXPECT_FALSE(fs::exists(dir / "foreign.exr"));

  fs::copy_file(module, copied_module, fs::copy_options::overwrite_existing);
  EXPECT_EQ(render("f.exr"), 0) << err();
  EXPECT_TRUE(complete_exr(dir / "f.exr"));
  EXPECT_TRUE(temporaries_in(dir).empty());
}

}  // namespace
}  // namespace tsun::e2e
