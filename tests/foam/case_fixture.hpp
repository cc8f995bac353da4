// What the case tests share: a scene far from the defaults (dimensional scales far from 1), and
// an entry of a case file edited as by hand.
#pragma once

#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "core/fs.hpp"
#include "foam/format.hpp"
#include "scene/scene.hpp"

namespace wctgv::foam::fixture {

// Dimensional scales far from 1 and a large p_ref, so that a check in the wrong units, or one
// whose tolerance is relative to p_ref alone, fails.
inline Scene small(FoamSolver solver = FoamSolver::SonicLiquidFoam,
                   FoamFormat format = FoamFormat::Ascii) {
  Scene s;
  s.cells = 8;
  s.scales.length = 0.5;
  s.scales.velocity = 2.0;
  s.scales.density = 1000.0;
  s.scales.pRef = 1e5;
  s.scales.mach = 0.2;
  s.scales.reynolds = 50;
  s.solver = solver;
  s.viscousForm = viscousFormOf(solver);
  s.format = format;
  s.endTime = 0.1;
  s.writeInterval = 0.05;
  return s;
}

// The line `key ...;` of a file replaced by `key value;`.
inline void setEntry(const std::string& file, const std::string& key, const std::string& value) {
  const std::string text = readFile(file);
  const std::regex line("\n" + key + " +[^;]*;");
  ASSERT_TRUE(std::regex_search(text, line)) << file << " has no " << key;
  writeFileAtomic(file, std::regex_replace(text, line, "\n" + key + " " + value + ";",
                                           std::regex_constants::format_first_only));
}

}  // namespace wctgv::foam::fixture
