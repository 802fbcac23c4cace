// Cryptomatte in a rendered frame (output.cryptomatte): the layers and header the specification
// asks for, a manifest that round-trips, mattes that agree with tsun's coverage in Blender's own
// Cryptomatte node, and stroke names that persist from frame to frame.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "run_tsun.h"
#include "tsun/output/cryptomatte.h"

namespace tsun::e2e {
namespace {

namespace fs = std::filesystem;

struct MatteType {
  std::string name;
  std::map<std::string, std::string> manifest;  // name -> hex
};

std::map<std::string, MatteType> matte_types(const Exr& e) {
  std::map<std::string, MatteType> out;
  for (const OIIO::ParamValue& p : e.spec.extra_attribs) {
    const std::string n = p.name().string();
    if (n.rfind("cryptomatte/", 0) != 0) continue;
    const std::string key = n.substr(12, n.find('/', 12) - 12), what = n.substr(n.rfind('/') + 1);
    const std::string value = p.get_string();
    if (what == "name") out[key].name = value;
    if (what == "manifest") {
      const nlohmann::json manifest = nlohmann::json::parse(value);
      for (const auto& [k, v] : manifest.items()) out[key].manifest[k] = v.get<std::string>();
    }
    if (what == "hash") EXPECT_EQ(value, "MurmurHash3_32");
    if (what == "conversion") EXPECT_EQ(value, "uint32_to_float32");
  }
  return out;
}

// tsun's coverage of `name` at each pixel: the sum of its ranks' coverages.
std::vector<float> coverage(const Exr& e, const std::string& type, const std::string& name) {
  const float id = cryptomatte_id(name);
  std::vector<float> out(size_t(e.spec.width) * e.spec.height, 0.0f);
  for (int layer = 0;; ++layer) {
    char prefix[64];
    std::snprintf(prefix, sizeof prefix, "%s%02d.", type.c_str(), layer);
    const int r = e.channel(std::string(prefix) + "R");
    if (r < 0) break;
    const int ch[4] = {r, e.channel(std::string(prefix) + "G"),
                       e.channel(std::string(prefix) + "B"), e.channel(std::string(prefix) + "A")};
    for (size_t p = 0; p < out.size(); ++p)
      for (int k = 0; k < 4; k += 2)
        if (e.at(p, ch[k]) == id) out[p] += e.at(p, ch[k + 1]);
  }
  return out;
}

struct Frames {
  fs::path dir;     // this test's own folder
  fs::path frames;  // where f.0001.exr and f.0002.exr are
  Exr one, two;
};

// Frames 1 and 2 of the four-style sample with all three mattes, rendered once per test run:
// each test is a process of its own, so the first renders into the tests' shared cache (under a
// name of its own, then renamed into place, holding a lock) and the others read what it left.
const Frames& frames() {
  static Frames f = [] {
    Frames r;
    r.dir = testing::temp_folder();
    // Named after this build of tsun, so a rebuilt tsun renders them afresh.
    const auto built = fs::last_write_time(TSUN_BINARY).time_since_epoch().count();
    r.frames = fs::path(TSUN_TEST_CACHE_DIR) / ("cryptomatte-frames-" + std::to_string(built) +
                                                "-" + std::to_string(fs::file_size(TSUN_BINARY)));
    // One test renders while the others wait (ctest runs them side by side).
    fs::create_directories(TSUN_TEST_CACHE_DIR);
    const int lock = ::open((r.frames.string() + ".lock").c_str(), O_CREAT | O_RDWR, 0644);
    if (lock >= 0) ::flock(lock, LOCK_EX);
    if (!fs::exists(r.frames / "f.0002.exr")) {
      const fs::path mine = r.frames.string() + "." + std::to_string(::getpid());
      fs::create_directories(mine / "out");  // the sample's previews go there
      const std::string scene =
          std::string(TSUN_SOURCE_DIR) + "/samples/li_river/li_river_tsun.yaml";
      const Result run_result =
          run("render " + scene +
                  " -f 1-2 --set render.width=480 --set render.height=270"
                  " --set 'output.cryptomatte=[style, region, stroke]' --progress none -o " +
                  (mine / "f.####.exr").string(),
              mine);
      EXPECT_EQ(run_result.status, 0) << run_result.err;
      std::error_code ec;
      fs::rename(mine, r.frames, ec);  // another test may have got there first: use its
      if (ec) r.frames = mine;
    }
    if (lock >= 0) ::close(lock);  // and with it the lock
    r.one = read_exr(r.frames / "f.0001.exr");
    r.two = read_exr(r.frames / "f.0002.exr");
    return r;
  }();
  return f;
}

TEST(Cryptomatte, LayersHeaderAndManifestFollowTheSpecification) {
  const Exr& e = frames().one;
  ASSERT_GT(e.spec.width, 0);
  const auto types = matte_types(e);
  std::set<std::string> names;
  for (const auto& [key, t] : types) {
    names.insert(t.name);
    // The key: the first 7 hex digits of the type name's hash.
    char hex[9];
    std::snprintf(hex, sizeof hex, "%08x", murmur3_32(t.name));
    EXPECT_EQ(key, std::string(hex, 7)) << t.name;
    // At least 6 ranks: three layers of R G B A.
    for (int layer = 0; layer < 3; ++layer)
      for (const char* c : {"R", "G", "B", "A"}) {
        char ch[64];
        std::snprintf(ch, sizeof ch, "%s%02d.%s", t.name.c_str(), layer, c);
        EXPECT_GE(e.channel(ch), 0) << ch;
      }
    // Every name hashes to its manifest entry; every id in the pixels is in the manifest.
    std::set<float> ids;
    for (const auto& [name, h] : t.manifest) {
      EXPECT_EQ(cryptomatte_hex(cryptomatte_id(name)), h) << name;
      ids.insert(cryptomatte_id(name));
    }
    size_t seen = 0;
    for (int layer = 0; layer < 3; ++layer)
      for (const char* c : {"R", "B"}) {
        char ch[64];
        std::snprintf(ch, sizeof ch, "%s%02d.%s", t.name.c_str(), layer, c);
        const int i = e.channel(ch);
        for (size_t p = 0; p < size_t(e.spec.width) * e.spec.height; ++p) {
          const float id = e.at(p, i);
          if (id == 0) continue;
          ++seen;
          ASSERT_TRUE(ids.count(id)) << ch << " pixel " << p << " has an id not in the manifest";
        }
      }
    EXPECT_GT(seen, 1000u) << t.name;
  }
  EXPECT_EQ(names, (std::set<std::string>{"CryptoStyle", "CryptoRegion", "CryptoStroke"}));
}

TEST(Cryptomatte, AStylesMatteTimesInkIsItsLayerAndStrokesAddUpToTheirStyle) {
  const Exr& e = frames().one;
  ASSERT_GT(e.spec.width, 0);
  const int ink = e.channel("ink.Y");
  const auto types = matte_types(e);
  for (const std::string style : {"outline", "hemp_fiber", "axe_cut", "lotus_leaf", "boneless"}) {
    const int layer = e.channel(style + ".Y");
    if (layer < 0) continue;
    const std::vector<float> c = coverage(e, "CryptoStyle", style);
    std::vector<float> strokes(c.size(), 0.0f);
    for (const auto& [key, t] : types)
      if (t.name == "CryptoStroke")
        for (const auto& [name, h] : t.manifest)
          if (name.rfind(style + "/", 0) == 0) {
            const std::vector<float> s = coverage(e, "CryptoStroke", name);
            for (size_t p = 0; p < s.size(); ++p) strokes[p] += s[p];
          }
    double worst = 0, worst_strokes = 0;
    for (size_t p = 0; p < c.size(); ++p) {
      worst = std::max(worst, std::abs(double(c[p]) * e.at(p, ink) - e.at(p, layer)));
      // Ranks hold the 6 largest shares of a pixel: where a pixel had more strokes, the
      // smallest are left out, so the strokes' sum may fall short of the style, never exceed it.
      worst_strokes = std::max(worst_strokes, double(strokes[p]) - c[p]);
    }
    EXPECT_LT(worst, 1e-5) << style;
    EXPECT_LT(worst_strokes, 1e-4) << style;
  }
  // A region's matte times ink.Y is the sum of its styles' layers (the sample's cliffs:
  // lotus-leaf and axe-cut; the outline has no region of its own name, so it is
  // outline/region).
  const std::map<std::string, std::vector<std::string>> regions{
      {"cliffs", {"lotus_leaf", "axe_cut"}},
      {"slopes", {"hemp_fiber"}},
      {"wash", {"boneless"}},
      {"outline/region", {"outline"}}};
  for (const auto& [region, styles] : regions) {
    const std::vector<float> c = coverage(e, "CryptoRegion", region);
    double worst = 0, total = 0;
    for (size_t p = 0; p < c.size(); ++p) {
      double want = 0;
      for (const std::string& st : styles) want += e.at(p, e.channel(st + ".Y"));
      worst = std::max(worst, std::abs(double(c[p]) * e.at(p, ink) - want));
      total += want;
    }
    EXPECT_GT(total, 10) << region;
    EXPECT_LT(worst, 1e-5) << region;
  }
}

TEST(Cryptomatte, BlendersCryptomatteNodeKeysTheSameMattes) {
  const Frames& f = frames();
  ASSERT_GT(f.one.spec.width, 0);
  // A style, and the stroke with the most ink in the frame.
  std::string stroke;
  double most = 0;
  for (const auto& [key, t] : matte_types(f.one))
    if (t.name == "CryptoStroke")
      for (const auto& [name, h] : t.manifest) {
        if (name.rfind("hemp_fiber/", 0) != 0) continue;
        double sum = 0;
        for (float v : coverage(f.one, "CryptoStroke", name)) sum += v;
        if (sum > most) most = sum, stroke = name;
      }
  ASSERT_FALSE(stroke.empty());
  const fs::path out = f.dir / "blender";
  fs::create_directories(out);
  const std::string cmd = "blender -b --factory-startup -P " + std::string(TSUN_SOURCE_DIR) +
                          "/tests/blender/cryptomatte_matte.py -- " + out.string() + " " +
                          (f.frames / "f.0001.exr").string() +
                          " CryptoStyle=hemp_fiber CryptoRegion=cliffs 'CryptoStroke=" + stroke +
                          "' > " + (out / "blender.log").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << testing::read_bytes(out / "blender.log");
  const std::pair<std::string, std::string> mattes[] = {
      {"CryptoStyle", "hemp_fiber"}, {"CryptoRegion", "cliffs"}, {"CryptoStroke", stroke}};
  for (int i = 0; i < 3; ++i) {
    const Exr b = read_exr(out / ("matte" + std::to_string(i) + "_0001.exr"));
    ASSERT_EQ(b.spec.width, f.one.spec.width);
    const std::vector<float> want = coverage(f.one, mattes[i].first, mattes[i].second);
    double worst = 0, sum = 0;
    for (size_t p = 0; p < want.size(); ++p) {
      worst = std::max(worst, std::abs(double(b.at(p, 0)) - want[p]));
      sum += want[p];
    }
    EXPECT_GT(sum, 5) << mattes[i].second;
    EXPECT_LT(worst, 1e-3) << mattes[i].first << " " << mattes[i].second;
  }
}

TEST(Cryptomatte, AStrokeKeepsItsNameAndMatteFromFrameToFrame) {
  const Frames& f = frames();
  ASSERT_GT(f.two.spec.width, 0);
  std::map<std::string, std::string> one, two;
  for (const auto& [key, t] : matte_types(f.one))
    if (t.name == "CryptoStroke") one = t.manifest;
  for (const auto& [key, t] : matte_types(f.two))
    if (t.name == "CryptoStroke") two = t.manifest;
  size_t kept = 0;
  for (const auto& [name, h] : one) kept += two.count(name);
  EXPECT_GE(double(kept), 0.9 * double(one.size())) << kept << " of " << one.size();
  // The strokes with most ink keep about their place and size: the camera moves 6 m a frame.
  size_t checked = 0, steady = 0;
  for (const auto& [name, h] : one) {
    if (!two.count(name) || name.rfind("hemp_fiber/", 0) != 0) continue;
    const std::vector<float> a = coverage(f.one, "CryptoStroke", name),
                             b = coverage(f.two, "CryptoStroke", name);
    double sa = 0, sb = 0, xa = 0, xb = 0, ya = 0, yb = 0;
    const int W = f.one.spec.width;
    for (size_t p = 0; p < a.size(); ++p) {
      sa += a[p], xa += a[p] * double(p % W), ya += a[p] * double(p / W);
      sb += b[p], xb += b[p] * double(p % W), yb += b[p] * double(p / W);
    }
    if (sa < 20) continue;
    ++checked;
    steady += std::abs(sb / sa - 1) < 0.35 && std::hypot(xa / sa - xb / sb, ya / sa - yb / sb) < 6;
  }
  // Most: a hemp-fiber line ends where it joins one painted before it (min_gap), so where two
  // lines meet, one may end a little sooner or later on the next frame.
  EXPECT_GT(checked, 5u);
  EXPECT_GE(double(steady), 0.8 * double(checked)) << steady << " of " << checked;
}

TEST(Cryptomatte, RegradeWithAMatteChangesOnlyThatStrokesInk) {
  const Frames& f = frames();
  ASSERT_GT(f.one.spec.width, 0);
  std::string stroke;
  for (const auto& [key, t] : matte_types(f.one))
    if (t.name == "CryptoStroke")
      for (const auto& [name, h] : t.manifest)
        if (name.rfind("hemp_fiber/", 0) == 0) stroke = name;
  ASSERT_FALSE(stroke.empty());
  const std::string recipe = std::string(TSUN_SOURCE_DIR) + "/pipeline/comp/regrade.sh ";
  const fs::path in = f.frames / "f.0001.exr", plain = f.dir / "plain.exr",
                 less = f.dir / "less.exr";
  ASSERT_EQ(std::system((recipe + in.string() + " " + plain.string() + " > /dev/null").c_str()), 0);
  ASSERT_EQ(std::system((recipe + in.string() + " " + less.string() + " --matte '" + stroke +
                         "=0.25' > /dev/null")
                            .c_str()),
            0);
  const Exr a = read_exr(plain), b = read_exr(less);
  const std::vector<float> c = coverage(f.one, "CryptoStroke", stroke);
  const int ink = f.one.channel("ink.Y");
  size_t changed = 0;
  for (size_t p = 0; p < c.size(); ++p) {
    const float before = a.at(p, a.channel("ink.Y")), after = b.at(p, b.channel("ink.Y"));
    if (c[p] == 0) {
      ASSERT_EQ(after, before) << "pixel " << p << " is not the stroke's";
      for (const char* ch : {"R", "G", "B"})
        ASSERT_EQ(b.at(p, b.channel(ch)), a.at(p, a.channel(ch)));
    } else {
      ASSERT_NEAR(after, before - 0.75 * c[p] * f.one.at(p, ink), 1e-5) << "pixel " << p;
      changed += after != before;
    }
  }
  EXPECT_GT(changed, 20u);
  // A name the frame does not have is refused.
  EXPECT_EQ(WEXITSTATUS(std::system((recipe + in.string() + " " + (f.dir / "x.exr").string() +
                                     " --matte nosuch=0 2> /dev/null")
                                        .c_str())),
            2);
}

TEST(Cryptomatte, InfoListsTheMattes) {
  const Frames& f = frames();
  ASSERT_GT(f.one.spec.width, 0);
  const Result r = run("info " + (f.frames / "f.0001.exr").string(), f.dir);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("matte     CryptoStyle: 6 ranks, 5 names"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("matte     CryptoStroke: 6 ranks, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("matte     CryptoRegion: 6 ranks, 4 names"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace tsun::e2e
