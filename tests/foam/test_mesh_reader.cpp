#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/mesh_reader.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::foam {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

void expectSameMesh(const PolyMesh& a, const PolyMesh& b) {
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.faceOffsets, b.faceOffsets);
  EXPECT_EQ(a.faceLabels, b.faceLabels);
  EXPECT_EQ(a.owner, b.owner);
  EXPECT_EQ(a.neighbour, b.neighbour);
  EXPECT_EQ(a.cells, b.cells);
  ASSERT_EQ(a.patches.size(), b.patches.size());
  for (std::size_t i = 0; i < a.patches.size(); ++i) {
    EXPECT_EQ(a.patches[i].name, b.patches[i].name);
    EXPECT_EQ(a.patches[i].type, b.patches[i].type);
    EXPECT_EQ(a.patches[i].start, b.patches[i].start);
    EXPECT_EQ(a.patches[i].size, b.patches[i].size);
    EXPECT_EQ(a.patches[i].neighbourPatch, b.patches[i].neighbourPatch);
  }
}

TEST(MeshReader, ReadsBackAsciiAndBinary) {
  const PolyMesh m = periodicSquare(5, 0.3);
  for (FoamFormat format : {FoamFormat::Ascii, FoamFormat::Binary}) {
    TempDir tmp;
    writePolyMesh(tmp.path(), m, format);
    const PolyMesh r = readPolyMesh(tmp.path());
    expectSameMesh(m, r);
    requirePeriodic2D(r, tmp.path());
  }
}

TEST(MeshReader, RejectsMeshesThatAreNotThePeriodicSquare) {
  TempDir tmp;
  writePolyMesh(tmp.path(), periodicSquare(4, 1.0), FoamFormat::Ascii);
  PolyMesh m = readPolyMesh(tmp.path());
  PolyMesh walls = m;
  walls.patches[0].type = "wall";
  expectError<InputError>(
      [&] { requirePeriodic2D(walls, "c/constant/polyMesh"); },
      "c/constant/polyMesh/boundary: patch 'left' is of type wall; the WC-TGV needs a "
      "periodic mesh");
  PolyMesh thick = m;
  thick.points[3 * 30 + 2] = 0.1;
  expectError<InputError>(
      [&] { requirePeriodic2D(thick, "c"); },
      "c/points: the mesh is not 2D: point 30 lies between the front and back planes");
  PolyMesh unpaired = m;
  unpaired.patches[0].neighbourPatch = "nowhere";
  expectError<InputError>(
      [&] { requirePeriodic2D(unpaired, "c"); },
      "c/boundary: cyclic patch 'left' (4 faces) has no neighbourPatch 'nowhere' of "
      "as many faces");
  PolyMesh noEmpty = m;
  noEmpty.patches.pop_back();
  expectError<InputError>([&] { requirePeriodic2D(noEmpty, "c"); }, "c/boundary: no empty patch");
}

TEST(MeshReader, BadFilesAreNamed) {
  TempDir tmp;
  writePolyMesh(tmp.path(), periodicSquare(4, 1.0), FoamFormat::Ascii);
  const std::string owner = readFile(tmp / "owner");
  writeFileAtomic(tmp / "owner", std::regex_replace(owner, std::regex("\n72\n\\("), "\n71\n("));
  expectError<InputError>([&] { readPolyMesh(tmp.path()); },
                          "owner (71 labels): expected ')', got '");
  writeFileAtomic(tmp / "owner", owner);
  const std::string faces = readFile(tmp / "faces");
  writeFileAtomic(tmp / "faces", std::regex_replace(faces, std::regex("\n4\\(1 "), "\n4(1e12 ",
                                                    std::regex_constants::format_first_only));
  expectError<InputError>(
      [&] { readPolyMesh(tmp.path()); },
      "faces: face 0 has the point label 1e+12, expected a whole number in [0, 2^31)");
  writeFileAtomic(tmp / "faces", faces);
  writeFileAtomic(tmp / "owner",
                  std::regex_replace(owner, std::regex("\n72\n\\(\n0\n"), "\n72\n(\n2147483647\n"));
  expectError<InputError>(
      [&] { readPolyMesh(tmp.path()); },
      "owner: cell label 2147483647 implies more cells than the 72 faces can bound");
  writeFileAtomic(tmp / "owner", owner);
  const std::string boundary = readFile(tmp / "boundary");
  writeFileAtomic(tmp / "boundary", std::regex_replace(boundary, std::regex("\n5\n"), "\n1\n"));
  expectError<InputError>([&] { readPolyMesh(tmp.path()); },
                          "expected ')' after 1 patches, got 'right'");
  writeFileAtomic(tmp / "boundary", boundary);
  std::filesystem::remove(tmp / "neighbour");
  expectError<IoError>([&] { readPolyMesh(tmp.path()); }, "neighbour: no such file");
}

}  // namespace
}  // namespace wctgv::foam
