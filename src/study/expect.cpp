#include "study/expect.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/json.hpp"
#include "core/text.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/norm_table.hpp"
#include "run/runner.hpp"
#include "study/spec.hpp"

namespace wctgv::study {
namespace {

using foam::Dictionary;
using json::Json;

// The stability map's thresholds (scripts/wctgv_report/measures.py: KE_DEGRADED, U_DEGRADED):
// a run is degraded past either.
constexpr double kKeDegraded = 0.10;
constexpr double kUDegraded = 0.10;

const std::vector<std::string> kBounds = {"min", "max", "maxAbs"};

std::string list(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// The solver names a spec's runs carry (results' "solver"), with the runner names that run them.
std::map<std::string, std::set<std::string>> solverNames(const Spec& spec) {
  std::map<std::string, std::set<std::string>> names;  // runner -> its solver names
  for (const Case& c : expand(spec))
    for (const run::Runner* r : run::runners())
      if (c.runs(r->name())) names[r->name()].insert(r->solverName(c.scene));
  return names;
}

// A parameter value as the results write it in text: what a selector's value is compared with.
std::string paramText(const Json& v) {
  if (v.is_null()) return "inf";  // summary.json's null: an infinite number (reynolds inf)
  if (v.is_number()) return shortestText(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return v.dump();
}

double numberOr(const Json& j, const char* key, double otherwise = std::nan("")) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : otherwise;
}

std::string stringOr(const Json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

const std::vector<std::string>& measureNames() {
  static const std::vector<std::string> names = {"noiseRatio", "order", "keChange", "error",
                                                 "accurateRuns"};
  return names;
}

std::string toString(Measure m) {
  return measureNames()[static_cast<std::size_t>(m)];
}

std::string Expectation::boundText() const {
  std::string s;
  if (min) s += "min " + shortestText(*min);
  if (max) s += (s.empty() ? "" : ", ") + std::string("max ") + shortestText(*max);
  if (maxAbs) s += (s.empty() ? "" : ", ") + std::string("maxAbs ") + shortestText(*maxAbs);
  return s;
}

bool Expectation::meets(double v) const {
  if (!std::isfinite(v)) return false;
  return (!min || v >= *min) && (!max || v <= *max) && (!maxAbs || std::abs(v) <= *maxAbs);
}

std::vector<Expectation> parseExpectations(const Dictionary& block, const Spec& spec) {
  const auto runners = solverNames(spec);
  std::vector<std::string> solvers;  // what `solver` may name
  for (const auto& [runner, names] : runners) {
    solvers.push_back(runner);
    for (const auto& n : names)
      if (std::find(solvers.begin(), solvers.end(), n) == solvers.end()) solvers.push_back(n);
  }
  std::vector<std::string> sceneKeys;
  for (const auto& e : spec.scene.entries())
    if (e.key != "FoamFile" && e.key != "solver" && !e.dict) sceneKeys.push_back(e.key);
  std::vector<Expectation> out;
  for (const auto& e : block.entries()) {
    if (!e.dict)
      throw InputError(foam::where(block, e) +
                       "expected an expectation NAME { measure ...; min|max|maxAbs ...; }");
    for (const auto& o : out)
      if (o.name == e.key)
        throw InputError(foam::where(block, e) +
                         "a second expectation of this name (the first "
                         "at line " +
                         std::to_string(o.line) + ")");
    const Dictionary& d = *e.dict;
    Expectation x;
    x.name = e.key;
    x.file = block.file();
    x.line = e.line;
    const std::string m = d.word("measure");
    const auto& names = measureNames();
    const auto mi = std::find(names.begin(), names.end(), m);
    if (mi == names.end())
      throw InputError(foam::where(d, d.require("measure")) + "unknown measure '" + m +
                       "'; expected one of: " + list(names));
    x.measure = static_cast<Measure>(mi - names.begin());
    const bool normed = x.measure == Measure::Order || x.measure == Measure::Error;
    Dictionary scene = spec.scene;  // the selectors' values laid over it, to check them
    for (const auto& f : d.entries()) {
      if (f.key == "measure") continue;
      if (f.key == "norm") {
        const std::string n = d.word("norm");
        std::vector<std::string> norms;
        if (x.measure == Measure::Order)
          for (const metrics::Column* c : metrics::studyOrderColumns()) norms.push_back(c->name);
        else if (x.measure == Measure::Error)
          for (const auto& c : metrics::columns())
            if (c.name != "time") norms.push_back(c.name);
        if (!normed) throw InputError(foam::where(d, f) + "measure " + m + " takes no norm");
        if (std::find(norms.begin(), norms.end(), n) == norms.end())
          throw InputError(foam::where(d, f) + "unknown norm '" + n + "' for measure " + m +
                           "; expected one of: " + list(norms));
        x.norm = n;
      } else if (std::find(kBounds.begin(), kBounds.end(), f.key) != kBounds.end()) {
        const double v = d.scalar(f.key);
        if (!std::isfinite(v)) throw InputError(foam::where(d, f) + "expected a finite number");
        (f.key == "min" ? x.min : f.key == "max" ? x.max : x.maxAbs) = v;
      } else if (f.key == "solver") {
        const std::string s = d.word("solver");
        // "sph (lagrangian)": a scheme of a runner the spec has, whose name its scene decides.
        const bool scheme = std::any_of(runners.begin(), runners.end(), [&s](const auto& r) {
          return s.rfind(r.first + " (", 0) == 0 && s.back() == ')';
        });
        if (!scheme && std::find(solvers.begin(), solvers.end(), s) == solvers.end())
          throw InputError(foam::where(d, f) + "no run of the study has solver '" + s +
                           "'; expected one of: " + list(solvers));
        x.where.push_back({"solver", s});
      } else {
        const bool top = std::count(sceneKeys.begin(), sceneKeys.end(), f.key) > 0;
        if (!top && !blockField(f.key).second)
          throw InputError(foam::where(d, f) +
                           "unknown key; expected measure, norm, min, max, maxAbs, solver or a "
                           "scene key (" +
                           list(sceneKeys) + ", or <block>.<key> as in vary)");
        if (f.key == "cells" && x.measure == Measure::Order)
          throw InputError(foam::where(d, f) +
                           "an order is measured across cells: select its "
                           "group by the other keys");
        if (f.key == "initialState" && x.measure == Measure::NoiseRatio)
          throw InputError(foam::where(d, f) +
                           "a noise ratio is of the wc start over the "
                           "classic one: select its pair by the other keys");
        if (f.value.size() != 1 || f.value[0].kind == foam::Token::Kind::Punct)
          throw InputError(foam::where(d, f) + "expected a single value");
        // The value checked as the scene's reader checks it, at this line, and kept as the
        // results write it (64, inf, wc), so that 64.0 selects the runs of 64.
        Dictionary::Entry v = f;
        if (const SceneBlock* b = blockOf(f.key)) {
          v.key = f.key.substr(b->name.size() + 1);
          scene.subDictToChange(b->name).set(v);
        } else {
          scene.set(v);
        }
        const Scene s = foam::sceneFromDict(scene);
        x.where.push_back({f.key, sceneField(f.key)->text(s)});
      }
    }
    if (normed && x.norm.empty())
      throw InputError(foam::where(block, e) + "measure " + m + " needs a norm (e.g. norm U_L2;)");
    if (!x.min && !x.max && !x.maxAbs)
      throw InputError(foam::where(block, e) + "expected a bound: min, max and/or maxAbs");
    if (x.min && x.max && *x.min > *x.max)
      throw InputError(foam::where(d, d.require("min")) + "min " + shortestText(*x.min) +
                       " is above max " + shortestText(*x.max));
    if (x.maxAbs && *x.maxAbs < 0)
      throw InputError(foam::where(d, d.require("maxAbs")) + "expected a value >= 0");
    out.push_back(std::move(x));
  }
  return out;
}

std::vector<Expectation> readExpectFile(const std::string& path, const Spec& spec) {
  if (!fs::exists(path)) throw IoError(path + ": not found (--expect FILE)");
  const Dictionary d = Dictionary::parse(readFile(path), path);
  d.rejectUnknown({"FoamFile", "expect"});
  return parseExpectations(d.subDict("expect"), spec);
}

namespace {

// results.csv's rows of one run, by column, in order of time.
using Series = std::map<std::string, std::vector<double>>;

// RFC 4180 fields of one line (an external command may be quoted, with "" for a quote).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        out.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        out.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else if (c != '\r') {
      out.back() += c;
    }
  }
  return out;
}

double toNumber(const std::string& s) {
  if (s.empty()) return std::nan("");
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  return end && *end == '\0' ? v : std::nan("");
}

std::map<std::pair<std::string, std::string>, Series> readResults(const std::string& path) {
  std::map<std::pair<std::string, std::string>, Series> out;
  if (!fs::exists(path)) return out;
  const std::string text = readFile(path);
  std::vector<std::string> header;
  std::size_t pos = 0;
  long line = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string row = text.substr(pos, nl == std::string::npos ? nl : nl - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    ++line;
    if (row.empty()) continue;
    auto fields = csvFields(row);
    if (header.empty()) {
      header = std::move(fields);
      for (const char* need : {"case", "solver", "time"})
        if (std::find(header.begin(), header.end(), need) == header.end())
          throw InputError(path, 1, std::string("expected a column \"") + need + "\"");
      continue;
    }
    if (fields.size() != header.size())
      throw InputError(path, line,
                       "expected " + std::to_string(header.size()) + " fields, got " +
                           std::to_string(fields.size()));
    std::string c, s;
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == "case") c = fields[i];
      if (header[i] == "solver") s = fields[i];
    }
    Series& series = out[{c, s}];
    for (std::size_t i = 0; i < header.size(); ++i)
      series[header[i]].push_back(toNumber(fields[i]));
  }
  // In order of time, stable, as the report sorts them.
  for (auto& [key, series] : out) {
    const auto& t = series["time"];
    std::vector<std::size_t> order(t.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&t](std::size_t a, std::size_t b) { return t[a] < t[b]; });
    for (auto& [col, v] : series) {
      std::vector<double> sorted(v.size());
      for (std::size_t i = 0; i < order.size(); ++i) sorted[i] = v[order[i]];
      v = std::move(sorted);
    }
  }
  return out;
}

struct RunData {
  Json j;  // summary.json's record
  std::string runner;
  Series series;
  // The acoustic noise as the report takes it (inputs.py): from the history, or from the
  // written times; NaN where there is none.
  double noiseHistory = std::nan(""), noiseWrites = std::nan("");
  bool ok() const { return j.value("status", "") == "ok"; }
  std::string solver() const { return j.value("solver", ""); }
  std::string name() const { return solver() + " " + j.value("case", ""); }
  std::string param(const std::string& key) const {
    const auto p = j.find("params");
    if (p == j.end() || !p->is_object() || !p->contains(key)) return "\x01";  // matches nothing
    return paramText((*p)[key]);
  }
  // The value at the latest time: summary.json's "latest", else results.csv's last row.
  double last(const std::string& column) const {
    const auto l = j.find("latest");
    if (l != j.end() && l->is_object() && l->contains(column))
      return (*l)[column].is_number() ? (*l)[column].get<double>() : std::nan("");
    const auto it = series.find(column);
    return it != series.end() && !it->second.empty() ? it->second.back() : std::nan("");
  }
  bool hasSeries(const std::string& column) const {
    const auto it = series.find(column);
    return it != series.end() && series.count("time") &&
           std::any_of(it->second.begin(), it->second.end(),
                       [](double v) { return std::isfinite(v); });
  }
};

// (ke(latest) / ke(0) - 1, the exact F^2 - 1) as measures.ke_change; NaN where unknown.
std::pair<double, double> keChange(const RunData& r) {
  const double nan = std::nan("");
  if (!r.hasSeries("ke")) return {nan, nan};
  const auto& ke = r.series.at("ke");
  if (ke.empty() || !std::isfinite(ke.front()) || !(ke.front() > 0) || !std::isfinite(ke.back()))
    return {nan, nan};
  double exact = nan;
  if (r.hasSeries("ke_exact")) {
    const auto& e = r.series.at("ke_exact");
    if (std::isfinite(e.front()) && e.front() > 0) exact = e.back() / e.front() - 1;
  }
  return {ke.back() / ke.front() - 1, exact};
}

// As measures.classify: "blown up", "not run", "degraded" or "accurate".
std::string classify(const RunData& r) {
  const std::string status = r.j.value("status", "");
  if (status == "failed") return "blown up";
  if (status != "ok") return "not run";
  const auto [change, exact] = keChange(r);
  if (std::isfinite(change) &&
      std::abs(change - (std::isfinite(exact) ? exact : 0.0)) > kKeDegraded)
    return "degraded";
  const double u = r.last("U_L2rel");
  if (std::isfinite(u) && u > kUDegraded) return "degraded";
  return "accurate";
}

bool selects(const Selector& s, const RunData& r) {
  if (s.key == "solver") {
    const std::string name = r.solver();
    // A runner's name picks all its runs ("sph": both schemes); a solver name its own.
    return name == s.value || r.runner == s.value || name.rfind(s.value + " (", 0) == 0;
  }
  return r.param(s.key) == s.value;
}

bool selectsAll(const Expectation& e, const RunData& r) {
  return std::all_of(e.where.begin(), e.where.end(),
                     [&r](const Selector& s) { return selects(s, r); });
}

std::vector<RunData> readStudy(const std::string& dir, const Spec& spec, Json& summary) {
  const std::string path = dir + "/summary.json";
  if (!fs::exists(path)) throw IoError(path + ": not found; run `wctgv study` first");
  try {
    summary = Json::parse(readFile(path));
  } catch (const Json::parse_error& e) {
    throw InputError(path + ": expected valid JSON (" + e.what() + ")");
  }
  if (!summary.is_object() || !summary.contains("runs") || !summary["runs"].is_array())
    throw InputError(path + ": expected a list \"runs\"");
  std::map<std::pair<std::string, std::string>, std::string> runnerOf;  // (case, solver)
  for (const Case& c : expand(spec))
    for (const run::Runner* r : run::runners())
      if (c.runs(r->name())) runnerOf[{c.name, r->solverName(c.scene)}] = r->name();
  auto results = readResults(dir + "/results.csv");
  std::vector<RunData> runs;
  for (const Json& j : summary["runs"]) {
    if (!j.is_object() || !j.contains("case") || !j.contains("solver") || !j["case"].is_string() ||
        !j["solver"].is_string() || !j.contains("status") || !j["status"].is_string())
      throw InputError(path + ": runs[" + std::to_string(runs.size()) +
                       "]: expected strings \"case\", \"solver\" and \"status\"");
    RunData r;
    r.j = j;
    const auto key = std::make_pair(j["case"].get<std::string>(), j["solver"].get<std::string>());
    const auto it = runnerOf.find(key);
    r.runner = it == runnerOf.end() ? key.second : it->second;
    if (auto s = results.find(key); s != results.end()) r.series = s->second;
    // The errors' summary.json beside errors.csv (inputs.read_errors_summary).
    const std::string errors = stringOr(j, "errorsCsv");
    const std::string errorsSummary =
        errors.empty() ? ""
                       : (fs::path(dir) / fs::path(errors).parent_path() / "summary.json").string();
    if (!errorsSummary.empty() && fs::exists(errorsSummary)) {
      Json s;
      try {
        s = Json::parse(readFile(errorsSummary));
      } catch (const Json::parse_error& e) {
        throw InputError(errorsSummary + ": expected valid JSON (" + e.what() + ")");
      }
      const std::string from = stringOr(s, "acousticNoiseFrom");
      if (from == "history") r.noiseHistory = numberOr(s, "acousticNoise");
      if (s.contains("acousticNoiseSampled") || from == "writes")
        r.noiseWrites = numberOr(s, "acousticNoiseSampled");
    } else {
      r.noiseWrites = numberOr(j, "acousticNoise");  // a study from before the histories
    }
    runs.push_back(std::move(r));
  }
  return runs;
}

std::string fmt(double v) {
  return std::isfinite(v) ? fourDigits(v) : "not measured";
}

}  // namespace

std::vector<CheckResult> checkExpectations(const std::string& studyDir, const Spec& spec,
                                           const std::vector<Expectation>& expectations) {
  if (expectations.empty()) return {};
  Json summary;
  const std::vector<RunData> runs = readStudy(studyDir, spec, summary);
  std::vector<CheckResult> out;
  for (const Expectation& e : expectations) {
    CheckResult c;
    c.expectation = e;
    auto add = [&](const std::string& solver, std::vector<std::string> names, double value,
                   std::string note = "") {
      c.groups.push_back({solver, std::move(names), value, std::move(note), e.meets(value)});
    };
    switch (e.measure) {
      case Measure::Error:
      case Measure::KeChange:
        for (const RunData& r : runs) {
          if (!selectsAll(e, r)) continue;
          if (!r.ok()) {
            add(r.solver(), {r.name()}, std::nan(""), "status " + r.j.value("status", ""));
            continue;
          }
          const double v = e.measure == Measure::Error ? r.last(e.norm) : keChange(r).first;
          add(r.solver(), {r.name()}, v);
        }
        break;
      case Measure::AccurateRuns: {
        std::vector<std::string> order;
        std::map<std::string, std::pair<int, std::vector<std::string>>> by;  // solver: accurate
        for (const RunData& r : runs) {
          if (!selectsAll(e, r)) continue;
          if (!by.count(r.solver())) order.push_back(r.solver());
          auto& g = by[r.solver()];
          g.first += classify(r) == "accurate";
          g.second.push_back(r.name());
        }
        for (const auto& s : order) {
          const auto& [accurate, names] = by[s];
          add(s, names, static_cast<double>(accurate) / static_cast<double>(names.size()),
              std::to_string(accurate) + " of " + std::to_string(names.size()) + " accurate");
        }
        break;
      }
      case Measure::NoiseRatio:
        for (const RunData& w : runs) {
          if (w.param("initialState") != "wc" || !selectsAll(e, w)) continue;
          // Its classic twin: the same solver and every other parameter alike.
          const RunData* cl = nullptr;
          const Json params = w.j.value("params", Json::object());
          for (const RunData& r : runs) {
            if (r.solver() != w.solver() || r.param("initialState") != "classic") continue;
            bool alike = true;
            for (const auto& [k, v] : params.items())
              alike = alike && (k == "initialState" || r.param(k) == paramText(v));
            if (alike) {
              cl = &r;
              break;
            }
          }
          if (!cl) continue;
          const std::vector<std::string> names = {w.name(), cl->name()};
          if (!w.ok() || !cl->ok()) {
            add(w.solver(), names, std::nan(""), "a run of the pair is not ok");
            continue;
          }
          // As findings.noise_pair_values: the histories where both runs have one.
          const bool history = std::isfinite(w.noiseHistory) && std::isfinite(cl->noiseHistory);
          const double nw = history ? w.noiseHistory : w.noiseWrites;
          const double nc = history ? cl->noiseHistory : cl->noiseWrites;
          add(w.solver(), names,
              std::isfinite(nw) && std::isfinite(nc) && nc > 0 ? nw / nc : std::nan(""),
              history ? "from the histories" : "from the written times");
        }
        break;
      case Measure::Order: {
        const Json& orders = summary.contains("orders") ? summary["orders"] : Json::array();
        for (const Json& o : orders) {
          if (!o.is_object() || stringOr(o, "norm") != e.norm) continue;
          const std::string solver = stringOr(o, "solver");
          const Json fixed = o.contains("fixed") && o["fixed"].is_object() ? o["fixed"] : Json();
          std::set<std::string> cells;
          if (o.contains("cells") && o["cells"].is_array())
            for (const Json& n : o["cells"]) cells.insert(paramText(n));
          std::vector<const RunData*> members;
          for (const RunData& r : runs) {
            if (r.solver() != solver || !r.ok() || !cells.count(r.param("cells"))) continue;
            bool alike = true;
            if (fixed.is_object())
              for (const auto& [k, v] : fixed.items()) alike = alike && r.param(k) == paramText(v);
            if (alike) members.push_back(&r);
          }
          if (members.empty() || !selectsAll(e, *members.front())) continue;
          std::vector<std::string> names;
          for (const RunData* m : members) names.push_back(m->name());
          add(solver, names, numberOr(o, "order"));
        }
        break;
      }
    }
    c.passed = !c.groups.empty() && std::all_of(c.groups.begin(), c.groups.end(),
                                                [](const Measured& m) { return m.passed; });
    const std::string what = toString(e.measure) + (e.norm.empty() ? "" : " " + e.norm);
    std::string selectors;
    for (const auto& s : e.where)
      selectors += (selectors.empty() ? "" : ", ") + s.key + " " + s.value;
    if (c.groups.empty()) {
      c.message = what + ": matched no " +
                  (e.measure == Measure::NoiseRatio ? std::string("classic/wc pair")
                   : e.measure == Measure::Order    ? std::string("observed order")
                                                    : std::string("run")) +
                  (selectors.empty() ? "" : " (" + selectors + ")") + "; expected " + e.boundText();
    } else {
      std::string parts;
      int failed = 0;
      for (const Measured& m : c.groups) {
        if (!c.passed && m.passed) continue;
        failed += !m.passed;
        std::string runsText;
        for (const auto& r : m.runs) runsText += (runsText.empty() ? "" : ", ") + r;
        parts += (parts.empty() ? "" : "; ") + fmt(m.value) +
                 (std::isfinite(m.value) || m.note.empty() ? "" : " (" + m.note + ")") + " [" +
                 runsText + "]";
      }
      c.message = what + " = " + parts + (c.passed ? "; within " : "; expected ") + e.boundText() +
                  (c.passed ? ""
                            : " (" + std::to_string(failed) + " of " +
                                  std::to_string(c.groups.size()) + " outside)");
    }
    out.push_back(std::move(c));
  }
  return out;
}

namespace {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char ch : s) {
    switch (ch) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\n':
        out += "&#10;";
        break;
      default:
        // Control characters are not XML; a name or message never needs them.
        out += (static_cast<unsigned char>(ch) < 0x20 && ch != '\t') ? ' ' : ch;
    }
  }
  return out;
}

}  // namespace

std::string junitXml(const std::string& study, const std::vector<CheckResult>& results) {
  const auto failures =
      std::count_if(results.begin(), results.end(), [](const CheckResult& c) { return !c.passed; });
  const std::string counts = " tests=\"" + std::to_string(results.size()) + "\" failures=\"" +
                             std::to_string(failures) + "\" errors=\"0\"";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites name=\"wctgv\"" + counts + ">\n";
  x += "  <testsuite name=\"" + xmlEscape(study) + "\"" + counts + " skipped=\"0\">\n";
  for (const CheckResult& c : results) {
    const Expectation& e = c.expectation;
    x += "    <testcase name=\"" + xmlEscape(e.name) + "\" classname=\"wctgv." + xmlEscape(study) +
         "\" file=\"" + xmlEscape(e.file) + "\" line=\"" + std::to_string(e.line) + "\"";
    if (c.passed) {
      x += ">\n      <system-out>" + xmlEscape(c.message) + "</system-out>\n    </testcase>\n";
    } else {
      x += ">\n      <failure type=\"CheckFailed\" message=\"" + xmlEscape(c.message) + "\">" +
           xmlEscape(e.file + ":" + std::to_string(e.line) + ": " + e.name + ": " + c.message) +
           "</failure>\n    </testcase>\n";
    }
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

std::string checksJson(const std::vector<CheckResult>& results) {
  Json list = Json::array();
  for (const CheckResult& c : results) {
    const Expectation& e = c.expectation;
    Json where = Json::object();
    for (const auto& s : e.where) where[s.key] = s.value;
    Json groups = Json::array();
    for (const Measured& m : c.groups)
      groups.push_back({{"solver", m.solver},
                        {"runs", m.runs},
                        {"value", json::number(m.value)},
                        {"note", m.note},
                        {"passed", m.passed}});
    list.push_back({{"name", e.name},
                    {"file", e.file},
                    {"line", e.line},
                    {"measure", toString(e.measure)},
                    {"norm", e.norm.empty() ? Json(nullptr) : Json(e.norm)},
                    {"where", where},
                    {"min", e.min ? json::number(*e.min) : Json(nullptr)},
                    {"max", e.max ? json::number(*e.max) : Json(nullptr)},
                    {"maxAbs", e.maxAbs ? json::number(*e.maxAbs) : Json(nullptr)},
                    {"bound", e.boundText()},
                    {"passed", c.passed},
                    {"message", c.message},
                    {"groups", groups}});
  }
  return json::dump({{"checks", list}});
}

}  // namespace wctgv::study
