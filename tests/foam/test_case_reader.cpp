#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_writer.hpp"
#include "foam/field_writer.hpp"
#include "foam/mesh.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::foam {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

TEST(Times, ListedNumericallyAndSelectedAsOpenFoamDoes) {
  TempDir tmp;
  for (const char* d : {"0", "0.1", "0.05", "1e-3", "constant", "system", "0.2", "postProcessing"})
    std::filesystem::create_directories(tmp / d);
  const auto times = listTimes(tmp.path());
  ASSERT_EQ(times.size(), 5u);
  EXPECT_EQ(times[0].name, "0");
  EXPECT_EQ(times[1].name, "1e-3");
  EXPECT_EQ(times[4].name, "0.2");
  auto names = [](const std::vector<TimeDir>& v) {
    std::string s;
    for (const auto& t : v) s += t.name + " ";
    return s;
  };
  EXPECT_EQ(names(selectTimes(times, "latest")), "0.2 ");
  EXPECT_EQ(names(selectTimes(times, "all")), "0 1e-3 0.05 0.1 0.2 ");
  EXPECT_EQ(names(selectTimes(times, "0.05:0.1")), "0.05 0.1 ");
  EXPECT_EQ(names(selectTimes(times, ":0.001,0.2")), "0 1e-3 0.2 ");
  EXPECT_EQ(names(selectTimes(times, "0.1:")), "0.1 0.2 ");
  EXPECT_EQ(names(selectTimes(times, "0.10000000000001")), "0.1 ");
  expectError<UsageError>([&] { selectTimes(times, "0.3"); },
                          "--time: '0.3' matches no time directory");
  expectError<UsageError>([&] { selectTimes(times, "a:b"); },
                          "--time: expected a range like 0.1:0.5, got 'a:b'");
}

TEST(CaseReader, AListShorterThanTheMeshIsAnError) {
  TempDir tmp;
  Scene s;
  s.cells = 8;
  writeCase(tmp / "c", s, false);
  std::filesystem::create_directories(tmp / "c/0.5");
  VolField p{"p", "[1 -1 -2 0 0 0 0]", 1, std::vector<double>(63, 0.0), {}, {}};
  writeVolField(tmp / "c/0.5", "0.5", p, FoamFormat::Ascii);
  const CaseReader reader(tmp / "c");
  EXPECT_FALSE(reader.decomposed());
  ASSERT_EQ(reader.times().size(), 2u);
  expectError<InputError>([&] { reader.field(reader.times()[1], "p"); },
                          "c/0.5/p: internalField has 63 values, expected one per cell (64)");
  expectError<IoError>([&] { reader.field(reader.times()[1], "U"); }, "c/0.5/U: no such file");
  EXPECT_FALSE(reader.hasField(reader.times()[1], "rho"));
}

TEST(CaseReader, DecomposedFieldsAreScatteredThroughCellProcAddressing) {
  TempDir tmp;
  Scene s;
  s.cells = 4;
  writeCase(tmp / "c", s, false);
  // Two processors holding the odd and the even cells.
  for (int proc = 0; proc < 2; ++proc) {
    const std::string dir = tmp / ("c/processor" + std::to_string(proc));
    std::filesystem::create_directories(dir + "/constant/polyMesh");
    std::filesystem::create_directories(dir + "/0.1");
    std::string addressing =
        "FoamFile { version 2.0; format ascii; class labelList; object cellProcAddressing; }\n8\n(";
    std::vector<double> values;
    for (int c = proc; c < 16; c += 2) {
      addressing += " " + std::to_string(c);
      values.push_back(100.0 + c);
    }
    writeFileAtomic(dir + "/constant/polyMesh/cellProcAddressing", addressing + " )\n");
    writeVolField(dir + "/0.1", "0.1", VolField{"p", "[1 -1 -2 0 0 0 0]", 1, values, {}, {}},
                  proc == 0 ? FoamFormat::Ascii : FoamFormat::Binary);
  }
  const CaseReader reader(tmp / "c");
  EXPECT_TRUE(reader.decomposed());
  EXPECT_EQ(reader.processors(), 2);
  ASSERT_EQ(reader.times().size(), 1u);
  const FieldFile p = reader.field(reader.times()[0], "p");
  ASSERT_EQ(p.values.size(), 16u);
  for (int c = 0; c < 16; ++c) EXPECT_EQ(p.values[static_cast<std::size_t>(c)], 100.0 + c);
}

TEST(CaseReader, DecomposedCellsMustCoverTheMeshOnce) {
  TempDir tmp;
  Scene s;
  s.cells = 4;
  writeCase(tmp / "c", s, false);
  const std::string dir = tmp / "c/processor0/constant/polyMesh";
  std::filesystem::create_directories(dir);
  std::string addressing =
      "FoamFile { version 2.0; format ascii; class labelList; object a; }\n16\n(";
  for (int c = 0; c < 15; ++c) addressing += " " + std::to_string(c);
  writeFileAtomic(dir + "/cellProcAddressing", addressing + " 3 )\n");
  expectError<InputError>(
      [&] { CaseReader r(tmp / "c"); },
      "processor0/constant/polyMesh/cellProcAddressing: cell 3 is also on processor 0");
  std::string fifteen = "FoamFile { version 2.0; format ascii; class labelList; object a; }\n15\n(";
  for (int c = 0; c < 15; ++c) fifteen += " " + std::to_string(c);
  writeFileAtomic(dir + "/cellProcAddressing", fifteen + " )\n");
  expectError<InputError>([&] { CaseReader r(tmp / "c"); },
                          "cellProcAddressing: cell 15 of the case's mesh is on no processor");
}

TEST(CaseReader, MissingCaseOrMesh) {
  expectError<IoError>([] { CaseReader("/nonexistent/case"); },
                       "/nonexistent/case: no such case directory");
  TempDir tmp;
  expectError<IoError>([&] { CaseReader r(tmp.path()); }, "constant/polyMesh: no mesh");
}

}  // namespace
}  // namespace wctgv::foam
