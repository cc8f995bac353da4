#include "scene/sph_params.hpp"

#include "core/error.hpp"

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

const char* toString(ParticleMotion m) {
  return m == ParticleMotion::Lagrangian ? "lagrangian" : "eulerian";
}

ParticleMotion parseParticleMotion(const std::string& text, const std::string& what) {
  if (text == "lagrangian") return ParticleMotion::Lagrangian;
  if (text == "eulerian") return ParticleMotion::Eulerian;
  throw UsageError(what + ": expected lagrangian or eulerian, got '" + text + "'");
}

const char* toString(FilterOrder o) {
  return o == FilterOrder::Fourth ? "fourth" : "sixth";
}

FilterOrder parseFilterOrder(const std::string& text, const std::string& what) {
  if (text == "fourth") return FilterOrder::Fourth;
  if (text == "sixth") return FilterOrder::Sixth;
  throw UsageError(what + ": expected fourth or sixth, got '" + text + "'");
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

const std::vector<Field<SphParams>>& sphFields() {
  using P = SphParams;
  static const std::vector<Field<P>> table = {
      field::choice(
          "motion", &P::motion, [](ParticleMotion m) { return toString(m); }, parseParticleMotion,
          "lagrangian or eulerian (particles fixed); keys not given take its preset"),
      field::number("delta", &P::delta, "density diffusion coefficient, 0: none",
                    Range::closed(0, 1)),
      field::choice(
          "diffusion", &P::diffusion, [](DensityDiffusion d) { return toString(d); },
          parseDensityDiffusion, "none, molteniColagrossi or antuono"),
      field::choice(
          "continuity", &P::continuity, [](Continuity c) { return toString(c); }, parseContinuity,
          "standard or renormalised divergence"),
      field::number("hOverDx", &P::hOverDx, "smoothing length / particle spacing",
                    Range::closed(1, 4)),
      field::number("courant", &P::courant, "RK4 acoustic Courant number h-based",
                    Range::leftOpen(0, 2)),
      field::onOff("shifting", &P::shifting, "particle shifting (delta-plus-SPH)"),
      field::number("filter", &P::filter,
                    "velocity filter beta U0 h F u, F: filterOrder's operator",
                    Range::closed(0, 1)),
      field::choice(
          "filterOrder", &P::filterOrder, [](FilterOrder o) { return toString(o); },
          parseFilterOrder, "fourth or sixth: the filter's damping ~ k^4 or k^6"),
      field::onOff("deconvolveAdvection", &P::deconvolveAdvection,
                   "ALE velocity gradient of u - a lap u"),
      field::choice(
          "pressureGradient", &P::pressureGradient, [](PressureGradient g) { return toString(g); },
          parsePressureGradient, "symmetric or consistent"),
      field::onOff("deconvolution", &P::deconvolution, "consistent gradient of p~ = p - a lap p"),
      field::onOff("holdVolume", &P::holdVolume, "pin sum(m/rho) to the domain's area"),
      field::number("shiftStrength", &P::shiftStrength, "shifting: du = -S h U0 sum(...)",
                    Range::closed(0, 100)),
      field::number("shiftR", &P::shiftR, "shifting: R of 1 + R (W/W(dx))^n", Range::atLeast(0)),
      field::number("shiftN", &P::shiftN, "shifting: n", Range::above(0)),
      field::number("densityBand", &P::densityBand, "stop when |rho - 1| exceeds it",
                    Range::open(0, 1)),
      field::number("disorder", &P::disorder,
                    "start displaced from the lattice by up to this x dx", Range::closed(0, 0.5)),
      field::integer("seed", &P::seed, "the disordered start's random seed"),
  };
  return table;
}

SphParams sphPreset(ParticleMotion motion) {
  SphParams p;
  p.motion = motion;
  if (motion == ParticleMotion::Lagrangian) {
    // The Eulerian advection's deconvolution has nothing to correct when the particles carry the
    // fields. The filter damps the particle-scale noise of the rearranging lattice (32^2,
    // inviscid, to t = 5: ke -41% without it); taken less the fitted quadratic (laplacian_fit.hpp)
    // it no longer costs the resolved flow its energy (64^2 to t = 10: ke -0.84% / -0.83% at
    // 0.0125 / 0.025), and 0.025 keeps the vortex's symmetric state as long or longer at 48^2 and
    // 80^2 (docs/sph.md). A weaker tensile term trades the headline for the viscous accuracy
    // (session 10, 64^2, Mach 0.1: noise ratio wc/classic 0.28 / 0.30 / 0.36 at R 0.2 / 0.1 /
    // 0.05).
    // The shifting's strength sets how soon the rearranging rows at the compressive hyperbolic
    // points break the mirror symmetry, which the unstable vortex then grows: the field's defect
    // at t = 1 at 64^2 is 8.0e-6 at S 8, 8.2e-5 at 10, 1.4e-4 at 16; to t = 10, U_L2rel 10.7% /
    // 8.1% / 9.2% at 48^2 / 64^2 / 80^2 (19.9% / 14.3% / 11.5% at 16), for a headline ratio of
    // 0.28 against 0.19 at 64^2 (docs/sph.md).
    p.deconvolveAdvection = false;
    p.filter = 0.025;
    p.shiftR = 0.1;
    p.shiftStrength = 8;
  }
  return p;
}

std::string sphKeyIgnored(const std::string& key, ParticleMotion motion) {
  if (motion == ParticleMotion::Eulerian &&
      (key == "shifting" || key == "shiftStrength" || key == "shiftR" || key == "shiftN"))
    return "means nothing for motion eulerian (the particles do not move); remove it, or set "
           "motion lagrangian";
  if (motion == ParticleMotion::Lagrangian && key == "deconvolveAdvection")
    return "means nothing for motion lagrangian (the particles carry the fields, there is no "
           "Eulerian advection to deconvolve); remove it, or set motion eulerian";
  return "";
}

std::string sphScheme(const SphParams& p) {
  return toString(p.motion);
}

void SphParams::validate() const {
  checkRanges(sphFields(), *this, "sph.");
  if (seed < 0)
    throw InvalidParameter("seed", "sph.seed: expected a whole number >= 0, got " +
                                       std::to_string(seed));
}

}  // namespace wctgv
