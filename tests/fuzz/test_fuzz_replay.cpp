// Replays the fuzzers' seed corpus and every input they ever crashed on through the same entry
// functions, built with the normal compiler: a fixed crash stays fixed without libFuzzer.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/fuzz_entry.hpp"

namespace {

namespace fs = std::filesystem;
using wctgv::fuzz::Target;

std::vector<fs::path> filesUnder(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

std::string contents(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every input either parses or is rejected with an InputError (exit code 3) whose message is one
// line naming the file; a different exception type escapes run() and fails the test.
// Seeds are real files: those named *.rejected are ones the parser must refuse (a
// surfaceScalarField given to the field reader), every other seed must parse.
void replay(Target target, const fs::path& dir, bool seeds, int& parsed, int& rejected) {
  for (const fs::path& file : filesUnder(dir)) {
    SCOPED_TRACE(file.string());
    const std::string input = contents(file);
    std::optional<wctgv::fuzz::Rejection> r;
    try {
      r = wctgv::fuzz::run(target, reinterpret_cast<const std::uint8_t*>(input.data()),
                           input.size());
    } catch (const std::exception& e) {
      ADD_FAILURE() << "escaped as a non-wctgv exception: " << e.what();
      continue;
    }
    const bool expectRejected = file.extension() == ".rejected";
    if (!r) {
      ++parsed;
      EXPECT_FALSE(expectRejected) << "parsed, expected a rejection";
      continue;
    }
    ++rejected;
    if (seeds && !expectRejected) ADD_FAILURE() << "a real file was rejected: " << r->message;
    EXPECT_EQ(r->exitCode, 3) << r->message;
    EXPECT_EQ(r->message.find('\n'), std::string::npos) << r->message;
    EXPECT_NE(r->message.find(wctgv::fuzz::fileNameOf(target)), std::string::npos)
        << "the message does not name the file: " << r->message;
  }
}

TEST(FuzzReplay, SeedsParseAndRegressionsAreCleanErrors) {
  const fs::path root = WCTGV_FUZZ_DIR;
  int seedsTotal = 0, regressionsTotal = 0;
  for (Target t : wctgv::fuzz::allTargets()) {
    SCOPED_TRACE(wctgv::fuzz::name(t));
    int parsed = 0, rejected = 0;
    replay(t, root / "corpus" / wctgv::fuzz::name(t), true, parsed, rejected);
    EXPECT_GE(parsed, 3) << "the seed corpus of " << wctgv::fuzz::name(t) << " is missing";
    seedsTotal += parsed + rejected;
    parsed = rejected = 0;
    replay(t, root / "regressions" / wctgv::fuzz::name(t), false, parsed, rejected);
    regressionsTotal += parsed + rejected;
  }
  std::cout << "fuzz replay: " << seedsTotal << " seeds, " << regressionsTotal
            << " regression inputs\n";
}

}  // namespace
