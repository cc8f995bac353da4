// The bad-input matrix: every input the executable reads (system/wctgvDict, the fields 0/U and 0/p,
// the polyMesh files, a study spec, the flags of init, errors, sph, study, run-case and report),
// each in malformed variants, run through
// the real executable. Each row asserts the exit code of core/error.hpp, one line on stderr naming
// the file (and line or entry) or the flag, and that nothing was written or changed: the case's
// whole tree (names and bytes) is the same after the failed run, or for init no directory is left.
//
// Rows are data: a new input is new rows in table().
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "support/process.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using wctgv::testing::runProcess;
using wctgv::testing::TempDir;

// The content a mutation leaves, or nullopt to delete the file.
using Mutation = std::function<std::optional<std::string>(const std::string&)>;

struct Row {
  std::string name;
  std::string fixture;  // "ascii" or "binary": a copy of that 6 x 6 case is CASE; "" for none
  std::string file;     // relative to CASE, the file `mutate` rewrites ("" for none)
  Mutation mutate;
  std::vector<std::string> args;  // after the executable; "{CASE}" and "{DIR}" are substituted
  int exitCode;
  std::vector<std::string> needles;  // each must be in the message; "{CASE}" substituted
};

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every path under `dir` with its bytes (directories with an empty content).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> s;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string rel = fs::relative(e.path(), dir).string();
    s[rel] = e.is_regular_file() ? slurp(e.path()) : std::string("<dir>");
  }
  return s;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size())
    s.replace(at, from.size(), to);
  return s;
}

// --- mutations ------------------------------------------------------------------------------

Mutation truncateAt(double fraction) {
  return [fraction](const std::string& s) {
    return std::optional<std::string>(
        s.substr(0, static_cast<std::size_t>(fraction * static_cast<double>(s.size()))));
  };
}
// A dictionary cut at about `fraction` of its length, but always inside an entry: just before
// the first ';' outside a comment from there on, so the last entry has lost its end. A plain cut
// could fall in a comment after complete entries, leaving a shorter dictionary that is valid
// (its later entries at their defaults), and comment edits would move the row across that line.
Mutation truncateInEntry(double fraction) {
  return [fraction](const std::string& s) {
    std::size_t at = static_cast<std::size_t>(fraction * static_cast<double>(s.size()));
    if (at == 0) return std::optional<std::string>(std::string());
    for (std::size_t k = at; k < s.size(); ++k) {
      if (s[k] == ';') {
        const std::size_t lineStart = s.rfind('\n', k) == std::string::npos ? 0 : s.rfind('\n', k);
        if (s.substr(lineStart, k - lineStart).find("//") == std::string::npos)
          return std::optional<std::string>(s.substr(0, k));
      }
    }
    return std::optional<std::string>(s.substr(0, at));
  };
}
Mutation contents(std::string text) {
  return [text](const std::string&) { return std::optional<std::string>(text); };
}
Mutation removeFile() {
  return [](const std::string&) { return std::optional<std::string>(); };
}
Mutation replaceFirst(std::string from, std::string to) {
  return [from, to](const std::string& s) {
    const auto at = s.find(from);
    if (at == std::string::npos) return std::optional<std::string>("<mutation found nothing>");
    std::string r = s;
    r.replace(at, from.size(), to);
    return std::optional<std::string>(r);
  };
}
// The line of `key` (inside `sph { }` when inSph) replaced by `line`.
Mutation dictLine(std::string key, bool inSph, std::string line) {
  return [=](const std::string& s) {
    std::string out;
    bool sph = false, done = false, header = true;
    std::size_t begin = 0;
    while (begin < s.size()) {
      std::size_t end = s.find('\n', begin);
      end = end == std::string::npos ? s.size() : end + 1;
      std::string l = s.substr(begin, end - begin);
      if (l.rfind("sph", 0) == 0) sph = true;
      if (l.rfind("}", 0) == 0) header = false;
      const auto first = l.find_first_not_of(' ');
      if (!done && !header && sph == inSph && first != std::string::npos &&
          l.compare(first, key.size() + 1, key + " ") == 0) {
        l = line.empty() ? std::string() : line + "\n";
        done = true;
      }
      out += l;
      begin = end;
    }
    return std::optional<std::string>(done ? out : "<mutation found nothing>");
  };
}

// The FoamFile header's arch entry set to `arch` (binary files have one, ascii ones get one).
Mutation setArch(std::string arch) {
  return [arch](const std::string& s) {
    const std::regex existing("arch +\"[^\"]*\";");
    const std::string entry = "arch \"" + arch + "\";";
    if (std::regex_search(s, existing))
      return std::optional<std::string>(std::regex_replace(s, existing, entry));
    std::string r = s;
    r.replace(r.find("FoamFile\n{"), 10, "FoamFile\n{\n    " + entry);
    return std::optional<std::string>(r);
  };
}

// The 1-based line of `key` in the pristine wctgvDict (inside sph when inSph).
long lineOf(const std::string& text, const std::string& key, bool inSph) {
  long line = 1;
  bool sph = false, header = true;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string l = text.substr(begin, end - begin);
    if (l.rfind("sph", 0) == 0) sph = true;
    if (l.rfind("}", 0) == 0) header = false;
    const auto first = l.find_first_not_of(' ');
    if (!header && sph == inSph && first != std::string::npos &&
        l.compare(first, key.size() + 1, key + " ") == 0)
      return line;
    ++line;
    begin = end + 1;
  }
  return -1;
}

// --- the table ------------------------------------------------------------------------------

constexpr int kUsage = 2, kInput = 3, kIo = 4;

std::vector<Row> table(const std::string& dictText) {
  std::vector<Row> rows;
  const std::string D = "system/wctgvDict";

  // system/wctgvDict: read by errors and by sph, the same malformed variants for both.
  struct DictVariant {
    std::string name;
    Mutation mutate;
    int code;
    std::vector<std::string> needles;
  };
  std::vector<DictVariant> dict;
  struct Key {
    std::string key;
    bool inSph;
    bool number;
    bool negativeValid;
  };
  const std::vector<Key> keys{
      {"length", false, true, false},        {"velocity", false, true, false},
      {"density", false, true, false},       {"pRef", false, true, true},
      {"mach", false, true, false},          {"reynolds", false, true, false},
      {"cells", false, true, false},         {"endTime", false, true, false},
      {"writeInterval", false, true, false}, {"courant", false, true, false},
      {"viscousForm", false, false, false},  {"initialState", false, false, false},
      {"cellValue", false, false, false},    {"solver", false, false, false},
      {"format", false, false, false},       {"delta", true, true, false},
      {"diffusion", true, false, false},     {"continuity", true, false, false},
      {"hOverDx", true, true, false},        {"courant", true, true, false},
      {"filter", true, true, false},         {"densityBand", true, true, false},
      {"disorder", true, true, false},       {"motion", true, false, false},
  };
  for (const Key& k : keys) {
    const std::string at =
        D + ":" + std::to_string(lineOf(dictText, k.key, k.inSph)) + ": entry '" + k.key + "'";
    const std::string tag = (k.inSph ? "sph." : "") + k.key;
    auto set = [&](const std::string& value) {
      return dictLine(k.key, k.inSph, k.key + " " + value + ";");
    };
    if (k.number) {
      dict.push_back({tag + " nan", set("nan"), kInput, {at}});
      dict.push_back({tag + " word", set("abc"), kInput, {at, "expected a number, got 'abc'"}});
      dict.push_back({tag + " overflow", set("1e999"), kInput, {at, "'1e999'"}});
      dict.push_back({tag + " two values", set("1 2"), kInput, {at, "'1 2'"}});
      dict.push_back({tag + " sub-dictionary",
                      dictLine(k.key, k.inSph, k.key + " { a 1; }"),
                      kInput,
                      {at, "{...}"}});
      if (!k.negativeValid) dict.push_back({tag + " negative", set("-1"), kInput, {at}});
      // Zero is valid for these: gauge pressure, no density diffusion, plain shifting.
      if (k.key != "pRef" && k.key != "delta" && k.key != "filter" && k.key != "disorder")
        dict.push_back({tag + " zero", set("0"), kInput, {at}});
    } else {
      dict.push_back({tag + " bad word", set("bogus"), kInput, {at, "'bogus'"}});
      dict.push_back({tag + " number", set("1"), kInput, {at}});
      dict.push_back({tag + " string list", set("(a b)"), kInput, {at}});
    }
    // An sph key left out takes its motion's preset: not an error.
    if (!k.inSph)
      dict.push_back({tag + " missing",
                      dictLine(k.key, k.inSph, ""),
                      kInput,
                      {D + ":", "missing entry '" + k.key + "'"}});
  }
  dict.push_back({"sph.shiftR under motion eulerian",
                  dictLine("delta", true, "delta 0.1;\n    shiftR 0.3;"),
                  kInput,
                  {D + ":" + std::to_string(lineOf(dictText, "delta", true) + 1) +
                       ": entry 'shiftR': sph.shiftR means nothing for motion eulerian"}});
  for (const std::string& w : {std::string("cells 6.5"), std::string("cells 1e9")})
    dict.push_back(
        {w,
         dictLine("cells", false, w + ";"),
         kInput,
         {D + ":" + std::to_string(lineOf(dictText, "cells", false)) + ": entry 'cells'"}});
  dict.push_back({"writeInterval > endTime",
                  dictLine("writeInterval", false, "writeInterval 2;"),
                  kInput,
                  {"entry 'writeInterval'"}});
  dict.push_back({"unknown key",
                  dictLine("mach", false, "machh 0.1;"),
                  kInput,
                  {D + ":" + std::to_string(lineOf(dictText, "mach", false)) + ": entry 'machh'",
                   "unknown entry"}});
  dict.push_back({"unknown sph key",
                  dictLine("delta", true, "deltaa 0.1;"),
                  kInput,
                  {"entry 'deltaa'", "unknown entry"}});
  dict.push_back(
      {"sph not a dictionary", replaceFirst("sph\n{", "sph 1;\nsphx\n{"), kInput, {D + ":"}});
  for (double f : {0.0, 0.3, 0.6, 0.9, 0.99})
    dict.push_back({"truncated at " + std::to_string(f), truncateInEntry(f), kInput, {D}});
  dict.push_back({"missing file", removeFile(), kIo, {D}});
  std::string deep;
  for (int i = 0; i < 500000; ++i) deep += "a{";
  dict.push_back({"nested 500000 deep",
                  contents(deep),
                  kInput,
                  {D + ":1: dictionaries nested more than 64 deep"}});
  dict.push_back({"missing ';'", dictLine("mach", false, "mach 0.1"), kInput, {D + ":"}});
  dict.push_back({"stray '}'", replaceFirst("length ", "} length "), kInput, {D + ":", "'}'"}});
  dict.push_back({"unterminated string",
                  dictLine("solver", false, "solver \"sonic;"),
                  kInput,
                  {D + ":", "unterminated string"}});
  dict.push_back({"unterminated comment",
                  replaceFirst("length ", "/* length "),
                  kInput,
                  {D + ":", "unterminated /* comment"}});
  dict.push_back({"binary garbage", contents(std::string("\x00\xff\x01{{(;\x7f", 8)), kInput, {D}});
  dict.push_back({"a directory",
                  [](const std::string&) { return std::optional<std::string>("<dir>"); },
                  kIo,
                  {D}});
  for (const auto& v : dict) {
    // A case without wctgvDict takes its scene from its files: this one has not been run.
    if (v.name == "missing file")
      rows.push_back({"errors: wctgvDict missing file",
                      "ascii",
                      D,
                      v.mutate,
                      {"errors", "{CASE}"},
                      kInput,
                      {"{CASE}: no time after 0 is written: run the solver first"}});
    else
      rows.push_back({"errors: wctgvDict " + v.name,
                      "ascii",
                      D,
                      v.mutate,
                      {"errors", "{CASE}"},
                      v.code,
                      v.needles});
    rows.push_back(
        {"sph: wctgvDict " + v.name, "ascii", D, v.mutate, {"sph", "{CASE}"}, v.code, v.needles});
  }

  // 0/U and 0/p, ascii and binary, through errors.
  for (const std::string fmt : {"ascii", "binary"}) {
    for (const std::string f : {"0/U", "0/p"}) {
      auto row = [&](const std::string& name, Mutation m, int code, std::vector<std::string> n) {
        n.insert(n.begin(), f);
        rows.push_back({"errors: " + fmt + " " + f + " " + name,
                        fmt,
                        f,
                        std::move(m),
                        {"errors", "{CASE}"},
                        code,
                        n});
      };
      for (double frac : {0.0, 0.2, 0.5, 0.8, 0.97, 0.995})
        row("truncated at " + std::to_string(frac), truncateAt(frac), kInput, {});
      row("missing", removeFile(), kIo, {});
      row("format bogus", replaceFirst("format      " + fmt, "format      bogus"), kInput,
          {"entry 'format'"});
      row("arch big-endian", setArch("MSB;label=32;scalar=64"), kInput, {"entry 'arch'", "LSB"});
      row("arch label=16", setArch("LSB;label=16;scalar=64"), kInput, {"entry 'arch'"});
      row("wrong class",
          replaceFirst(f == "0/U" ? "volVectorField" : "volScalarField",
                       f == "0/U" ? "volScalarField" : "volVectorField"),
          kInput, {});
      row("class surfaceScalarField",
          replaceFirst(f == "0/U" ? "volVectorField" : "volScalarField", "surfaceScalarField"),
          kInput, {"surfaceScalarField"});
      row("no internalField", replaceFirst("internalField", "internalFieldX"), kInput,
          {"internalField"});
      row("internalField bogus", replaceFirst("nonuniform", "sometimes"), kInput,
          {"internalField", "'sometimes'"});
      row("list type", replaceFirst(f == "0/U" ? "List<vector>" : "List<scalar>", "List<tensor>"),
          kInput, {"List<tensor>"});
      row("list one short", replaceFirst("\n36\n", "\n35\n"), kInput, {});
      row("list one long", replaceFirst("\n36\n", "\n37\n"), kInput, {});
      row("list size huge", replaceFirst("\n36\n", "\n2000000000\n"), kInput, {});
      row("list size negative", replaceFirst("\n36\n", "\n-36\n"), kInput, {});
      row("binary flag on the other format",
          replaceFirst("format      " + fmt,
                       std::string("format      ") + (fmt == "ascii" ? "binary" : "ascii")),
          kInput, {});
      row("empty header", contents("FoamFile {}\n"), kInput, {"missing entry 'format'"});
      if (fmt == "ascii") {
        const std::string first =
            f == "0/U" ? "(0.3947024980575505 " : "\n(\n0.20699943692579792\n";
        // The case check compares 0/ with the scene before anything is measured.
        row("nan value", replaceFirst(first, f == "0/U" ? "(nan " : "\n(\nnan\n"), kInput,
            {"internalField cell 0", ": nan, but the initial state of the scene"});
        row("value off by 4e-10",
            replaceFirst(first, f == "0/U" ? "(0.3947024984575505 " : "\n(\n0.20699943712579792\n"),
            kInput,
            {"internalField cell 0", "but the initial state of the scene",
             "(wc, cellValue average)"});
        row("word value", replaceFirst(first, f == "0/U" ? "(abc " : "\n(\nabc\n"), kInput,
            {"expected a number"});
        if (f == "0/U")
          row("vector of 2",
              replaceFirst("(0.3947024980575505 -0.3942524980575505 0)",
                           "(0.3947024980575505 -0.3942524980575505)"),
              kInput, {"')'"});
      }
    }
  }

  // constant/polyMesh, ascii and binary, through errors.
  for (const std::string fmt : {"ascii", "binary"}) {
    for (const std::string name : {"points", "faces", "owner", "neighbour", "boundary"}) {
      const std::string f = "constant/polyMesh/" + name;
      auto row = [&](const std::string& what, Mutation m, int code, std::vector<std::string> n) {
        n.insert(n.begin(), f);
        rows.push_back({"errors: " + fmt + " " + f + " " + what,
                        fmt,
                        f,
                        std::move(m),
                        {"errors", "{CASE}"},
                        code,
                        n});
      };
      for (double frac : {0.0, 0.3, 0.6, 0.9, 0.99})
        row("truncated at " + std::to_string(frac), truncateAt(frac), kInput, {});
      if (name == "owner")  // owner is how a case reader finds the mesh at all
        rows.push_back({"errors: " + fmt + " " + f + " missing",
                        fmt,
                        f,
                        removeFile(),
                        {"errors", "{CASE}"},
                        kIo,
                        {"constant/polyMesh: no mesh"}});
      else
        row("missing", removeFile(), kIo, {});
      row("not FoamFile", contents("hello\n"), kInput, {"expected a FoamFile header"});
      // OpenFOAM writes boundary in ascii whatever the format.
      row("format bogus",
          replaceFirst("format      " + (name == "boundary" ? std::string("ascii") : fmt),
                       "format      bogus"),
          kInput, {"entry 'format'"});
      if (name != "boundary" && !(name == "faces" && fmt == "binary")) {
        const std::string count = name == "points"  ? "\n98\n"
                                  : name == "faces" ? "\n156\n"
                                  : name == "owner" ? "\n156\n"
                                                    : "\n60\n";
        const std::string n = count.substr(1, count.size() - 2);
        row("size one short", replaceFirst(count, "\n" + std::to_string(std::stol(n) - 1) + "\n"),
            kInput, {});
        row("size one long", replaceFirst(count, "\n" + std::to_string(std::stol(n) + 1) + "\n"),
            kInput, {});
        row("size huge", replaceFirst(count, "\n2147483647\n"), kInput, {});
        row("size word", replaceFirst(count, "\nmany\n"), kInput, {"'many'"});
      }
    }
    if (fmt == "ascii") {
      auto row = [&](const std::string& name, const std::string& what, Mutation m,
                     std::vector<std::string> n) {
        const std::string f = "constant/polyMesh/" + name;
        n.insert(n.begin(), f);
        rows.push_back({"errors: ascii " + f + " " + what,
                        "ascii",
                        f,
                        std::move(m),
                        {"errors", "{CASE}"},
                        kInput,
                        n});
      };
      row("points", "nan coordinate", replaceFirst("\n(0 0 0)", "\n(nan 0 0)"), {});
      row("points", "word coordinate", replaceFirst("\n(0 0 0)", "\n(x 0 0)"),
          {"expected a number"});
      row("points", "not 2D", replaceFirst("\n(0 0 0)", "\n(0 0 0.05)"), {"not 2D"});
      row("faces", "point label out of range", replaceFirst("4(1 8 57 50)", "4(1 8 57 5000)"),
          {"5000"});
      row("faces", "negative label", replaceFirst("4(1 8 57 50)", "4(1 8 57 -1)"), {});
      row("faces", "two-vertex face", replaceFirst("4(1 8 57 50)", "2(1 8)"), {"vertices"});
      row("owner", "cell label out of range", replaceFirst("\n(\n0\n", "\n(\n5000\n"), {});
      row("owner", "negative label", replaceFirst("\n(\n0\n", "\n(\n-1\n"), {"out of range"});
      row("owner", "fractional label", replaceFirst("\n(\n0\n", "\n(\n0.5\n"), {"whole number"});
      row("neighbour", "cell label out of range", replaceFirst("\n(\n1\n", "\n(\n999\n"), {});
      row("boundary", "patch type wall",
          replaceFirst("type            cyclic;", "type            wall;"), {"wall"});
      row("boundary", "nFaces wrong", replaceFirst("nFaces          6;", "nFaces          7;"), {});
      row("boundary", "startFace missing", replaceFirst("startFace       60;", ""),
          {"missing entry 'startFace'"});
      row("boundary", "startFace negative", replaceFirst("startFace       60;", "startFace -60;"),
          {"entry 'startFace'"});
      row("boundary", "neighbourPatch bogus",
          replaceFirst("neighbourPatch  right;", "neighbourPatch  nowhere;"), {"nowhere"});
      row("boundary", "patch count short", replaceFirst("\n5\n(", "\n4\n("), {});
      row("boundary", "no empty patch",
          replaceFirst("type            empty;", "type            cyclic;"), {});
    }
  }

  // Flags of `wctgv init`: CASE is {DIR}/new, which must not appear (nor any hidden staging).
  auto init = [&](const std::string& name, std::vector<std::string> flags, int code,
                  std::vector<std::string> n) {
    std::vector<std::string> args{"init", "{DIR}/new"};
    args.insert(args.end(), flags.begin(), flags.end());
    rows.push_back({"init: " + name, "", "", nullptr, args, code, n});
  };
  for (const std::string flag : {"--cells", "--mach", "--length", "--velocity", "--density",
                                 "--p-ref", "--end-time", "--write-interval", "--courant"})
    init(flag + " word", {flag, "abc"}, kUsage, {flag});
  init("--cells 3", {"--cells", "3"}, kUsage, {"cells: expected N in [4, 65536], got 3"});
  init("--cells 70000", {"--cells", "70000"}, kUsage, {"got 70000"});
  init("--cells -5", {"--cells", "-5"}, kUsage, {"got -5"});
  init("--cells 1.5", {"--cells", "1.5"}, kUsage, {"--cells"});
  init("--cells 1e99", {"--cells", "99999999999999999999"}, kUsage, {"--cells"});
  for (const std::string v : {"0", "1", "-0.1", "nan", "inf"})
    init("--mach " + v, {"--mach", v}, kUsage, {"mach: expected a value in (0, 1)"});
  for (const std::string v : {"0", "-5", "abc", "nan", ""})
    init("--reynolds '" + v + "'", {"--reynolds", v}, kUsage, {"--reynolds: expected"});
  for (const std::string flag : {"--length", "--velocity", "--density"})
    for (const std::string v : {"0", "-1", "nan", "inf"})
      init(flag + " " + v, {flag, v}, kUsage, {flag.substr(2) + ": expected a finite value > 0"});
  for (const std::string v : {"nan", "inf"})
    init("--p-ref " + v, {"--p-ref", v}, kUsage, {"p-ref: expected a finite value"});
  for (const std::string v : {"0", "-1", "nan", "inf"})
    init("--end-time " + v, {"--end-time", v}, kUsage, {"end-time: expected"});
  for (const std::string v : {"0", "2", "nan", "-0.1"})
    init("--write-interval " + v, {"--write-interval", v}, kUsage, {"write-interval: expected"});
  for (const std::string v : {"0", "11", "nan", "-1"})
    init("--courant " + v, {"--courant", v}, kUsage, {"courant: expected"});
  init("--init foo", {"--init", "foo"}, kUsage, {"--init", "'foo'"});
  init("--solver foo", {"--solver", "foo"}, kUsage, {"--solver", "'foo'"});
  init("--cell-value foo", {"--cell-value", "foo"}, kUsage, {"--cell-value", "'foo'"});
  init("--format foo", {"--format", "foo"}, kUsage, {"--format", "'foo'"});
  init("unknown flag", {"--bogus"}, kUsage, {"--bogus"});
  init("misspelt flag", {"--reynols", "50"}, kUsage,
       {"init: unknown flag '--reynols'; did you mean '--reynolds'?"});
  init("more than 1e6 steps", {"--reynolds", "0.001"}, kUsage,
       {"the case would take 16384000 time steps", "more than 1e6", "--allow-long"});
  init("flag without value", {"--cells"}, kUsage, {"--cells"});
  init("two cases", {"{DIR}/other"}, kUsage, {"other"});
  rows.push_back({"init: no CASE", "", "", nullptr, {"init"}, kUsage, {"CASE"}});
  rows.push_back({"init: CASE is a file",
                  "ascii",
                  "",
                  nullptr,
                  {"init", "{CASE}/system/wctgvDict"},
                  kIo,
                  {"wctgvDict", "not a directory"}});
  rows.push_back({"init: CASE exists, no --force",
                  "ascii",
                  "",
                  nullptr,
                  {"init", "{CASE}"},
                  kIo,
                  {"{CASE}", "--force"}});
  rows.push_back({"init: CASE under a file",
                  "ascii",
                  "",
                  nullptr,
                  {"init", "{CASE}/system/wctgvDict/new"},
                  kIo,
                  {"wctgvDict"}});

  // Flags of `wctgv errors`.
  auto errors = [&](const std::string& name, std::vector<std::string> flags, int code,
                    std::vector<std::string> n) {
    std::vector<std::string> args{"errors", "{CASE}"};
    args.insert(args.end(), flags.begin(), flags.end());
    rows.push_back({"errors: " + name, "ascii", "", nullptr, args, code, n});
  };
  errors("--time word", {"--time", "soon"}, kUsage, {"--time", "'soon'"});
  errors("--time absent", {"--time", "0.5"}, kUsage, {"--time", "0.5"});
  errors("--time reversed range", {"--time", "0.5:0.1"}, kUsage, {"--time"});
  errors("--time nan", {"--time", "nan"}, kUsage, {"--time"});
  errors("--time empty list", {"--time", ","}, kUsage, {"--time"});
  // Two cases (the same one twice), so that the flag's own syntax is what is wrong.
  errors("--require-order no '='", {"{CASE}", "--require-order", "U_L2"}, kUsage,
         {"--require-order: expected NORM=MIN", "'U_L2'"});
  errors("--require-order unknown norm", {"{CASE}", "--require-order", "X_L2=1"}, kUsage,
         {"'X_L2=1'"});
  errors("--require-order word", {"{CASE}", "--require-order", "U_L2=abc"}, kUsage, {"'U_L2=abc'"});
  errors("--require-order nan", {"{CASE}", "--require-order", "U_L2=nan"}, kUsage, {"'U_L2=nan'"});
  errors("--require-order one case", {"--require-order", "U_L2=1.8"}, kUsage,
         {"--require-order is for two or more OpenFOAM cases (their orders), not one OpenFOAM "
          "case"});
  errors("scene flag with wctgvDict", {"--mach", "0.1"}, kUsage, {"wctgvDict", "--mach"});
  errors("unknown flag", {"--bogus"}, kUsage, {"--bogus"});
  errors("--against word", {"--against", "exact"}, kUsage,
         {"--against: expected analytic or spectral, got 'exact'"});
  errors("second case missing", {"{DIR}/nowhere"}, kIo, {"nowhere: no such case directory"});
  rows.push_back({"errors: missing case",
                  "",
                  "",
                  nullptr,
                  {"errors", "{DIR}/nowhere"},
                  kIo,
                  {"nowhere: no such case directory"}});
  rows.push_back({"errors: no CASE", "", "", nullptr, {"errors"}, kUsage, {"CASE"}});
  rows.push_back({"errors: CASE is a file",
                  "ascii",
                  "",
                  nullptr,
                  {"errors", "{CASE}/system/wctgvDict"},
                  kIo,
                  {"wctgvDict"}});
  rows.push_back({"errors: no wctgvDict, --mach without --reynolds",
                  "ascii",
                  "system/wctgvDict",
                  removeFile(),
                  {"errors", "{CASE}", "--mach", "0.1"},
                  kUsage,
                  {"{CASE}: no system/wctgvDict; scene flags need --mach and --reynolds"}});
  // Without wctgvDict or flags: the scene from the case files, when they are a WC-TGV's.
  rows.push_back({"errors: no wctgvDict, 0/U of no scene",
                  "nodict",
                  "0/U",
                  replaceFirst("(0.3947024980575505 ", "(0.3947024984575505 "),
                  {"errors", "{CASE}"},
                  kInput,
                  {"{CASE}/0/U: the initial fields are not those of a WC-TGV scene with the mesh "
                   "and constant/ of this case"}});
  rows.push_back({"errors: no wctgvDict, application icoFoam",
                  "nodict",
                  "system/controlDict",
                  replaceFirst("application     sonicLiquidFoam;", "application     icoFoam;"),
                  {"errors", "{CASE}"},
                  kInput,
                  {"{CASE}/system/controlDict: entry 'application': expected sonicLiquidFoam or "
                   "rhoPimpleFoam, got 'icoFoam'"}});
  rows.push_back({"sph: no wctgvDict",
                  "nodict",
                  "",
                  nullptr,
                  {"sph", "{CASE}"},
                  kIo,
                  {"{CASE}/system/wctgvDict: cannot open"}});
  rows.push_back({"errors: no wctgvDict, --mach nan",
                  "ascii",
                  "system/wctgvDict",
                  removeFile(),
                  {"errors", "{CASE}", "--mach", "nan", "--reynolds", "100"},
                  kUsage,
                  {"--mach"}});
  rows.push_back({"errors: no wctgvDict, --viscous Q",
                  "ascii",
                  "system/wctgvDict",
                  removeFile(),
                  {"errors", "{CASE}", "--mach", "0.1", "--reynolds", "100", "--viscous", "Q"},
                  kUsage,
                  {"--viscous", "'Q'"}});
  rows.push_back({"errors: no time directory",
                  "ascii",
                  "0/U",
                  [](const std::string&) { return std::optional<std::string>("<no 0>"); },
                  {"errors", "{CASE}"},
                  kIo,
                  {"{CASE}/0: no initial fields"}});

  // The case check: a case that contradicts its scene is measured by neither solver.
  for (const std::string cmd : {"errors", "sph"}) {
    rows.push_back({cmd + ": wctgvDict cells contradict the mesh",
                    "ascii",
                    D,
                    dictLine("cells", false, "cells 8;"),
                    {cmd, "{CASE}"},
                    kInput,
                    {"{CASE}/constant/polyMesh: 36 cells (6x6), but the scene ({CASE}/" + D +
                     ") has cells 8 (64 cells)"}});
    rows.push_back(
        {cmd + ": mu contradicts reynolds",
         "ascii",
         "constant/transportProperties",
         replaceFirst("mu              0.01;", "mu              0.05;"),
         {cmd, "{CASE}"},
         kInput,
         {"{CASE}/constant/transportProperties:19: entry 'mu': 0.05, but the scene ({CASE}/" + D +
          ") gives 0.01"}});
    rows.push_back({cmd + ": psi contradicts mach",
                    "ascii",
                    "constant/thermodynamicProperties",
                    replaceFirst("psi             0.01;", "psi             0.02;"),
                    {cmd, "{CASE}"},
                    kInput,
                    {"{CASE}/constant/thermodynamicProperties:", "entry 'psi': 0.02, but the scene",
                     "gives 0.01"}});
    rows.push_back({cmd + ": thermodynamicProperties missing",
                    "ascii",
                    "constant/thermodynamicProperties",
                    removeFile(),
                    {cmd, "{CASE}"},
                    kIo,
                    {"{CASE}/constant/thermodynamicProperties"}});
  }
  // --shifting rewrites wctgvDict: not before the case has passed.
  rows.push_back({"sph --shifting: mu contradicts reynolds",
                  "ascii",
                  "constant/transportProperties",
                  replaceFirst("mu              0.01;", "mu              0.05;"),
                  {"sph", "{CASE}", "--shifting", "off"},
                  kInput,
                  {"entry 'mu': 0.05, but the scene"}});
  rows.push_back({"run-case: wctgvDict cells contradict the mesh",
                  "ascii",
                  D,
                  dictLine("cells", false, "cells 8;"),
                  {"run-case", "{CASE}", "--solver", "openfoam"},
                  kInput,
                  {"{CASE}/constant/polyMesh: 36 cells (6x6), but the scene"}});
  rows.push_back({"errors: the solver has not run",
                  "ascii",
                  "",
                  nullptr,
                  {"errors", "{CASE}"},
                  kInput,
                  {"{CASE}: no time after 0 is written: run the solver first (wctgv run-case "
                   "{CASE} --solver openfoam)"}});
  rows.push_back({"errors: convergence of two scenes",
                  "pair",
                  "",
                  nullptr,
                  {"errors", "{CASE}/a", "{CASE}/b"},
                  kUsage,
                  {"convergence needs one scene on several meshes: {CASE}/b differs from {CASE}/a "
                   "in reynolds (100 vs 50); only cells may differ (--allow-mixed"}});
  rows.push_back(
      {"no subcommand",
       "",
       "",
       nullptr,
       {},
       kUsage,
       {"a subcommand is required: one of solution, ", ", errors, sph, study, run-case, "}});
  rows.push_back({"unknown flag before the subcommand",
                  "",
                  "",
                  nullptr,
                  {"--bogus", "errors"},
                  kUsage,
                  {"unknown flag '--bogus' before the subcommand"}});
  rows.push_back({"errors: misspelt subcommand",
                  "ascii",
                  "",
                  nullptr,
                  {"erors", "{CASE}"},
                  kUsage,
                  {"unknown subcommand 'erors'; did you mean 'errors'?"}});
  rows.push_back({"errors: misspelt flag",
                  "ascii",
                  "",
                  nullptr,
                  {"errors", "{CASE}", "--tme", "0"},
                  kUsage,
                  {"errors: unknown flag '--tme'; did you mean '--time'?"}});

  // Flags of `wctgv sph`.
  auto sph = [&](const std::string& name, std::vector<std::string> flags, int code,
                 std::vector<std::string> n) {
    std::vector<std::string> args{"sph", "{CASE}"};
    args.insert(args.end(), flags.begin(), flags.end());
    rows.push_back({"sph: " + name, "ascii", "", nullptr, args, code, n});
  };
  sph("--against word", {"--against", "exact"}, kUsage,
      {"--against: expected analytic or spectral, got 'exact'"});
  sph("--threads -1", {"--threads", "-1"}, kUsage, {"--threads", "-1"});
  sph("--threads 5000", {"--threads", "5000"}, kUsage, {"--threads", "5000"});
  sph("--threads word", {"--threads", "x"}, kUsage,
      {"--threads", "Value x not in range 0 to 4096"});
  sph("unknown flag", {"--bogus"}, kUsage, {"--bogus"});
  rows.push_back({"sph: missing case",
                  "",
                  "",
                  nullptr,
                  {"sph", "{DIR}/nowhere"},
                  kIo,
                  {"nowhere/system/wctgvDict"}});
  rows.push_back({"sph: no CASE", "", "", nullptr, {"sph"}, kUsage, {"CASE"}});

  // A study spec (the "spec" fixture's study.dict, valid as written): `wctgv study` fails at
  // the spec's line before it makes anything, so DIR/out never appears.
  const std::string S = "study.dict";
  auto spec = [&](const std::string& name, Mutation m, int code, std::vector<std::string> n) {
    rows.push_back({"study spec: " + name,
                    "spec",
                    S,
                    std::move(m),
                    {"study", "{CASE}/" + S, "{DIR}/out"},
                    code,
                    std::move(n)});
  };
  const std::string at = "{CASE}/" + S + ":";
  spec("unknown entry", replaceFirst("name    m;", "nmae m;"), kInput,
       {at + "1: entry 'nmae': unknown entry; expected one of: FoamFile, name"});
  spec("scene typo", replaceFirst("mach 0.1;", "mahc 0.1;"), kInput,
       {at + "2: entry 'mahc': unknown entry"});
  spec("scene value out of range", replaceFirst("mach 0.1;", "mach 2;"), kInput,
       {at + "2: entry 'mach': mach: expected a value in (0, 1), got 2"});
  spec("scene sph typo", replaceFirst("mach 0.1;", "mach 0.1; sph { shiftng true; }"), kInput,
       {at + "2: entry 'shiftng': unknown entry"});
  spec("scene not a dictionary", replaceFirst("scene   {", "scene 1; junk {"), kInput, {at});
  spec("vary unknown key", replaceFirst("cells (8 16)", "cels (8 16)"), kInput,
       {at + "3: entry 'cels': unknown scene key"});
  spec("vary unknown sph key", replaceFirst("cells (8 16)", "sph.shiftng (true false)"), kInput,
       {at + "3: entry 'sph.shiftng': unknown scene key"});
  spec("vary not a list", replaceFirst("cells (8 16)", "cells 8"), kInput,
       {at + "3: entry 'cells': expected a list ( ... )"});
  spec("vary empty list", replaceFirst("cells (8 16)", "cells ()"), kInput,
       {at + "3: entry 'cells': expected at least one value in ( )"});
  spec("vary nested list", replaceFirst("cells (8 16)", "cells ((8) 16)"), kInput,
       {at + "3: entry 'cells': expected single values in ( ), got '('"});
  spec("vary value out of range", replaceFirst("cells (8 16)", "cells (8 2)"), kInput,
       {at + "3: entry 'cells': cells: expected N in [4, 65536], got 2"});
  spec("vary word for a number", replaceFirst("cells (8 16)", "cells (8 many)"), kInput,
       {at + "3: entry 'cells': expected a number, got 'many'"});
  spec("solvers unknown", replaceFirst("(openfoam sph)", "(openfoam lbm)"), kInput,
       {at + "4: entry 'solvers': expected openfoam, sph, spectral and/or external, got 'lbm'"});
  spec("solvers not a list", replaceFirst("(openfoam sph)", "openfoam"), kInput,
       {at + "4: entry 'solvers': expected a list ( ... )"});
  spec("figures unknown", replaceFirst("figures (ke)", "figures (pie)"), kInput,
       {at + "5: entry 'figures': unknown figure 'pie'"});
  spec("settings processes 0",
       replaceFirst("figures (ke);", "figures (ke);\nsettings { processes 0; }"), kInput,
       {at + "6: entry 'processes': expected a positive whole number, got '0'"});
  spec("settings unknown", replaceFirst("figures (ke);", "figures (ke);\nsettings { procs 2; }"),
       kInput, {at + "6: entry 'procs': unknown entry; expected one of: processes, threads"});
  auto expect = [&](const std::string& name, const std::string& block, std::string n) {
    spec("expect " + name, replaceFirst("figures (ke);", "figures (ke);\nexpect { " + block + " }"),
         kInput, {at + "6: " + n});
  };
  expect("unknown measure", "a { measure noise; max 1; }",
         "entry 'measure': unknown measure 'noise'; expected one of: noiseRatio, order, ");
  expect("unknown norm", "a { measure order; norm U_L7; min 1; }",
         "entry 'norm': unknown norm 'U_L7' for measure order; expected one of: U_L2, ");
  expect("unknown key", "a { measure keChange; mahc 0.1; maxAbs 1; }",
         "entry 'mahc': unknown key; expected measure, norm, min, max, maxAbs, solver or a scene "
         "key (");
  expect("unknown bound", "a { measure keChange; atMost 1; }", "entry 'atMost': unknown key");
  expect("no bound", "a { measure keChange; }",
         "entry 'a': expected a bound: min, max and/or maxAbs");
  expect("selector value", "a { measure keChange; cells 2; maxAbs 1; }",
         "entry 'cells': cells: expected N in [4, 65536], got 2");
  spec("unbalanced brace", replaceFirst("scene   {", "scene   {{"), kInput, {at});
  spec("truncated", truncateAt(0.3), kInput, {at});
  spec("binary bytes", contents(std::string("\x01\x02{\xff", 4)), kInput, {at});
  spec("missing", removeFile(), kUsage, {"study.dict: no such spec file or built-in study"});

  // Flags of `wctgv study`, `wctgv run-case` and `wctgv report`.
  auto study = [&](const std::string& name, std::vector<std::string> args, int code,
                   std::vector<std::string> n) {
    args.insert(args.begin(), "study");
    rows.push_back({"study: " + name, "spec", "", nullptr, args, code, std::move(n)});
  };
  const std::string specPath = "{CASE}/" + S;
  study("--cores -1", {specPath, "{DIR}/out", "--cores", "-1"}, kUsage, {"--cores"});
  study("--sph-threads 0", {specPath, "{DIR}/out", "--sph-threads", "0"}, kUsage,
        {"--sph-threads"});
  study("unknown flag", {specPath, "{DIR}/out", "--bogus"}, kUsage, {"--bogus"});
  study("no DIR", {specPath}, kUsage, {"study: expected SPEC and DIR"});
  study("unknown built-in", {"nosuchstudy", "{DIR}/out"}, kUsage,
        {"nosuchstudy: no such spec file or built-in study; built-in: convergence, default"});
  study("--print unknown", {"--print", "nosuchstudy"}, kUsage,
        {"--print: no built-in study 'nosuchstudy'"});
  // The user's directory that is not a study is not touched without --force.
  rows.push_back({"study: DIR is not a study",
                  "ascii",
                  "",
                  nullptr,
                  {"study", "default", "{CASE}"},
                  kUsage,
                  {"{CASE}: exists and is not a study (no study.dict); --force replaces it"}});
  rows.push_back({"run-case: --solver lbm",
                  "ascii",
                  "",
                  nullptr,
                  {"run-case", "{CASE}", "--solver", "lbm"},
                  kUsage,
                  {"--solver: expected openfoam, sph, spectral or external, got 'lbm'"}});
  rows.push_back({"run-case: --against word",
                  "ascii",
                  "",
                  nullptr,
                  {"run-case", "{CASE}", "--solver", "spectral", "--against", "exact"},
                  kUsage,
                  {"--against: expected analytic or spectral, got 'exact'"}});
  rows.push_back({"reference: --modes 8",
                  "",
                  "",
                  nullptr,
                  {"reference", "--modes", "8"},
                  kUsage,
                  {"--modes: expected 12 to 2048 grid points per direction, got 8"}});
  rows.push_back({"reference: --mach 0.6",
                  "",
                  "",
                  nullptr,
                  {"reference", "--mach", "0.6"},
                  kUsage,
                  {"--mach: the reference solves Mach up to 0.5, got 0.6"}});
  rows.push_back({"run-case: no --solver",
                  "ascii",
                  "",
                  nullptr,
                  {"run-case", "{CASE}"},
                  kUsage,
                  {"--solver"}});
  rows.push_back({"run-case: --processes 0",
                  "ascii",
                  "",
                  nullptr,
                  {"run-case", "{CASE}", "--solver", "openfoam", "--processes", "0"},
                  kUsage,
                  {"--processes"}});
  rows.push_back({"run-case: another solver's setting",
                  "ascii",
                  "",
                  nullptr,
                  {"run-case", "{CASE}", "--solver", "openfoam", "--engine", "reference"},
                  kUsage,
                  {"--engine: not a setting of --solver openfoam"}});
  rows.push_back({"run-case: --engine fast",
                  "ascii",
                  "",
                  nullptr,
                  {"run-case", "{CASE}", "--solver", "sph", "--engine", "fast"},
                  kUsage,
                  {"--engine", "fast"}});
  rows.push_back({"run-case: missing case",
                  "",
                  "",
                  nullptr,
                  {"run-case", "{DIR}/nowhere", "--solver", "sph"},
                  kIo,
                  {"nowhere/system/wctgvDict"}});
  rows.push_back({"report: not a study",
                  "ascii",
                  "",
                  nullptr,
                  {"report", "{CASE}"},
                  kIo,
                  {"{CASE}/summary.json: not found; run `wctgv study SPEC {CASE}` first"}});
  // Another code's particle files (`wctgv errors --particles`), written into the 6 x 6 case.
  auto lattice = [](int n, bool nanAt3) {
    std::string t = "x,y,u,v,p\n";
    for (int k = 0; k < n; ++k)
      t += std::to_string((k % 6 + 0.5) / 6) + "," + std::to_string((k / 6 + 0.5) / 6) +
           ",0,0," + (nanAt3 && k == 3 ? "nan" : "0") + "\n";
    return t;
  };
  auto particlesIn = [&](const std::string& file, const std::string& name,
                         const std::string& text, std::vector<std::string> flags, int code,
                         std::vector<std::string> needles) {
    std::vector<std::string> args = {"errors", "{CASE}", "--particles", "{CASE}/" + file};
    args.insert(args.end(), flags.begin(), flags.end());
    rows.push_back({"particles: " + name, "ascii", file,
                    [text](const std::string&) -> std::optional<std::string> { return text; },
                    args, code, needles});
  };
  auto particles = [&](const std::string& name, const std::string& text,
                       std::vector<std::string> flags, int code,
                       std::vector<std::string> needles) {
    particlesIn("p.csv", name, text, std::move(flags), code, std::move(needles));
  };
  particles("no u", "x,y,v,p\n0.5,0.5,0,0\n", {"--times", "0", "--allow-count"}, kInput,
            {"{CASE}/p.csv: no field for u"});
  particles("NaN", lattice(36, true), {"--times", "0"}, kInput,
            {"{CASE}/p.csv: field p, particle 3: NaN"});
  particles("count", lattice(35, false), {"--times", "0"}, kInput,
            {"{CASE}/p.csv: 35 particles, the scene's lattice has 36 (cells 6)"});
  particles("no time", lattice(36, false), {}, kInput, {"{CASE}/p.csv: no time in the file"});
  particles("time after the run", lattice(36, false), {"--times", "0.5"}, kInput,
            {"{CASE}/p.csv: time 0.5 is outside the scene's run [0, 0.2]"});
  particles("two times for one file", lattice(36, false), {"--times", "0,0.1"}, kUsage,
            {"--times: 2 time(s) for 1 file(s) in {CASE}/p.csv"});
  particles("unknown format", lattice(36, false), {"--format", "xyz"}, kUsage,
            {"--format: expected"});
  particles("--fields", lattice(36, false), {"--fields", "u"}, kUsage, {"--fields"});
  particles("a header only", "x,y,u,v,p\n", {"--times", "0"}, kInput, {"{CASE}/p.csv"});
  particlesIn("p.vtp", "vtp: an unknown compressor",
              "<VTKFile type=\"PolyData\" version=\"1.0\" compressor=\"vtkLZ4DataCompressor\">\n"
              "</VTKFile>\n",
              {}, kInput, {"{CASE}/p.vtp:1: compressor 'vtkLZ4DataCompressor' is not read"});
  particlesIn("p.vtk", "legacy vtk: not a vtk header", "# vtk file\nt\nASCII\n", {}, kInput,
              {"{CASE}/p.vtk:1: expected '# vtk DataFile Version x.y', found '# vtk file'"});

  return rows;
}

#if defined(__SANITIZE_ADDRESS__)
// Under AddressSanitizer a process costs some 0.3 s (most of it the leak check at exit): the
// sanitizer suite runs every 6th row of each shard, the normal suite every row. The parsers
// themselves get their sanitizer coverage from the fuzzers.
constexpr int kStride = 6;
#else
constexpr int kStride = 1;
#endif

// The table in six shards, so that ctest runs them side by side.
std::string shardOf(const Row& row) {
  if (row.name.find("wctgvDict") != std::string::npos && row.file == "system/wctgvDict")
    return row.args[0] == "sph" ? "wctgvDict_sph" : "wctgvDict_errors";
  if (row.file.rfind("0/", 0) == 0) return "fields";
  if (row.file.rfind("constant/polyMesh", 0) == 0) return "polyMesh";
  if (row.fixture == "spec") return "study";
  if (row.name.rfind("particles: ", 0) == 0) return "particles";
  return "flags";
}

class BadInputMatrix : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    root_ = std::make_unique<TempDir>();
    for (const std::string fmt : {"ascii", "binary"}) {
      const auto r = runProcess({WCTGV_EXECUTABLE, "init", *root_ / fmt, "--cells", "6", "--format",
                                 fmt, "--end-time", "0.2", "--write-interval", "0.1"},
                                root_->path());
      ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    // A case OpenFOAM's tools could have made: no wctgvDict.
    fs::copy(*root_ / "ascii", *root_ / "nodict", fs::copy_options::recursive);
    fs::remove(*root_ / "nodict/system/wctgvDict");
    // Two cases of different scenes, for one `wctgv errors` call.
    for (const std::string re : {"100", "50"}) {
      const auto r =
          runProcess({WCTGV_EXECUTABLE, "init", *root_ / (re == "100" ? "pair/a" : "pair/b"),
                      "--cells", re == "100" ? "6" : "12", "--reynolds", re, "--end-time", "0.2",
                      "--write-interval", "0.1"},
                     root_->path());
      ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    fs::create_directories(*root_ / "spec");
    std::ofstream(*root_ / "spec/study.dict")
        << "name    m;\n"
           "scene   { mach 0.1; endTime 0.1; writeInterval 0.05; }\n"
           "vary    { cells (8 16); }\n"
           "solvers (openfoam sph);\n"
           "figures (ke);\n";
  }
  static void TearDownTestSuite() { root_.reset(); }
  static std::unique_ptr<TempDir> root_;
};
std::unique_ptr<TempDir> BadInputMatrix::root_;

TEST_P(BadInputMatrix, EveryRowFailsCleanlyAndTouchesNothing) {
  const std::string pristineDict = slurp(*root_ / "ascii/system/wctgvDict");
  const std::vector<Row> rows = table(pristineDict);
  int index = 0, inShard = 0, run = 0;
  for (const Row& row : rows) {
    if (shardOf(row) != GetParam()) continue;
    if (inShard++ % kStride != 0) continue;
    ++run;
    SCOPED_TRACE(row.name);
    // Each row in its own directory: DIR holds CASE (a copy of the fixture) and nothing else.
    const std::string dir = *root_ / ("row" + std::to_string(index++));
    const std::string casePath = dir + "/case";
    fs::create_directories(dir);
    if (!row.fixture.empty()) fs::copy(*root_ / row.fixture, casePath, fs::copy_options::recursive);
    if (!row.file.empty()) {
      const fs::path file = fs::path(casePath) / row.file;
      const std::optional<std::string> text = row.mutate(slurp(file));
      ASSERT_TRUE(!text || text->rfind("<mutation found nothing>", 0) != 0) << "bad row";
      if (!text) {
        fs::remove(file);
      } else if (*text == "<dir>") {
        fs::remove(file);
        fs::create_directory(file);
      } else if (*text == "<no 0>") {
        fs::remove_all(file.parent_path());
      } else {
        std::ofstream(file, std::ios::binary | std::ios::trunc) << *text;
      }
    }
    const auto before = snapshot(dir);
    std::vector<std::string> args{WCTGV_EXECUTABLE};
    for (const auto& a : row.args)
      args.push_back(replaceAll(replaceAll(a, "{CASE}", casePath), "{DIR}", dir));
    const auto r = runProcess(args, root_->path());

    EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << "; stderr: " << r.err;
    EXPECT_EQ(r.exitCode, row.exitCode) << "stderr: " << r.err;
    EXPECT_EQ(r.err.rfind("wctgv: error: ", 0), 0u) << "stderr: " << r.err;
    EXPECT_TRUE(!r.err.empty() && r.err.find('\n') == r.err.size() - 1)
        << "expected one line on stderr, got: " << r.err;
    for (const auto& n : row.needles) {
      const std::string needle = replaceAll(n, "{CASE}", casePath);
      EXPECT_NE(r.err.find(needle), std::string::npos)
          << "stderr: " << r.err << "expected it to contain: " << needle;
    }
    EXPECT_TRUE(snapshot(dir) == before) << "the failed run changed or added files under " << dir;
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  std::cout << "bad-input matrix: " << rows.size() << " cases (" << inShard << " in the "
            << GetParam() << " shard, " << run << " run)\n";
}

// docs/hardening.md gives the table's size, of the table on SetUpTestSuite's ascii case.
TEST(BadInputMatrixDocs, HardeningMdCountsEveryRow) {
  TempDir tmp;
  const auto r = runProcess({WCTGV_EXECUTABLE, "init", tmp / "ascii", "--cells", "6", "--format",
                             "ascii", "--end-time", "0.2", "--write-interval", "0.1"},
                            tmp.path());
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string quoted = "`tests/cli/test_bad_input_matrix.cpp`): " +
                             std::to_string(table(slurp(tmp / "ascii/system/wctgvDict")).size()) +
                             " cases";
  std::ifstream in(std::string(WCTGV_DOCS_DIR) + "/hardening.md");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(quoted), std::string::npos) << "docs/hardening.md: " << quoted;
}

INSTANTIATE_TEST_SUITE_P(Shards, BadInputMatrix,
                         ::testing::Values("wctgvDict_errors", "wctgvDict_sph", "fields",
                                           "polyMesh", "flags", "study", "particles"),
                         [](const auto& shard) { return shard.param; });

}  // namespace
