#include "foam/scene_dict.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "foam/format.hpp"

namespace wctgv::foam {

std::string sceneDictPath(const std::string& casePath) {
  return casePath + "/system/wctgvDict";
}

std::string sceneDictText(const Scene& s) {
  const auto& c = s.scales;
  std::string t = header("dictionary", "system", "wctgvDict");
  t += "// The scene of this case, written by `wctgv init`. Every later wctgv step reads it from\n"
       "// here. Times are dimensionless (units of length/velocity); the OpenFOAM files hold the\n"
       "// dimensional values derived from it.\n\n";
  auto line = [&t](const char* key, const std::string& value, const char* comment) {
    std::string k(key);
    k.resize(std::max<std::size_t>(16, k.size() + 1), ' ');
    std::string v = value + ";";
    v.resize(24, ' ');
    t += k + v + "// " + comment + "\n";
  };
  line("length", number(c.length), "L [m], side of the periodic square");
  line("velocity", number(c.velocity), "U0 [m/s], peak velocity");
  line("density", number(c.density), "rho0 [kg/m^3]");
  line("pRef", number(c.pRef), "p_ref [Pa], pressure at rho = rho0");
  line("mach", number(c.mach), "Ma = U0/c0");
  line("reynolds", c.isInviscid() ? std::string("inf") : number(c.reynolds),
       "Re = U0 L/nu, inf: inviscid");
  line("viscousForm", analytic::toString(s.viscousForm), "D, N or K (shared/wctgv-solution.md)");
  line("initialState", analytic::toString(s.initialState), "wc or classic");
  line("cells", std::to_string(s.cells), "N: N x N cells");
  line("cellValue", toString(s.cellValue), "average or centre");
  line("solver", toString(s.solver), "OpenFOAM solver of the case");
  line("format", toString(s.format), "ascii or binary");
  line("endTime", number(s.endTime), "dimensionless");
  line("writeInterval", number(s.writeInterval), "dimensionless");
  line("courant", number(s.courant), "acoustic Courant number (c0 + U0) dt/dx");
  const SphParams& p = s.sph;
  t += "\n// The delta-SPH solver (`wctgv sph`) on the same scene; see "
       "src/sph/params.hpp.\nsph\n{\n";
  auto sub = [&line, &t](const char* key, const std::string& value, const char* comment) {
    t += "    ";
    line(key, value, comment);
  };
  sub("delta", number(p.delta), "density diffusion coefficient, 0: none");
  sub("diffusion", toString(p.diffusion), "none, molteniColagrossi or antuono");
  sub("continuity", toString(p.continuity), "standard or renormalised divergence");
  sub("hOverDx", number(p.hOverDx), "smoothing length / particle spacing");
  sub("courant", number(p.courant), "RK4 acoustic Courant number h-based");
  sub("shifting", p.shifting ? "true" : "false", "particle shifting (delta-plus-SPH)");
  sub("pressureGradient", toString(p.pressureGradient), "symmetric or consistent");
  sub("holdVolume", p.holdVolume ? "true" : "false", "pin sum(m/rho) to the domain's area");
  sub("shiftStrength", number(p.shiftStrength), "shifting: du = -S h U0 sum(...)");
  sub("shiftR", number(p.shiftR), "shifting: R of 1 + R (W/W(dx))^n");
  sub("shiftN", number(p.shiftN), "shifting: n");
  sub("densityBand", number(p.densityBand), "stop when |rho - 1| exceeds it");
  t += "}\n";
  return t;
}

Scene sceneFromDict(const Dictionary& d) {
  d.rejectUnknown({"FoamFile", "length", "velocity", "density", "pRef", "mach", "reynolds",
                   "viscousForm", "initialState", "cells", "cellValue", "solver", "format",
                   "endTime", "writeInterval", "courant", "sph"});
  Scene s;
  auto& c = s.scales;
  c.length = d.scalar("length");
  c.velocity = d.scalar("velocity");
  c.density = d.scalar("density");
  c.pRef = d.scalar("pRef");
  c.mach = d.scalar("mach");
  const auto& re = d.require("reynolds");
  if (re.value.size() == 1 && re.value[0].kind == Token::Kind::Word && re.value[0].text == "inf")
    c.reynolds = std::numeric_limits<double>::infinity();
  else
    c.reynolds = d.scalar("reynolds");
  // Choices and ranges: the same checks as for flags, reported at the entry's line.
  auto check = [](const Dictionary& dict, const char* key, auto&& fn) {
    try {
      return fn();
    } catch (const UsageError& e) {
      throw InputError(where(dict, dict.require(key)) + e.what());
    }
  };
  auto entryCheck = [&](const char* key, auto&& fn) { return check(d, key, fn); };
  s.viscousForm = entryCheck("viscousForm", [&] {
    return analytic::parseViscousForm(d.word("viscousForm").c_str(), "viscousForm");
  });
  s.initialState = entryCheck("initialState", [&] {
    return analytic::parseInitialState(d.word("initialState").c_str(), "initialState");
  });
  const long cells = d.integer("cells");
  s.cells = static_cast<int>(std::max(-1L, std::min(cells, 1L << 30)));
  s.cellValue =
      entryCheck("cellValue", [&] { return parseCellValue(d.word("cellValue"), "cellValue"); });
  s.solver = entryCheck("solver", [&] { return parseFoamSolver(d.word("solver"), "solver"); });
  s.format = entryCheck("format", [&] { return parseFoamFormat(d.word("format"), "format"); });
  s.endTime = d.scalar("endTime");
  s.writeInterval = d.scalar("writeInterval");
  s.courant = d.scalar("courant");
  const Dictionary* sph = d.find("sph") ? &d.subDict("sph") : nullptr;  // absent: the defaults
  if (sph) {
    sph->rejectUnknown({"delta", "diffusion", "continuity", "hOverDx", "courant", "shifting",
                        "shiftR", "shiftN", "densityBand", "pressureGradient", "shiftStrength",
                        "holdVolume"});
    SphParams& p = s.sph;
    p.delta = sph->scalar("delta");
    p.diffusion = check(*sph, "diffusion", [&] {
      return parseDensityDiffusion(sph->word("diffusion"), "sph.diffusion");
    });
    p.continuity = check(*sph, "continuity", [&] {
      return parseContinuity(sph->word("continuity"), "sph.continuity");
    });
    p.hOverDx = sph->scalar("hOverDx");
    p.courant = sph->scalar("courant");
    auto flag = [&](const char* key) {
      const std::string w = sph->word(key);
      if (w != "true" && w != "false")
        throw InputError(where(*sph, sph->require(key)) + "expected true or false, got '" + w +
                         "'");
      return w == "true";
    };
    p.shifting = flag("shifting");
    if (sph->find("holdVolume")) p.holdVolume = flag("holdVolume");
    p.shiftR = sph->scalar("shiftR");
    p.shiftN = sph->scalar("shiftN");
    p.densityBand = sph->scalar("densityBand");
    if (sph->find("pressureGradient"))
      p.pressureGradient = check(*sph, "pressureGradient", [&] {
        return parsePressureGradient(sph->word("pressureGradient"), "sph.pressureGradient");
      });
    if (sph->find("shiftStrength")) p.shiftStrength = sph->scalar("shiftStrength");
    try {
      p.validate();
    } catch (const InvalidParameter& e) {
      throw InputError(where(*sph, sph->require(e.key())) + e.what());
    }
  }
  try {
    s.validate();
  } catch (const InvalidParameter& e) {
    throw InputError(where(d, d.require(e.key())) + e.what());
  }
  return s;
}

Scene readScene(const std::string& casePath) {
  return sceneFromDict(Dictionary::read(sceneDictPath(casePath)));
}

}  // namespace wctgv::foam
