#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <regex>

#include "core/error.hpp"
#include "foam/case_writer.hpp"
#include "foam/scene_dict.hpp"
#include "support/expect_error.hpp"

namespace wctgv::foam {
namespace {

using wctgv::testing::expectError;

Scene sample() {
  Scene s;
  s.scales.length = 0.25;
  s.scales.velocity = 2.0;
  s.scales.density = 998.2;
  s.scales.pRef = 101325.0;
  s.scales.mach = 0.07;
  s.scales.reynolds = 1234.5;
  s.viscousForm = analytic::ViscousForm::N;
  s.initialState = analytic::InitialState::Classic;
  s.cells = 48;
  s.cellValue = CellValue::Centre;
  s.solver = FoamSolver::RhoPimpleFoam;
  s.format = FoamFormat::Binary;
  s.endTime = 2.5;
  s.writeInterval = 0.125;
  s.courant = 0.3;
  s.sph = sphPreset(ParticleMotion::Lagrangian);  // whose block has the shifting's keys
  s.sph.delta = 0.05;
  s.sph.diffusion = DensityDiffusion::Antuono;
  s.sph.continuity = Continuity::Standard;
  s.sph.hOverDx = 1.5;
  s.sph.courant = 0.4;
  s.sph.shifting = true;
  s.sph.shiftR = 0.3;
  s.sph.shiftN = 3;
  s.sph.densityBand = 0.25;
  return s;
}

TEST(SceneDict, RoundTripIsExact) {
  const Scene a = sample();
  const Scene b = sceneFromDict(Dictionary::parse(sceneDictText(a), "wctgvDict"));
  EXPECT_EQ(a.scales.length, b.scales.length);
  EXPECT_EQ(a.scales.velocity, b.scales.velocity);
  EXPECT_EQ(a.scales.density, b.scales.density);
  EXPECT_EQ(a.scales.pRef, b.scales.pRef);
  EXPECT_EQ(a.scales.mach, b.scales.mach);
  EXPECT_EQ(a.scales.reynolds, b.scales.reynolds);
  EXPECT_EQ(a.viscousForm, b.viscousForm);
  EXPECT_EQ(a.initialState, b.initialState);
  EXPECT_EQ(a.cells, b.cells);
  EXPECT_EQ(a.cellValue, b.cellValue);
  EXPECT_EQ(a.solver, b.solver);
  EXPECT_EQ(a.format, b.format);
  EXPECT_EQ(a.endTime, b.endTime);
  EXPECT_EQ(a.writeInterval, b.writeInterval);
  EXPECT_EQ(a.courant, b.courant);
  EXPECT_EQ(foam::timeStep(a), foam::timeStep(b));
  EXPECT_EQ(a.sph.delta, b.sph.delta);
  EXPECT_EQ(a.sph.diffusion, b.sph.diffusion);
  EXPECT_EQ(a.sph.continuity, b.sph.continuity);
  EXPECT_EQ(a.sph.hOverDx, b.sph.hOverDx);
  EXPECT_EQ(a.sph.courant, b.sph.courant);
  EXPECT_EQ(a.sph.shifting, b.sph.shifting);
  EXPECT_EQ(a.sph.shiftR, b.sph.shiftR);
  EXPECT_EQ(a.sph.shiftN, b.sph.shiftN);
  EXPECT_EQ(a.sph.densityBand, b.sph.densityBand);
  EXPECT_EQ(a.sph.motion, b.sph.motion);
}

TEST(SceneDict, InviscidIsWrittenAsInf) {
  Scene a = sample();
  a.scales.reynolds = std::numeric_limits<double>::infinity();
  const std::string text = sceneDictText(a);
  EXPECT_NE(text.find("reynolds        inf;"), std::string::npos) << text;
  EXPECT_TRUE(sceneFromDict(Dictionary::parse(text, "d")).scales.isInviscid());
}

// The line of `key` in the written text, to build the expected messages.
int lineOf(const std::string& text, const std::string& key) {
  int line = 1;
  for (std::size_t p = 0; p < text.size(); ++p) {
    if (text.compare(p, key.size() + 1, key + " ") == 0 && (p == 0 || text[p - 1] == '\n'))
      return line;
    if (text[p] == '\n') ++line;
  }
  return -1;
}

TEST(SceneDict, RejectsTyposAndBadValuesAtTheirLine) {
  const std::string good = sceneDictText(sample());
  const int machLine = lineOf(good, "mach");
  ASSERT_GT(machLine, 0);

  const std::string typo = std::regex_replace(good, std::regex("\nmach "), "\nmahc ");
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(typo, "c/system/wctgvDict")); },
                          "c/system/wctgvDict:" + std::to_string(machLine) +
                              ": entry 'mahc': unknown entry; expected one of: FoamFile, length");

  const std::string range =
      std::regex_replace(good, std::regex("mach            0.07;"), "mach            1.5;");
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(range, "w")); },
                          "w:" + std::to_string(machLine) +
                              ": entry 'mach': mach: expected a value in (0, 1), got 1.5");

  const std::string solver = std::regex_replace(good, std::regex("rhoPimpleFoam;"), "icoFoam;");
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(solver, "w")); },
                          "entry 'solver': solver: expected sonicLiquidFoam or rhoPimpleFoam, got "
                          "'icoFoam'");

  const std::string cells =
      std::regex_replace(good, std::regex("cells           48;"), "cells           2;");
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(cells, "w")); },
                          "entry 'cells': cells: expected N in [4, 65536], got 2");

  const int continuityLine = lineOf(good, "    continuity");
  const std::string continuity =
      std::regex_replace(good, std::regex("continuity      standard;"), "continuity renormalized;");
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(continuity, "w")); },
                          "w:" + std::to_string(continuityLine) +
                              ": entry 'continuity': sph.continuity: expected standard or "
                              "renormalised, got 'renormalized'");

  const std::string missing = std::regex_replace(good, std::regex("\ncourant [^\n]*"), "");
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(missing, "w")); },
                          "w:1: missing entry 'courant'");
}

TEST(Scene, TimeStepFillsWriteIntervalsAndHonoursBothLimits) {
  Scene s;
  s.cells = 32;
  s.scales.mach = 0.1;
  s.scales.reynolds = 100;
  s.courant = 0.5;
  s.writeInterval = 0.1;
  const double dt = foam::timeStep(s);
  EXPECT_LE(dt, 0.5 / 32 / 11.0 * (1 + 1e-12));
  const double steps = s.writeInterval / dt;
  EXPECT_NEAR(steps, std::round(steps), 1e-9);
  // A viscous-dominated scene: dx^2 / (4 nu) binds.
  s.scales.reynolds = 0.01;
  EXPECT_LE(foam::timeStep(s), 0.25 / (32.0 * 32.0) * 0.01 * (1 + 1e-12));
}

// Another valid value of the field: what a round trip must carry.
template <class S>
void changeField(const Field<S>& f, S& s) {
  // Two words of each choice: the one the field does not hold is the other value.
  static const std::map<std::string, std::pair<std::string, std::string>> words = {
      {"viscousForm", {"D", "N"}},
      {"initialState", {"wc", "classic"}},
      {"cellValue", {"average", "centre"}},
      {"solver", {"sonicLiquidFoam", "rhoPimpleFoam"}},
      {"format", {"ascii", "binary"}},
      {"diffusion", {"antuono", "molteniColagrossi"}},
      {"continuity", {"renormalised", "standard"}},
      {"pressureGradient", {"consistent", "symmetric"}},
      {"motion", {"lagrangian", "eulerian"}},
      {"filterOrder", {"fourth", "sixth"}}};
  switch (f.kind) {
    case FieldKind::Number:
    case FieldKind::Integer: {
      const double v = f.number(s);
      f.setNumber(s, v == 0 ? 0.5 : 0.75 * v);
      break;
    }
    case FieldKind::Switch:
      f.setNumber(s, f.number(s) == 0 ? 1 : 0);
      break;
    case FieldKind::Choice: {
      ASSERT_TRUE(words.count(f.key)) << f.key << ": give the test two values of it";
      const auto& [a, b] = words.at(f.key);
      f.setWord(s, f.text(s) == a ? b : a, f.key);
      break;
    }
    case FieldKind::Text: {
      // A valid value other than the default, spaces and braces included for the command.
      static const std::map<std::string, std::string> texts = {
          {"label", "pysph-edac"},
          {"command", "python3 run.py --state {state} --output {output}"},
          {"state", "h5part"},
          {"format", "pysph"},
          {"fields", "u=Vel.x,v=Vel.y"}};
      ASSERT_TRUE(texts.count(f.key)) << f.key << ": give the test a value of it";
      f.setWord(s, texts.at(f.key), f.key);
      break;
    }
  }
}

TEST(SceneFields, EveryKeyRoundTripsThroughWctgvDict) {
  for (const auto& f : sceneFields()) {
    Scene a;
    changeField(f, a);
    ASSERT_NE(f.text(a), f.text(Scene{})) << f.key;
    const Scene b = sceneFromDict(Dictionary::parse(sceneDictText(a), "wctgvDict"));
    EXPECT_EQ(f.text(b), f.text(a)) << f.key;
    EXPECT_EQ(sceneDictText(b), sceneDictText(a)) << f.key;
  }
  for (const auto& block : sceneBlocks())
    for (const auto& f : block.fields) {
      Scene a;
      // A key the default motion ignores, under the motion that reads it.
      if (block.ignored && !block.ignored(a, f.key).empty())
        a.sph = sphPreset(ParticleMotion::Lagrangian);
      const Scene base = a;
      changeField(f, a);
      ASSERT_NE(f.text(a), f.text(base)) << block.name << "." << f.key;
      const Scene b = sceneFromDict(Dictionary::parse(sceneDictText(a), "wctgvDict"));
      EXPECT_EQ(f.text(b), f.text(a)) << block.name << "." << f.key;
      EXPECT_EQ(sceneDictText(b), sceneDictText(a)) << block.name << "." << f.key;
    }
}

TEST(SceneFields, TheDefaultsAreTheScenesAndWhatTheDictWrites) {
  EXPECT_EQ(defaultText("reynolds"), "100");
  EXPECT_EQ(defaultText("sph.delta"), "0.1");
  const std::string text = sceneDictText(Scene{});
  for (const auto& f : sceneFields())
    EXPECT_NE(text.find("\n" + f.key), std::string::npos) << f.key;
  // The sph block holds the keys of its motion, eulerian by default, and not the others.
  for (const auto& f : sphFields())
    EXPECT_EQ(text.find("\n    " + f.key + " ") != std::string::npos,
              sphKeyIgnored(f.key, ParticleMotion::Eulerian).empty())
        << f.key;
  Scene moving;
  moving.sph = sphPreset(ParticleMotion::Lagrangian);
  const std::string lagrangian = sceneDictText(moving);
  for (const char* key : {"shifting", "shiftStrength", "shiftR", "shiftN"})
    EXPECT_NE(lagrangian.find(std::string("\n    ") + key + " "), std::string::npos) << key;
  EXPECT_EQ(lagrangian.find("\n    deconvolveAdvection "), std::string::npos);
}

TEST(SceneFields, AnUnknownKeyIsRejectedAtItsLine) {
  const std::string text = sceneDictText(Scene{});
  expectError<InputError>(
      [&] { sceneFromDict(Dictionary::parse(text + "bogus 1;\n", "wctgvDict")); },
      "entry 'bogus': unknown entry; expected one of: FoamFile, length, velocity, density, pRef, "
      "mach, reynolds, viscousForm, initialState, cells, cellValue, solver, format, endTime, "
      "writeInterval, courant, sph, external");
  std::string sph = text;
  // Before the block's closing brace (its comments may hold braces: {state}).
  sph.insert(sph.find("\n}", sph.find("\nsph\n{")) + 1, "    bogus 1;\n");
  // The keys listed are the table's, in its order.
  std::string sphKeys;
  for (const auto& f : sphFields()) sphKeys += (sphKeys.empty() ? "" : ", ") + f.key;
  ASSERT_EQ(sphKeys.rfind("motion, delta, diffusion, continuity, hOverDx", 0), 0u) << sphKeys;
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(sph, "wctgvDict")); },
                          "entry 'bogus': unknown entry; expected one of: " + sphKeys);
  std::string external = text;
  external.insert(external.find("\n}", external.find("\nexternal\n{")) + 1, "    comand \"x\";\n");
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(external, "wctgvDict")); },
                          "entry 'comand': unknown entry; expected one of: label, command, state, "
                          "format, fields, dimensional");
}

TEST(SceneFields, TheExternalBlockIsOptionalAndChecked) {
  std::string text = sceneDictText(Scene{});
  text.erase(text.find("\n// Another code"));
  EXPECT_EQ(sceneFromDict(Dictionary::parse(text, "wctgvDict")).external.label, "external");
  const std::string bad = text + "\nexternal { label \"my code\"; state vti; }\n";
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(bad, "wctgvDict")); },
                          "entry 'label': external.label: expected letters, digits, '-', '_' or "
                          "'.', got 'my code'");
}

// `motion` selects a scheme: every other key of the sph block that is absent takes its preset.
TEST(SceneFields, AnAbsentSphKeyTakesItsMotionsPreset) {
  for (const ParticleMotion m : {ParticleMotion::Eulerian, ParticleMotion::Lagrangian}) {
    const SphParams preset = sphPreset(m);
    for (const auto& f : sphFields()) {
      if (f.key == "motion" || !sphKeyIgnored(f.key, m).empty()) continue;
      Scene a;
      a.sph = preset;
      changeField(f, a.sph);
      std::string text = sceneDictText(a);
      const auto at = text.find("\n    " + f.key + " ");
      ASSERT_NE(at, std::string::npos) << f.key;
      text.erase(at + 1, text.find('\n', at + 1) - at);
      const Scene b = sceneFromDict(Dictionary::parse(text, "wctgvDict"));
      EXPECT_EQ(f.text(b.sph), f.text(preset)) << toString(m) << " " << f.key;
    }
  }
  // The whole block as a new user writes it.
  std::string text = sceneDictText(Scene{});
  const auto open = text.find("\nsph\n{");
  text.replace(open, text.find("\n}", open) + 2 - open, "\nsph\n{\n    motion lagrangian;\n}");
  const Scene b = sceneFromDict(Dictionary::parse(text, "wctgvDict"));
  for (const auto& f : sphFields())
    EXPECT_EQ(f.text(b.sph), f.text(sphPreset(ParticleMotion::Lagrangian))) << f.key;
}

// A key that means nothing under the block's motion is refused, naming it, unless it says what
// the preset has anyway (a case written before the presets, with every key).
TEST(SceneFields, AKeyTheMotionIgnoresIsRefusedAtItsLine) {
  std::string text = sceneDictText(Scene{});
  const auto motion = text.find("\n    motion ");
  const long line = std::count(text.begin(), text.begin() + static_cast<long>(motion), '\n') + 3;
  text.insert(text.find('\n', motion + 1) + 1, "    shiftStrength 4;\n");
  expectError<InputError>(
      [&] { sceneFromDict(Dictionary::parse(text, "wctgvDict")); },
      "wctgvDict:" + std::to_string(line) +
          ": entry 'shiftStrength': sph.shiftStrength means nothing for motion eulerian (the "
          "particles do not move); remove it, or set motion lagrangian");
  std::string same = sceneDictText(Scene{});
  same.insert(same.find('\n', same.find("\n    motion ") + 1) + 1, "    shiftStrength 16;\n");
  EXPECT_EQ(sceneFromDict(Dictionary::parse(same, "wctgvDict")).sph.shiftStrength, 16);
  // An Eulerian case's block with its motion switched: its deconvolveAdvection is refused.
  std::string switched = sceneDictText(Scene{});
  switched.replace(switched.find("motion          eulerian"), 24, "motion          lagrangian");
  expectError<InputError>([&] { sceneFromDict(Dictionary::parse(switched, "wctgvDict")); },
                          "entry 'deconvolveAdvection': sph.deconvolveAdvection means nothing for "
                          "motion lagrangian");
}

}  // namespace
}  // namespace wctgv::foam
