#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "scene/sph_params.hpp"

namespace wctgv {
namespace {

// docs/sph.md's options table, key -> default as written there ("| `shiftR`, `shiftN` | 0.2, 4 |"
// gives two).
std::map<std::string, std::string> documentedDefaults() {
  std::ifstream in(std::string(WCTGV_DOCS_DIR) + "/sph.md");
  std::map<std::string, std::string> out;
  std::string line;
  bool inTable = false;
  while (std::getline(in, line)) {
    if (line.rfind("## Options", 0) == 0)
      inTable = true;
    else if (inTable && line.rfind("## ", 0) == 0)
      break;
    if (!inTable || line.rfind("| `", 0) != 0) continue;
    std::stringstream cells(line.substr(1));
    std::string keys, defaults;
    std::getline(cells, keys, '|');
    std::getline(cells, defaults, '|');
    std::stringstream k(keys), d(defaults);
    std::string key, value;
    while (std::getline(k, key, ',') && std::getline(d, value, ',')) {
      const auto a = key.find('`'), b = key.rfind('`');
      const auto v0 = value.find_first_not_of(' '), v1 = value.find_last_not_of(' ');
      out[key.substr(a + 1, b - a - 1)] = value.substr(v0, v1 - v0 + 1);
    }
  }
  return out;
}

// The docs' table is written by hand: every key of sphFields() must be in it with the default a
// case gets (its hOverDx once said 2 when the default had been 2.5 for a while).
TEST(SphParams, TheDocsTableHasEveryKeyWithItsDefault) {
  const std::map<std::string, std::string> docs = documentedDefaults();
  ASSERT_GE(docs.size(), 10u) << "docs/sph.md's options table not found";
  const SphParams defaults;
  for (const auto& f : sphFields()) {
    const auto it = docs.find(f.key);
    ASSERT_NE(it, docs.end()) << f.key << " is not in docs/sph.md's options table";
    EXPECT_EQ(it->second, f.text(defaults)) << f.key;
  }
  EXPECT_EQ(docs.size(), sphFields().size()) << "docs/sph.md lists a key the table does not have";
}

}  // namespace
}  // namespace wctgv
