#include "scene/external_params.hpp"

#include <algorithm>
#include <cctype>

#include "core/error.hpp"
#include "scene/particle_format.hpp"

namespace wctgv {

const std::vector<Field<ExternalParams>>& externalFields() {
  using P = ExternalParams;
  static const std::vector<Field<P>> table = {
      field::text("label", &P::label, "the solver name its results carry"),
      field::text("command", &P::command, "shell command; {state}, {output}, ... (docs/external.md)"),
      field::text("state", &P::state,
                  "initial state handed to it: " +
                      particles::formatNames(particles::isWrittenParticles, " or ")),
      field::text("format", &P::format,
                  "what it writes: auto, " + particles::formatNames(particles::isRead)),
      field::text("fields", &P::fields, "its names of x, y, u, v, p, rho, mass: u=Vel.x,..."),
      field::onOff("dimensional", &P::dimensional, "state and output in the scene's units"),
  };
  return table;
}

void ExternalParams::validate() const {
  // The label names a results column and a report legend, and is a case directory's part.
  const bool safe = !label.empty() && std::all_of(label.begin(), label.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
  });
  if (!safe)
    throw InvalidParameter("label", "external.label: expected letters, digits, '-', '_' or '.', got '" +
                                        label + "'");
  const auto given = [](const std::string& name, bool (*keep)(const particles::FormatInfo&)) {
    for (const particles::FormatInfo& f : particles::formats())
      if (name == f.name) return keep(f);
    return false;
  };
  if (!given(state, particles::isWrittenParticles))
    throw InvalidParameter(
        "state", "external.state: expected " +
                     particles::formatNames(particles::isWrittenParticles, " or ") + ", got '" +
                     state + "'");
  if (format != "auto" && !given(format, particles::isRead))
    throw InvalidParameter("format", "external.format: expected auto, " +
                                         particles::formatNames(particles::isRead) + ", got '" +
                                         format + "'");
}

}  // namespace wctgv
