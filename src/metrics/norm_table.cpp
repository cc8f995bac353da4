#include "metrics/norm_table.hpp"

#include <algorithm>
#include <cmath>

#include "core/text.hpp"

namespace wctgv::metrics {
namespace {

std::vector<Column> makeColumns() {
  std::vector<Column> c;
  c.push_back(
      {"time", "", "time", "dimensionless time", [](const TimeErrors& t) { return t.time; }});
  struct Field {
    const char* name;
    const char* meaning;
    Norms TimeErrors::*norms;
    bool (*present)(const TimeErrors&);
  };
  auto always = [](const TimeErrors&) { return true; };
  const Field fields[] = {
      {"U", "velocity (the error vector's magnitude)", &TimeErrors::U, always},
      {"p", "pressure", &TimeErrors::p, always},
      {"pMeanFree", "pressure with each field's domain mean removed", &TimeErrors::pMeanFree,
       always},
      {"rho", "density (nan when the solver wrote none)", &TimeErrors::rho,
       [](const TimeErrors& t) { return t.hasRho; }},
      {"omega", "vorticity", &TimeErrors::omega, [](const TimeErrors& t) { return t.hasOmega; }},
  };
  struct Kind {
    const char* name;
    const char* meaning;
    double Norms::*value;
  };
  const Kind kinds[] = {
      {"L1", "volume-weighted L1 error of", &Norms::l1},
      {"L2", "volume-weighted L2 error of", &Norms::l2},
      {"Linf", "max error of", &Norms::linf},
      {"L1rel", "L1 error over the exact field's L1 norm, of", &Norms::l1Rel},
      {"L2rel", "L2 error over the exact field's L2 norm, of", &Norms::l2Rel},
      {"Linfrel", "max error over the exact field's max, of", &Norms::linfRel},
  };
  for (const Field& f : fields)
    for (const Kind& k : kinds) {
      const std::string name = std::string(f.name) + "_" + k.name;
      auto norms = f.norms;
      auto present = f.present;
      auto value = k.value;
      c.push_back({name, f.name, k.name, std::string(k.meaning) + " " + f.meaning,
                   [norms, present, value](const TimeErrors& t) {
                     return present(t) ? t.*norms.*value : NAN;
                   }});
    }
  auto scalar = [&c](const char* name, const char* field, const char* kind, const char* meaning,
                     double TimeErrors::*member) {
    c.push_back({name, field, kind, meaning, [member](const TimeErrors& t) { return t.*member; }});
  };
  scalar("ke", "ke", "value", "kinetic energy per unit mass sum(rho u^2/2 V)/sum(rho V)",
         &TimeErrors::ke);
  scalar("ke_exact", "ke", "exact", "the exact kinetic energy F^2/4", &TimeErrors::keExact);
  scalar("ke_relerr", "ke", "relerr", "relative error of the kinetic energy",
         &TimeErrors::keRelError);
  scalar("pCentre", "pCentre", "value", "pressure at (0.5, 0.5)", &TimeErrors::pCentre);
  scalar("pCentre_exact", "pCentre", "exact", "the exact pressure at (0.5, 0.5)",
         &TimeErrors::pCentreExact);
  scalar("pCentre_relerr", "pCentre", "relerr", "relative error of the centre pressure",
         &TimeErrors::pCentreRelError);
  scalar("mass_drift", "mass", "drift", "sum(rho V)/sum(V) - 1", &TimeErrors::massDrift);
  scalar("speed_max", "speed", "max", "peak speed", &TimeErrors::maxSpeed);
  scalar("speed_max_exact", "speed", "exact max", "the exact peak speed F",
         &TimeErrors::maxSpeedExact);
  scalar("speed_L1rel_mean", "speed", "L1rel mean", "L1 speed error over the mean exact speed",
         &TimeErrors::speedL1RelMean);
  scalar("pMeanFree_L1rel_max", "pMeanFree", "L1rel max",
         "L1 mean-free pressure error over max |p_exact|", &TimeErrors::pL1RelMax);
  c.push_back({"pCentre_meanfree_relerr", "pCentre", "meanfree relerr",
               "the centre-pressure error with each field's domain mean removed",
               [](const TimeErrors& t) { return t.pCentreMeanFreeRelError(); }});

  for (const char* n : {"U_L2", "U_Linf", "p_L2", "pMeanFree_L2", "rho_L2", "omega_L2", "ke_relerr",
                        "pCentre_relerr"})
    for (Column& col : c)
      if (col.name == n) col.convergence = true;
  for (const char* n : {"U_L2", "p_L2", "pMeanFree_L2", "omega_L2", "ke_relerr"})
    for (Column& col : c)
      if (col.name == n) col.studyOrder = true;
  for (const char* n :
       {"U_L2", "p_L2", "pMeanFree_L2", "rho_L2", "omega_L2", "ke_relerr", "pCentre_relerr"})
    for (Column& col : c)
      if (col.name == n) col.table = true;
  return c;
}

}  // namespace

const std::vector<Column>& columns() {
  static const std::vector<Column> table = makeColumns();
  return table;
}

const Column* findColumn(const std::string& name) {
  for (const Column& c : columns())
    if (c.name == name) return &c;
  return nullptr;
}

std::vector<const Column*> convergenceColumns() {
  std::vector<const Column*> v;
  for (const Column& c : columns())
    if (c.convergence) v.push_back(&c);
  return v;
}

std::vector<const Column*> studyOrderColumns() {
  std::vector<const Column*> v;
  for (const Column& c : columns())
    if (c.studyOrder) v.push_back(&c);
  return v;
}

std::string timesTable(const std::vector<TimeErrors>& times) {
  std::vector<const Column*> shown;
  for (const Column& c : columns())
    if (c.table) shown.push_back(&c);
  auto pad = [](std::string text, std::size_t width) {
    if (text.size() < width) text.resize(width, ' ');
    return text + "  ";
  };
  // Wide enough for the name and for -1.234e-05.
  auto width = [](const Column* c) { return std::max<std::size_t>(c->name.size(), 10); };
  auto ended = [](std::string line) {
    line.erase(line.find_last_not_of(' ') + 1);
    return line + '\n';
  };
  std::string header = "  " + pad("time", 11);
  for (const Column* c : shown) header += pad(c->name, width(c));
  std::string out = ended(header);
  for (const TimeErrors& t : times) {
    std::string line = "  " + pad(t.timeName, 11);
    for (const Column* c : shown) {
      const double v = c->value(t);
      line += pad(std::isfinite(v) ? scientificText(v) : std::string("-"), width(c));
    }
    out += ended(line);
  }
  return out;
}

}  // namespace wctgv::metrics
