#include "study/spec.hpp"

#include <algorithm>
#include <filesystem>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "foam/scene_dict.hpp"
#include "run/runner.hpp"
#include "study/builtin.hpp"

namespace wctgv::study {
namespace {

using foam::Dictionary;
using foam::Token;


std::vector<std::string> keysOf(const Dictionary& d) {
  std::vector<std::string> keys;
  for (const auto& e : d.entries())
    if (e.key != "FoamFile" && !e.dict) keys.push_back(e.key);
  return keys;
}

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// The tokens between '(' and ')' of a list entry, each a single word or number.
std::vector<Token> listItems(const Dictionary& d, const Dictionary::Entry& e) {
  const auto& v = e.value;
  if (e.dict || v.size() < 2 || v.front().text != "(" || v.back().text != ")")
    throw InputError(foam::where(d, e) + "expected a list ( ... )");
  std::vector<Token> items(v.begin() + 1, v.end() - 1);
  if (items.empty()) throw InputError(foam::where(d, e) + "expected at least one value in ( )");
  for (const auto& t : items)
    if (t.kind == Token::Kind::Punct)
      throw InputError(foam::where(d, e) + "expected single values in ( ), got '" + t.text + "'");
  return items;
}

// A directory-safe rendering of a value: what a case name is made of.
std::string safe(const std::string& s) {
  std::string out;
  for (char c : s)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+') ? c : '_';
  return out;
}

}  // namespace

// The report's own list (scripts/wctgv_report/figures/figures.txt), compiled in by CMake.
const std::vector<std::string>& figureNames() {
  static const std::vector<std::string> names = {WCTGV_FIGURE_NAMES};
  return names;
}

Spec parseSpec(std::string_view text, const std::string& file) {
  const Dictionary d = Dictionary::parse(text, file);
  d.rejectUnknown(
      {"FoamFile", "name", "title", "scene", "vary", "solvers", "settings", "figures", "against",
       "expect"});
  Spec s;
  s.file = file;
  s.text = std::string(text);
  s.name = d.find("name") ? d.word("name") : std::filesystem::path(file).stem().string();
  s.title = d.find("title") ? d.word("title") : s.name;

  // The defaults as a wctgvDict, named after the spec so that messages point into it.
  s.scene = Dictionary::parse(foam::sceneDictText(Scene{}), file);
  const std::vector<std::string> topKeys = keysOf(s.scene);
  std::string blockKeys;  // for the message on an unknown key
  for (const auto& b : sceneBlocks()) {
    std::vector<std::string> keys;
    for (const auto& f : b.fields) keys.push_back(f.key);
    blockKeys += ", or " + b.name + ".<key> with <key> one of: " + list(keys);
    // A preset block holds only its preset key: the others take the preset of the value the
    // spec or an axis gives it (`vary { sph.motion (lagrangian eulerian); }` runs two schemes,
    // not one scheme's keys under the other's motion).
    if (!b.presetKey.empty()) s.scene.subDictToChange(b.name).keepOnly({b.presetKey});
  }
  if (d.find("scene")) {
    const Dictionary& given = d.subDict("scene");
    for (const auto& e : given.entries()) {
      if (e.dict && blockOf(e.key + ".")) {
        Dictionary& sub = s.scene.subDictToChange(e.key);
        for (const auto& se : e.dict->entries()) sub.set(se);
      } else {
        s.scene.set(e);
      }
    }
    foam::sceneFromDict(s.scene);  // a bad scene fails here, at its line, not in every case
  }

  if (d.find("vary")) {
    const Dictionary& vary = d.subDict("vary");
    for (const auto& e : vary.entries()) {
      const bool known = !blockOf(e.key)
                             ? std::count(topKeys.begin(), topKeys.end(), e.key) > 0
                             : blockField(e.key).second != nullptr;
      if (!known)
        throw InputError(foam::where(vary, e) + "unknown scene key; expected one of: " +
                         list(topKeys) + blockKeys);
      s.vary.push_back(Axis{e.key, e.line, listItems(vary, e)});
    }
  }

  const std::vector<std::string> runners = run::runnerNames();
  if (d.find("solvers")) {
    for (const auto& t : listItems(d, d.require("solvers"))) {
      if (std::count(runners.begin(), runners.end(), t.text) == 0) {
        std::string expected;
        for (std::size_t i = 0; i < runners.size(); ++i)
          expected += (i == 0 ? "" : i + 1 == runners.size() ? " and/or " : ", ") + runners[i];
        throw InputError(foam::where(d, d.require("solvers")) + "expected " + expected + ", got '" +
                         t.text + "'");
      }
      if (std::count(s.solvers.begin(), s.solvers.end(), t.text) == 0) s.solvers.push_back(t.text);
    }
  }
  const Scene base = foam::sceneFromDict(s.scene);
  if (!d.find("solvers")) {
    for (const run::Runner* r : run::runners())
      if (r->unconfigured(base).empty()) s.solvers.push_back(r->name());
  }
  for (const std::string& name : s.solvers)
    if (const std::string missing = run::runner(name, "solvers").unconfigured(base);
        !missing.empty())
      throw InputError(foam::where(d, d.require("solvers")) + name + ": " + missing);
  if (d.find("against")) {
    try {
      s.against = metrics::parseAgainst(d.word("against"), "against");
    } catch (const UsageError& e) {
      throw InputError(foam::where(d, d.require("against")) + e.what());
    }
  }
  if (d.find("settings")) {
    const Dictionary& given = d.subDict("settings");
    const std::vector<run::Setting> known = run::allSettings();
    std::vector<std::string> names;
    for (const run::Setting& k : known) names.push_back(k.name);
    given.rejectUnknown(names);
    for (const auto& e : given.entries()) {
      const std::string value = given.word(e.key);
      const auto k = std::find_if(known.begin(), known.end(),
                                  [&](const run::Setting& x) { return x.name == e.key; });
      if (const std::string why = k->refusal(value); !why.empty())
        throw InputError(foam::where(given, e) + why);
      s.settings[e.key] = value;
    }
  }
  if (d.find("figures")) {
    for (const auto& t : listItems(d, d.require("figures"))) {
      const auto& names = figureNames();
      if (std::find(names.begin(), names.end(), t.text) == names.end())
        throw InputError(foam::where(d, d.require("figures")) + "unknown figure '" + t.text +
                         "'; expected one of: " + list(names));
      s.figures.push_back(t.text);
    }
  }
  // Last: the expectations are checked against the solvers and scene the spec gives.
  if (d.find("expect")) s.expect = parseExpectations(d.subDict("expect"), s);
  return s;
}

Spec loadSpec(const std::string& nameOrPath) {
  if (const char* text = builtinSpec(nameOrPath)) return parseSpec(text, "builtin:" + nameOrPath);
  if (!std::filesystem::exists(nameOrPath))
    throw UsageError(nameOrPath +
                     ": no such spec file or built-in study; built-in: " + list(builtinNames()));
  return parseSpec(readFile(nameOrPath), nameOrPath);
}

std::vector<Case> expand(const Spec& spec) {
  std::vector<Case> cases;
  std::vector<std::size_t> index(spec.vary.size(), 0);
  for (;;) {
    Dictionary d = spec.scene;
    Case c;
    c.against = spec.against;
    std::vector<bool> runs(spec.solvers.size(), true);
    for (std::size_t a = 0; a < spec.vary.size(); ++a) {
      const Axis& axis = spec.vary[a];
      const Token& value = axis.values[index[a]];
      Dictionary::Entry e;
      e.line = axis.line;
      e.value = {value};
      if (const SceneBlock* block = blockOf(axis.key)) {
        e.key = axis.key.substr(block->name.size() + 1);
        d.subDictToChange(block->name).set(e);
      } else {
        e.key = axis.key;
        d.set(e);
      }
      for (std::size_t k = 0; k < runs.size(); ++k)
        if (index[a] != 0 && !run::runner(spec.solvers[k], "solvers").reads(axis.key))
          runs[k] = false;
      c.varied.emplace_back(axis.key, value.text);
      c.name += (c.name.empty() ? "" : "_") + safe(axis.key) + "-" + safe(value.text);
    }
    for (std::size_t k = 0; k < runs.size(); ++k)
      if (runs[k]) c.solvers.push_back(spec.solvers[k]);
    if (c.name.empty()) c.name = "base";
    if (!c.solvers.empty()) {
      c.scene = foam::sceneFromDict(d);
      cases.push_back(std::move(c));
    }
    // The next combination, the last axis fastest.
    std::size_t a = spec.vary.size();
    while (a > 0 && ++index[a - 1] == spec.vary[a - 1].values.size()) index[--a] = 0;
    if (a == 0) break;
  }
  return cases;
}

bool Case::runs(const std::string& solver) const {
  return std::count(solvers.begin(), solvers.end(), solver) > 0;
}

}  // namespace wctgv::study
