#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <fstream>

#include "core/error.hpp"
#include "foam/field_reader.hpp"
#include "support/expect_error.hpp"
#include "support/temp_dir.hpp"

namespace wctgv::foam {
namespace {

using wctgv::testing::expectError;
using wctgv::testing::TempDir;

std::string header(const char* cls, const char* format = "ascii", const char* arch = nullptr) {
  std::string h =
      std::string("/* banner */\nFoamFile\n{\n    version 2.0;\n    format ") + format + ";\n";
  if (arch) h += std::string("    arch \"") + arch + "\";\n";
  return h + "    class " + cls + ";\n    object x;\n}\n// comment\n";
}

TEST(FieldReader, AsciiVectorWithCommentsAndBoundary) {
  const std::string text =
      header("volVectorField") +
      "dimensions [0 1 -1 0 0 0 0];\n"
      "internalField nonuniform List<vector> 3\n(\n(1 2 0)\n// mid\n(-3.5e-2 +4 0)\n(5 6 7)\n);\n"
      "boundaryField\n{\n  left { type cyclic; }\n  p0 { type processor; value nonuniform "
      "List<vector> 2((1 1 1)(2 2 2)); }\n}\n";
  const FieldFile f = parseField(text, "U");
  EXPECT_EQ(f.components, 3);
  EXPECT_FALSE(f.uniform);
  EXPECT_EQ(f.values, (std::vector<double>{1, 2, 0, -3.5e-2, 4, 0, 5, 6, 7}));
}

TEST(FieldReader, UniformAndCompactUniformList) {
  EXPECT_EQ(parseField(header("volScalarField") + "internalField uniform 101325;\n", "p").values,
            std::vector<double>{101325});
  const FieldFile u =
      parseField(header("volVectorField") + "internalField uniform (1 0 0);\n", "U");
  EXPECT_TRUE(u.uniform);
  EXPECT_EQ(u.values, (std::vector<double>{1, 0, 0}));
  const FieldFile c =
      parseField(header("volScalarField") + "internalField nonuniform List<scalar> 4{2.5};\n", "p");
  EXPECT_EQ(c.values, (std::vector<double>{2.5, 2.5, 2.5, 2.5}));
}

std::string binaryList(const std::vector<double>& v) {
  std::string s = std::to_string(v.size() / 3) + "\n(";
  s.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  return s + ")";
}

TEST(FieldReader, BinarySkipsProcessorPatchValuesByByteCount) {
  const std::vector<double> internal = {1, 2, 3, 4, 5, 6};
  // Patch values whose bytes contain ';', '}' and ')': a token-based skipper would derail.
  std::vector<double> patch(3);
  std::memcpy(patch.data(), ";})(;{};;);}(}{;", 16);
  patch[2] = 0.0;
  const std::string text = header("volVectorField", "binary", "LSB;label=32;scalar=64") +
                           "internalField nonuniform List<vector> " + binaryList(internal) +
                           ";\nboundaryField\n{\n procBoundary0to1\n {\n  type processor;\n  value "
                           "nonuniform List<vector> " +
                           binaryList(patch) + ";\n }\n}\n";
  EXPECT_EQ(parseField(text, "U").values, internal);
  // ... in either order.
  const std::string reversed =
      header("volVectorField", "binary", "LSB;label=32;scalar=64") +
      "boundaryField\n{\n p\n {\n  type processor;\n  value nonuniform List<vector> " +
      binaryList(patch) + ";\n }\n}\ninternalField nonuniform List<vector> " +
      binaryList(internal) + ";\n";
  EXPECT_EQ(parseField(reversed, "U").values, internal);
}

TEST(FieldReader, ReadsGzipWhenThePlainFileIsAbsent) {
  TempDir tmp;
  const std::string text =
      header("volScalarField") + "internalField nonuniform List<scalar> 2(0.25 -1);\n";
  gzFile g = gzopen((tmp / "p.gz").c_str(), "wb");
  gzwrite(g, text.data(), static_cast<unsigned>(text.size()));
  gzclose(g);
  const FieldFile f = readField(tmp / "p");
  EXPECT_EQ(f.values, (std::vector<double>{0.25, -1}));
  EXPECT_EQ(f.file, tmp / "p.gz");
}

TEST(FieldReader, BadFilesNameFileLineAndProblem) {
  expectError<IoError>([] { readField("/nonexistent/0/U"); }, "/nonexistent/0/U: no such file");
  expectError<InputError>(
      [] {
        parseField(header("volScalarField") + "internalField nonuniform List<scalar> 3\n(\n1\n2\n",
                   "0/p");
      },
      "0/p:14: internalField: expected a number for element 2, got end of file (truncated?)");
  expectError<InputError>(
      [] {
        parseField(header("volScalarField") + "internalField nonuniform List<scalar> 2(1 x);\n",
                   "0/p");
      },
      "0/p:10: internalField: expected a number for element 1, got 'x);");
  expectError<InputError>(
      [] {
        parseField(header("volScalarField", "binary", "MSB;label=32;scalar=64") +
                       "internalField uniform 0;\n",
                   "p");
      },
      "entry 'arch': expected a little-endian (LSB) arch, got \"MSB;label=32;scalar=64\"");
  expectError<InputError>(
      [] {
        parseField(header("volScalarField", "binary", "LSB;label=32;scalar=64") +
                       "internalField nonuniform List<scalar> 100\n(" + std::string(40, 'x'),
                   "p");
      },
      "p:12: internalField: a list of 100 elements cannot fit in the 40 bytes left in the file "
      "(truncated?)");
  expectError<InputError>(
      [] { parseField(header("volTensorField") + "internalField uniform 0;", "T"); },
      "entry 'class': expected volScalarField or volVectorField, got 'volTensorField'");
  expectError<InputError>(
      [] { parseField(header("volScalarField") + "dimensions [0 0 0 0 0 0 0];\n", "p"); },
      "p:11: missing entry 'internalField'");
  expectError<InputError>([] { parseField("internalField uniform 0;", "p"); },
                          "p:1: expected a FoamFile header");
  // Sizes no file could hold fail before any allocation.
  expectError<InputError>(
      [] {
        parseField(
            header("volScalarField") + "internalField nonuniform List<scalar> 99999999999(1);",
            "p");
      },
      "internalField: expected a list size in [0, 2^31), got '99999999999'");
  expectError<InputError>(
      [] {
        parseField(
            header("volScalarField") + "internalField nonuniform List<scalar> 2000000000(1);", "p");
      },
      "internalField: a list of 2000000000 elements cannot fit in the");
  expectError<InputError>(
      [] {
        parseField(
            header("volScalarField") + "internalField nonuniform List<scalar> 2000000000{0};", "p");
      },
      "internalField: uniform list of 2000000000 elements, more than the 134217728 expected");
}

}  // namespace
}  // namespace wctgv::foam
