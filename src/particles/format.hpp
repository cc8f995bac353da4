// The particle file formats, as scene/particle_format.hpp describes them in one table: the scene
// layer names them too (external.state, external.format), and it sits below this one.
#pragma once

#include "scene/particle_format.hpp"
