// The bad-input corpus (tests/bad-input, written by its make_corpus.py): every case is refused
// with exit status 2 and exactly one error line, which names the file (and its line where the
// reader knows it); nothing is written, no temporary is left, nothing crashes or hangs.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <set>
#include <sstream>

#include "run_tsun.h"

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;

struct Case {
  std::string command, input, mention, extra;
};

std::vector<Case> corpus_cases(const fs::path& corpus) {
  std::ifstream in(corpus / "cases.txt");
  std::vector<Case> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, '\t');) fields.push_back(f);
    if (fields.size() < 3) {
      ADD_FAILURE() << "bad line in cases.txt: " << line;
      continue;
    }
    Case c{fields[0], fields[1], fields[2], fields.size() > 3 ? fields[3] : ""};
    for (size_t at; (at = c.extra.find("{corpus}")) != std::string::npos;)
      c.extra.replace(at, 8, corpus.string());
    out.push_back(c);
  }
  return out;
}

// Every file under `dir`, as relative paths.
std::set<std::string> files_under(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    out.insert(fs::relative(e.path(), dir).string());
  return out;
}

// What each command writes, all inside `out`.
std::string outputs_for(const std::string& command, const fs::path& out) {
  const std::string o = out.string();
  if (command == "render-own-outputs") return " --progress none";  // the scene's own paths
  if (command == "render")
    return " -o " + o + "/f.####.exr --preview " + o + "/f.####.png --stats " + o +
           "/s.json --progress none";
  if (command == "prepare") return " --cache " + o + "/c.tsurf --stats " + o + "/s.json";
  if (command == "stroke" || command == "paint2d")
    return " -o " + o + "/o.exr --preview " + o + "/o.png --stats " + o + "/s.json" +
           (command == "paint2d" ? " --mesh " + o + "/m.png" : "");
  return "";
}

TEST(BadInputCorpus, EveryCaseIsRefusedCleanly) {
  const fs::path corpus = fs::path(TSUN_SOURCE_DIR) / "tests" / "bad-input";
  const std::vector<Case> cases = corpus_cases(corpus);
  ASSERT_GE(cases.size(), 80u) << "the corpus lost its cases (run make_corpus.py)";
  const std::set<std::string> before = files_under(corpus);
  const fs::path dir = testing::temp_folder();
  int n = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.command + " " + c.input + " " + c.extra);
    const fs::path out = dir / ("case" + std::to_string(n++));
    fs::create_directories(out);
    // A hang is a failure too: 20 s at most (timeout's status 124 is not 2; more under ASan).
    const int limit = int(20 * testing::kTimeScale);
    const std::string command = c.command == "render-own-outputs" ? "render" : c.command;
    const std::string args =
        command + " " + (corpus / c.input).string() + " " + c.extra + outputs_for(c.command, out);
    const auto t0 = std::chrono::steady_clock::now();
    const Result r = run(args, out, limit);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_LT(seconds, limit) << "took " << seconds << " s";
    if (seconds > 3 * testing::kTimeScale)
      std::cerr << "slow case (" << seconds << " s): " << c.input << "\n";
    EXPECT_EQ(r.status, 2) << r.err;
    // Exactly one error line, the last thing printed, naming what it must.
    std::vector<std::string> errors;
    std::stringstream lines(r.err);
    for (std::string line; std::getline(lines, line);)
      if (line.rfind("tsun: error: ", 0) == 0) errors.push_back(line);
    EXPECT_EQ(errors.size(), 1u) << r.err;
    if (errors.size() == 1) {
      EXPECT_NE(errors[0].find(c.mention), std::string::npos)
          << "expected '" << c.mention << "' in: " << errors[0];
      EXPECT_EQ(r.err.substr(r.err.size() - errors[0].size() - 1), errors[0] + "\n") << r.err;
    }
    // Nothing written: the case's folder holds only what run() captured.
    for (const auto& e : fs::recursive_directory_iterator(out)) {
      const std::string name = e.path().filename().string();
      EXPECT_TRUE(name == "stdout.txt" || name == "stderr.txt") << "written: " << e.path();
    }
  }
  EXPECT_EQ(files_under(corpus), before) << "a case wrote into the corpus";
}

}  // namespace
}  // namespace tsun::e2e
