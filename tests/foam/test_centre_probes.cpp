#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/case_writer.hpp"
#include "foam/centre_probes.hpp"
#include "foam/dictionary.hpp"
#include "foam/mesh.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::foam {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

// As OpenFOAM v1912 writes them (an 8^2 case's first rows, two probes of 16 kept).
const char* const kProbes =
    "# Probe 0 (0.3125 0.3125 0.0050000000000000001)\n"
    "# Probe 1 (0.4375 0.4375 0.0050000000000000001)\n"
    "#                  Probe                        0                        1\n"
    "#                   Time\n"
    "   0.0022727272727272731     -0.30949713673177898      0.31028880397229242\n"
    "   0.0045454545454545461     -0.30502173682910361       0.3057690908966148\n";
const char* const kMean =
    "# Region                 : all region0\n"
    "# Cells                  : 64\n"
    "# Volume                 : 1.25000000000000000e-01\n"
    "# Time                   \tvolAverage(p)\n"
    "0.00227272727273         \t2.48603221342236225e-14\n"
    "0.00454545454545         \t3.24514720650981303e-14\n";

TEST(CentreProbes, ReadsTheFunctionObjectsFilesAsOpenFoamWritesThem) {
  TempDir tmp;
  writeFileAtomic(tmp / "p", std::string(kProbes) + "   0.0068   1.0");  // a row being written
  const ProbeSeries p = readProbes(tmp / "p");
  ASSERT_EQ(p.locations.size(), 6u);
  EXPECT_EQ(p.locations[3], 0.4375);
  EXPECT_EQ(p.locations[5], 0.0050000000000000001);
  ASSERT_EQ(p.times.size(), 2u);
  EXPECT_EQ(p.times[1], 0.0045454545454545461);
  EXPECT_EQ(p.values[1][1], 0.3057690908966148);
  writeFileAtomic(tmp / "v.dat", kMean);
  const ValueSeries v = readFieldValue(tmp / "v.dat");
  ASSERT_EQ(v.times.size(), 2u);
  EXPECT_EQ(v.times[0], 0.00227272727273);
  EXPECT_EQ(v.values[1], 3.24514720650981303e-14);

  writeFileAtomic(tmp / "bad", std::string(kProbes) + "   0.0068   1.0\n");
  expectError<InputError>(
      [&] { readProbes(tmp / "bad"); },
      tmp / "bad" + ":7: expected the time and 2 values, got '   0.0068   1.0'");
  writeFileAtomic(tmp / "bad.dat", std::string(kMean) + "0.0068 x\n");
  expectError<InputError>([&] { readFieldValue(tmp / "bad.dat"); },
                          tmp / "bad.dat" + ":7: expected the time and one value, got '0.0068 x'");
}

// The case's controlDict carries both function objects, the probes at the 16 cell centres
// nearest the centre; a case without their output has none to read.
TEST(CentreProbes, EveryWrittenCaseHasThemAtTheCentreCells) {
  TempDir tmp;
  Scene s;
  s.cells = 8;
  s.scales.length = 2.0;
  s.endTime = 0.1;
  s.writeInterval = 0.1;
  writeCase(tmp / "c", s, false);
  const Dictionary control = Dictionary::read(tmp / "c/system/controlDict");
  const Dictionary::Entry* functions = control.find("functions");
  ASSERT_TRUE(functions && functions->dict);
  const Dictionary::Entry* probes = functions->dict->find(kCentreProbes);
  ASSERT_TRUE(probes && probes->dict);
  ASSERT_TRUE(functions->dict->find(kMeanPressure));
  const MeshGeometry g = computeGeometry(periodicSquare(8, 2.0));
  const auto cells = centreCells(g, 2.0);
  ASSERT_EQ(cells.size(), 16u);
  // The 4 x 4 block about the vertex (1, 1): centres 0.25 * (2.5 .. 5.5), h = 0.25.
  for (std::size_t c : cells) {
    EXPECT_LT(std::abs(g.cellCentres[3 * c] - 1.0), 0.4);
    EXPECT_LT(std::abs(g.cellCentres[3 * c + 1] - 1.0), 0.4);
  }
  const std::string text = readFile(tmp / "c/system/controlDict");
  EXPECT_NE(text.find("(0.875 0.875 0.125)"), std::string::npos) << text;
  EXPECT_NE(text.find("operation       volAverage;"), std::string::npos);
  EXPECT_FALSE(readCentreFiles(tmp / "c"));
  fs::create_directories(tmp / "c/postProcessing/centreProbes/0");
  fs::create_directories(tmp / "c/postProcessing/meanPressure/0");
  writeFileAtomic(tmp / "c/postProcessing/centreProbes/0/p", kProbes);
  EXPECT_FALSE(readCentreFiles(tmp / "c"));
  writeFileAtomic(tmp / "c/postProcessing/meanPressure/0/volFieldValue.dat", kMean);
  const auto files = readCentreFiles(tmp / "c");
  ASSERT_TRUE(files);
  EXPECT_EQ(files->mean.values.size(), 2u);
  removeCentreFiles(tmp / "c");
  EXPECT_FALSE(fs::exists(tmp / "c/postProcessing/centreProbes"));
}

}  // namespace
}  // namespace wctgv::foam
