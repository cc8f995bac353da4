#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "scene/sph_params.hpp"

namespace wctgv {
namespace {

// docs/sph.md's options table, key -> the two presets' values as written there, eulerian then
// lagrangian ("| `shiftR`, `shiftN` | -, - | 0.2, 4 |" gives two keys; "-": the motion ignores it).
std::map<std::string, std::pair<std::string, std::string>> documentedPresets() {
  std::ifstream in(std::string(WCTGV_DOCS_DIR) + "/sph.md");
  std::map<std::string, std::pair<std::string, std::string>> out;
  std::string line;
  bool inTable = false;
  auto trim = [](const std::string& v) {
    const auto v0 = v.find_first_not_of(' '), v1 = v.find_last_not_of(' ');
    return v0 == std::string::npos ? std::string() : v.substr(v0, v1 - v0 + 1);
  };
  while (std::getline(in, line)) {
    if (line.rfind("## Options", 0) == 0)
      inTable = true;
    else if (inTable && line.rfind("## ", 0) == 0)
      break;
    if (!inTable || line.rfind("| `", 0) != 0) continue;
    std::stringstream cells(line.substr(1));
    std::string keys, eulerian, lagrangian;
    std::getline(cells, keys, '|');
    std::getline(cells, eulerian, '|');
    std::getline(cells, lagrangian, '|');
    std::stringstream k(keys), e(eulerian), l(lagrangian);
    std::string key, ev, lv;
    while (std::getline(k, key, ',') && std::getline(e, ev, ',') && std::getline(l, lv, ',')) {
      const auto a = key.find('`'), b = key.rfind('`');
      out[key.substr(a + 1, b - a - 1)] = {trim(ev), trim(lv)};
    }
  }
  return out;
}

// The docs' table is written by hand: every key of sphFields() must be in it with the value each
// motion's preset gives a case (its hOverDx once said 2 when the default had been 2.5 for a while).
TEST(SphParams, TheDocsTableHasEveryKeyWithBothPresets) {
  const auto docs = documentedPresets();
  ASSERT_GE(docs.size(), 10u) << "docs/sph.md's options table not found";
  for (const auto& f : sphFields()) {
    const auto it = docs.find(f.key);
    ASSERT_NE(it, docs.end()) << f.key << " is not in docs/sph.md's options table";
    auto expected = [&](ParticleMotion m) {
      return sphKeyIgnored(f.key, m).empty() ? f.text(sphPreset(m)) : std::string("-");
    };
    EXPECT_EQ(it->second.first, expected(ParticleMotion::Eulerian)) << f.key;
    EXPECT_EQ(it->second.second, expected(ParticleMotion::Lagrangian)) << f.key;
  }
  EXPECT_EQ(docs.size(), sphFields().size()) << "docs/sph.md lists a key the table does not have";
}

// The Eulerian preset is the struct's defaults (a Scene{} runs it), and each preset is valid.
TEST(SphParams, EachMotionSelectsAValidPreset) {
  EXPECT_EQ(sphPreset(ParticleMotion::Eulerian).motion, ParticleMotion::Eulerian);
  for (const auto& f : sphFields())
    EXPECT_EQ(f.text(sphPreset(ParticleMotion::Eulerian)), f.text(SphParams{})) << f.key;
  const SphParams l = sphPreset(ParticleMotion::Lagrangian);
  EXPECT_EQ(l.motion, ParticleMotion::Lagrangian);
  EXPECT_TRUE(l.shifting);
  EXPECT_NO_THROW(l.validate());
  EXPECT_EQ(sphScheme(l), "lagrangian");
  EXPECT_EQ(sphScheme(SphParams{}), "eulerian");
  EXPECT_EQ(sphKeyIgnored("filter", ParticleMotion::Lagrangian), "");
  EXPECT_EQ(sphKeyIgnored("shiftR", ParticleMotion::Eulerian),
            "means nothing for motion eulerian (the particles do not move); remove it, or set "
            "motion lagrangian");
}

}  // namespace
}  // namespace wctgv
