#include "sph/params.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/text.hpp"

namespace wctgv {

const char* toString(DensityDiffusion d) {
  switch (d) {
    case DensityDiffusion::None:
      return "none";
    case DensityDiffusion::MolteniColagrossi:
      return "molteniColagrossi";
    case DensityDiffusion::Antuono:
      return "antuono";
  }
  return "?";
}

DensityDiffusion parseDensityDiffusion(const std::string& text, const std::string& what) {
  if (text == "none") return DensityDiffusion::None;
  if (text == "molteniColagrossi") return DensityDiffusion::MolteniColagrossi;
  if (text == "antuono") return DensityDiffusion::Antuono;
  throw UsageError(what + ": expected none, molteniColagrossi or antuono, got '" + text + "'");
}

const char* toString(Continuity c) {
  return c == Continuity::Standard ? "standard" : "renormalised";
}

Continuity parseContinuity(const std::string& text, const std::string& what) {
  if (text == "standard") return Continuity::Standard;
  if (text == "renormalised") return Continuity::Renormalised;
  throw UsageError(what + ": expected standard or renormalised, got '" + text + "'");
}

const char* toString(PressureGradient k) {
  return k == PressureGradient::Symmetric ? "symmetric" : "consistent";
}

PressureGradient parsePressureGradient(const std::string& text, const std::string& what) {
  if (text == "symmetric") return PressureGradient::Symmetric;
  if (text == "consistent") return PressureGradient::Consistent;
  throw UsageError(what + ": expected symmetric or consistent, got '" + text + "'");
}

void SphParams::validate() const {
  auto require = [](bool ok, const char* key, const std::string& message) {
    if (!ok) throw InvalidParameter(key, message);
  };
  require(delta >= 0.0 && delta <= 1.0, "delta",
          "sph.delta: expected a value in [0, 1], got " + shortestText(delta));
  require(hOverDx >= 1.0 && hOverDx <= 4.0, "hOverDx",
          "sph.hOverDx: expected a value in [1, 4], got " + shortestText(hOverDx));
  require(courant > 0.0 && courant <= 2.0, "courant",
          "sph.courant: expected a value in (0, 2], got " + shortestText(courant));
  require(shiftR >= 0.0 && std::isfinite(shiftR), "shiftR",
          "sph.shiftR: expected a finite value >= 0, got " + shortestText(shiftR));
  require(shiftStrength >= 0.0 && shiftStrength <= 100.0, "shiftStrength",
          "sph.shiftStrength: expected a value in [0, 100], got " + shortestText(shiftStrength));
  require(shiftN > 0.0 && std::isfinite(shiftN), "shiftN",
          "sph.shiftN: expected a finite value > 0, got " + shortestText(shiftN));
  require(densityBand > 0.0 && densityBand < 1.0, "densityBand",
          "sph.densityBand: expected a value in (0, 1), got " + shortestText(densityBand));
}

}  // namespace wctgv
