// The exact solution the particle solver is measured against: the scene's, with the particle
// solver's own viscous term nu lap u (form D of the WC-TGV), whatever the scene's mesh solver.
#pragma once

#include "analytic/wctgv_solution.hpp"
#include "scene/scene.hpp"

namespace wctgv::sph {

inline analytic::Parameters solutionParameters(const Scene& scene) {
  return analytic::Parameters{scene.scales.eps(), scene.scales.nu(), analytic::ViscousForm::D,
                              scene.initialState};
}

}  // namespace wctgv::sph
