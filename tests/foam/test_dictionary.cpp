#include <gtest/gtest.h>

#include "core/error.hpp"
#include "foam/dictionary.hpp"
#include "support/expect_error.hpp"

namespace wctgv::foam {
namespace {

using wctgv::testing::expectError;

TEST(Dictionary, ParsesEntriesSubDictionariesListsAndComments) {
  const char* text = R"(FoamFile { version 2.0; format ascii; class dictionary; object x; }
// a comment
application     sonicLiquidFoam;   /* block
comment */
deltaT          1e-3;
name            "quoted string";
PISO
{
    nCorrectors 3;
    inner { a -2.5; }
}
vector          (1 2 3);
dims            [0 1 -1 0 0 0 0];
)";
  const Dictionary d = Dictionary::parse(text, "controlDict");
  EXPECT_EQ(d.word("application"), "sonicLiquidFoam");
  EXPECT_DOUBLE_EQ(d.scalar("deltaT"), 1e-3);
  EXPECT_EQ(d.word("name"), "quoted string");
  EXPECT_EQ(d.subDict("PISO").integer("nCorrectors"), 3);
  EXPECT_DOUBLE_EQ(d.subDict("PISO").subDict("inner").scalar("a"), -2.5);
  EXPECT_EQ(d.require("vector").value.size(), 5u);
  EXPECT_EQ(d.require("dims").line, 13);
  EXPECT_EQ(d.subDict("FoamFile").word("format"), "ascii");
}

TEST(Dictionary, LastDefinitionWins) {
  const Dictionary d = Dictionary::parse("a 1; a 2;", "f");
  EXPECT_DOUBLE_EQ(d.scalar("a"), 2.0);
}

TEST(Dictionary, ErrorsNameFileLineAndEntry) {
  expectError<InputError>([] { Dictionary::parse("a 1;\nb 2\n", "sys/d"); },
                          "sys/d:2: entry 'b': expected ';' before end of file");
  expectError<InputError>([] { Dictionary::parse("a 1;\nsub\n{\n b 1;\n", "d"); },
                          "d:3: '{' opened here is never closed");
  expectError<InputError>([] { Dictionary::parse("a 1;\n}\n", "d"); }, "d:2: unmatched '}'");
  expectError<InputError>([] { Dictionary::parse("/* open\n\n", "d"); },
                          "d:1: unterminated /* comment");
  const Dictionary d = Dictionary::parse("x abc;\n\ny 1.5;\nz (1 2);", "f");
  expectError<InputError>([&] { d.scalar("x"); }, "f:1: entry 'x': expected a number, got 'abc'");
  expectError<InputError>([&] { d.integer("y"); },
                          "f:3: entry 'y': expected a whole number, got '1.5'");
  expectError<InputError>([&] { d.word("z"); },
                          "f:4: entry 'z': expected a single word, got '( 1 2 )'");
  expectError<InputError>([&] { d.scalar("missing"); }, "f:1: missing entry 'missing'");
  expectError<InputError>(
      [&] {
        d.rejectUnknown({"x", "z"});
      },
      "f:3: entry 'y': unknown entry; expected one of: x, z");
}

TEST(Dictionary, SetReplacesTheLastDefinitionAndSubDictToChangeCopiesFirst) {
  const Dictionary original = Dictionary::parse("a 1; a 2; sub { b 3; }", "d");
  Dictionary d = original;
  Dictionary::Entry e;
  e.key = "a";
  e.line = 7;
  e.value = Dictionary::parse("x 5;", "e").entries()[0].value;
  d.set(e);
  EXPECT_DOUBLE_EQ(d.scalar("a"), 5.0);
  EXPECT_EQ(d.require("a").line, 7);
  e.key = "c";
  d.set(e);
  EXPECT_DOUBLE_EQ(d.scalar("c"), 5.0);
  e.key = "b";
  d.subDictToChange("sub").set(e);
  EXPECT_DOUBLE_EQ(d.subDict("sub").scalar("b"), 5.0);
  // Copies share sub-dictionaries: the original must not see the change.
  EXPECT_DOUBLE_EQ(original.subDict("sub").scalar("b"), 3.0);
  EXPECT_DOUBLE_EQ(original.scalar("a"), 2.0);
  expectError<InputError>([&] { d.subDictToChange("a"); },
                          "d:7: entry 'a': expected a sub-dictionary");
}

}  // namespace
}  // namespace wctgv::foam

namespace wctgv::foam {
namespace {

// Half a million nested braces overflowed the stack (a segfault) before the depth limit.
TEST(Dictionary, DeepNestingIsAnErrorNotAStackOverflow) {
  std::string deep;
  for (int i = 0; i < 500000; ++i) deep += "a{";
  wctgv::testing::expectError<InputError>([&] { Dictionary::parse(deep, "deep"); },
                                          "deep:1: dictionaries nested more than 64 deep");
  std::string ok;
  for (int i = 0; i < Dictionary::kMaxDepth; ++i) ok += "a{";
  for (int i = 0; i < Dictionary::kMaxDepth; ++i) ok += "}";
  EXPECT_EQ(Dictionary::parse(ok, "ok").entries().size(), 1u);
}

}  // namespace
}  // namespace wctgv::foam
