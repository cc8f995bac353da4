// The numbers the docs give for the built-in studies are the code's, as tests/scene's options
// table is docs/sph.md's: docs/usage.md's table of the built-in studies (cases per study), and
// the runs of the studies that README.md, docs/performance.md and docs/reference.md quote.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "run/runner.hpp"
#include "study/builtin.hpp"
#include "study/spec.hpp"

namespace wctgv::study {
namespace {

std::string doc(const std::string& path) {
  std::ifstream in(std::string(WCTGV_DOCS_DIR) + "/" + path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A run per case and solver that runs it (a solver skips the cases that vary only keys it
// ignores): what `wctgv study` starts.
std::size_t runsOf(const std::vector<Case>& cases) {
  std::size_t n = 0;
  for (const Case& c : cases)
    for (const run::Runner* r : run::runners()) n += c.runs(r->name()) ? 1 : 0;
  return n;
}

TEST(BuiltinDocs, UsageListsEveryBuiltInStudyWithItsCases) {
  // "| `name` | what | cases |"
  std::map<std::string, std::size_t> documented;
  const std::string usage = doc("usage.md");
  const std::regex row("\n\\| `([a-z-]+)` \\|[^\n]*\\| ([0-9]+) \\|");
  for (auto it = std::sregex_iterator(usage.begin(), usage.end(), row);
       it != std::sregex_iterator(); ++it)
    documented[(*it)[1]] = std::stoul((*it)[2]);
  for (const std::string& name : builtinNames()) {
    ASSERT_TRUE(documented.count(name)) << "docs/usage.md's built-in studies lack " << name;
    EXPECT_EQ(documented[name], expand(loadSpec(name)).size()) << name;
    documented.erase(name);
  }
  EXPECT_TRUE(documented.empty()) << "docs/usage.md lists a study that is not built in: "
                                  << documented.begin()->first;
}

TEST(BuiltinDocs, TheRunsOfEachStudyAreThoseQuoted) {
  const auto defaults = expand(loadSpec("default"));
  const std::string quickStart = "out/mine: " + std::to_string(defaults.size()) + " cases, " +
                                 std::to_string(runsOf(defaults)) + " runs to make";
  EXPECT_NE(doc("../README.md").find(quickStart), std::string::npos) << "README.md: " << quickStart;
  const std::string modelError =
      "; " + std::to_string(runsOf(expand(loadSpec("model-error")))) + " runs, 2 to 8 s each";
  EXPECT_NE(doc("reference.md").find(modelError), std::string::npos)
      << "docs/reference.md: " << modelError;

  const std::string quoted =
      "`wctgv study mach`\n(64^2, t = 1, " + std::to_string(runsOf(expand(loadSpec("mach")))) +
      " runs";
  EXPECT_NE(doc("../README.md").find(quoted), std::string::npos) << "README.md: " << quoted;
  const std::string performance =
      "`wctgv study mach` (64^2, t = 1, " + std::to_string(runsOf(expand(loadSpec("mach")))) +
      " runs)";
  EXPECT_NE(doc("performance.md").find(performance), std::string::npos)
      << "docs/performance.md: " << performance;
}

}  // namespace
}  // namespace wctgv::study
