#include "study/results.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <ostream>

#include "core/fs.hpp"
#include "core/json.hpp"
#include "core/text.hpp"
#include "metrics/convergence.hpp"
#include "metrics/error_table.hpp"
#include "metrics/norm_table.hpp"
#include "run/record.hpp"
#include "run/runner.hpp"
#include "study/directory.hpp"

namespace wctgv::study {
namespace {

// A scene parameter as results carry it: text for the CSV, a JSON value for the summary.
struct Param {
  std::string key, text;
  json::Json json;
};

// The scene's parameters under their wctgvDict keys (sph.<key> inside the sph block), so results
// carry every parameter under the name a spec varies it by. `solver` is left out: the run's own
// solver column names it.
std::vector<Param> paramsOf(const Scene& s) {
  std::vector<Param> p;
  auto add = [&p](const std::string& key, const auto& f, const auto& set) {
    const bool number = f.kind == FieldKind::Number || f.kind == FieldKind::Integer;
    p.push_back({key, f.text(set), number ? json::number(f.number(set)) : json::Json(f.text(set))});
  };
  for (const auto& f : sceneFields())
    if (f.key != "solver") add(f.key, f, s);
  for (const auto& block : sceneBlocks())
    for (const auto& f : block.fields) add(block.name + "." + f.key, f, s);
  return p;
}

struct Run {
  const Case* c;
  const run::Runner* runner;
  std::string solver;  // the name results carry
  std::string status;  // ok, failed, missing
  run::RunRecord record;
  metrics::ErrorTable errors;
  bool history = false;  // centre.csv beside errors.csv: the centre pressure at every step
};

// Every run the cases call for, with its record and errors.csv where it has finished.
std::vector<Run> readRuns(const std::vector<Case>& cases, const std::string& dir) {
  std::vector<Run> runs;
  for (const Case& c : cases) {
    const std::string path = casesDir(dir) + "/" + c.name;
    for (const run::Runner* runner : run::runners()) {
      if (!c.runs(runner->name())) continue;
      Run r{&c, runner, runner->solverName(c.scene), "missing", {}, {}};
      if (const auto rec = run::readRunRecord(runner->resultsDir(path, c.against))) {
        r.record = *rec;
        r.status = rec->ok ? "ok" : "failed";
        r.errors = metrics::readErrorTable(runner->resultsDir(path, c.against) + "/errors.csv");
        r.history = fs::is_regular_file(runner->resultsDir(path, c.against) + "/centre.csv");
      }
      runs.push_back(std::move(r));
    }
  }

  return runs;
}

// A value as RFC 4180 writes it: quoted when it holds a comma or a quote (an external command).
std::string csvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// results.csv: every run's every time, with its parameters.
std::string resultsCsv(const std::vector<Run>& runs) {
  const auto paramKeys = paramsOf(Scene{});
  std::vector<std::string> errorColumns;
  for (const auto& r : runs)
    if (!r.errors.columns.empty()) errorColumns = r.errors.columns;
  std::string csv = "case,solver,status,wall_s,cpu_s";
  for (const auto& p : paramKeys) csv += "," + p.key;
  for (const auto& c : errorColumns) csv += "," + c;
  csv += "\n";
  for (const auto& r : runs) {
    std::string prefix = r.c->name + "," + r.solver + "," + r.status + "," +
                         shortestText(r.record.wallSeconds) + "," +
                         shortestText(r.record.cpuSeconds);
    for (const auto& p : paramsOf(r.c->scene)) prefix += "," + csvField(p.text);
    for (std::size_t i = 0; i < r.errors.rows.size(); ++i) {
      csv += prefix;
      for (const auto& c : errorColumns) {
        const double v = r.errors.at(i, c);
        csv += "," + (std::isfinite(v) ? shortestText(v) : std::string("nan"));
      }
      csv += "\n";
    }
  }
  return csv;
}

// Observed orders, as JSON objects: runs of one solver alike in all but cells, all at the same
// final time. Prints a line per group.
json::Json ordersJson(const std::vector<Run>& runs, std::ostream& out) {
  std::map<std::string, std::vector<const Run*>> groups;
  for (const auto& r : runs) {
    if (r.status != "ok" || r.errors.rows.empty()) continue;
    std::string key = r.solver;
    for (const auto& [k, v] : r.c->varied)
      if (k != "cells") key += "|" + k + "=" + v;
    groups[key].push_back(&r);
  }
  json::Json orders = json::Json::array();
  for (const auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    const auto norms = metrics::studyOrderColumns();
    std::vector<metrics::MeshErrors> meshes;
    bool distinctCells = false;
    for (const Run* m : members) {
      metrics::MeshErrors e{m->c->scene.cells, m->record.reachedTime, {}};
      for (const metrics::Column* norm : norms) e.errors.push_back(m->errors.latest(norm->name));
      meshes.push_back(std::move(e));
      distinctCells = distinctCells || m->c->scene.cells != members[0]->c->scene.cells;
    }
    if (metrics::atAnotherTime(meshes) || !distinctCells) continue;
    json::Json fixed = json::Json::object();
    std::string fixedText;
    const auto params = paramsOf(members[0]->c->scene);
    for (const auto& [k, v] : members[0]->c->varied)
      if (k != "cells") {
        const auto it = std::find_if(params.begin(), params.end(),
                                     [&k = k](const Param& p) { return p.key == k; });
        fixed[k] = it == params.end() ? json::Json(v) : it->json;
        fixedText +=
            (fixedText.empty() ? "" : ", ") + json::Json(k).dump() + ": " + fixed[k].dump();
      }
    std::string line;
    for (const metrics::NormOrder& q : metrics::observedOrders(meshes, norms)) {
      if (!std::isfinite(q.order)) continue;
      json::Json cells = json::Json::array(), errors = json::Json::array();
      for (std::size_t k = 0; k < members.size(); ++k) {
        cells.push_back(members[k]->c->scene.cells);
        errors.push_back(json::number(q.errors[k]));
      }
      orders.push_back({{"solver", members[0]->solver},
                        {"fixed", fixed},
                        {"norm", q.norm->name},
                        {"order", json::number(q.order)},
                        {"cells", cells},
                        {"errors", errors}});
      line += std::string(line.empty() ? "" : ", ") + q.norm->name + " " +
              shortestText(std::round(q.order * 100) / 100);
    }
    if (!line.empty())
      out << "orders (" << members[0]->solver << (fixedText.empty() ? "" : ", ") << fixedText
          << "): " << line << "\n";
  }
  return orders;
}

std::string summaryJson(const Spec& spec, const std::string& command, const std::vector<Run>& runs,
                        const json::Json& orders) {
  json::Json s;
  s["study"] = spec.name;
  s["title"] = spec.title;
  s["command"] = command;
  s["figures"] = spec.figures;
  s["against"] = metrics::toString(spec.against);
  json::Json vary = json::Json::array();
  for (const auto& a : spec.vary) vary.push_back(a.key);
  s["vary"] = vary;
  // The norms whose orders are given, for the report to draw without a list of its own.
  json::Json norms = json::Json::array();
  for (const metrics::Column* c : metrics::studyOrderColumns())
    norms.push_back(
        {{"name", c->name}, {"field", c->field}, {"kind", c->kind}, {"meaning", c->meaning}});
  s["orderNorms"] = norms;
  json::Json list = json::Json::array();
  for (const Run& r : runs) {
    const run::RunRecord& rec = r.record;
    json::Json j;
    j["case"] = r.c->name;
    j["dir"] = "cases/" + r.c->name;
    j["solver"] = r.solver;
    j["status"] = r.status;
    j["message"] = rec.message;
    j["failedAt"] = json::number(r.status == "failed" ? rec.failedAt : std::nan(""));
    j["reachedTime"] = json::number(rec.reachedTime);
    j["wall_s"] = json::number(r.status == "missing" ? std::nan("") : rec.wallSeconds);
    j["cpu_s"] = json::number(r.status == "missing" ? std::nan("") : rec.cpuSeconds);
    j["acousticNoise"] = json::number(rec.acousticNoise);
    j["acousticNoiseMeanFree"] = json::number(rec.acousticNoiseMeanFree);
    json::Json params = json::Json::object();
    for (const auto& p : paramsOf(r.c->scene)) params[p.key] = p.json;
    j["params"] = params;
    // The parameters its solver reads: the report leaves the others out of the run's labels.
    json::Json reads = json::Json::array();
    for (const auto& p : paramsOf(r.c->scene))
      if (r.runner->reads(p.key)) reads.push_back(p.key);
    j["reads"] = reads;
    const std::string results = r.runner->resultsDir("cases/" + r.c->name, r.c->against);
    j["errorsCsv"] = results + "/errors.csv";
    // null without a history, so that every run has the same keys
    j["centreCsv"] = r.history ? json::Json(results + "/centre.csv") : json::Json(nullptr);
    if (r.errors.rows.empty()) {
      j["latest"] = nullptr;
    } else {
      json::Json latest = json::Json::object();
      for (std::size_t i = 0; i < r.errors.columns.size(); ++i)
        latest[r.errors.columns[i]] = json::number(r.errors.rows.back()[i]);
      j["latest"] = latest;
    }
    list.push_back(j);
  }
  s["runs"] = list;
  s["orders"] = orders;
  return json::dump(s);
}

}  // namespace

void collect(const Spec& spec, const std::vector<Case>& cases, const std::string& dir,
             const std::string& command, std::ostream& out) {
  const std::vector<Run> runs = readRuns(cases, dir);
  writeFileAtomic(dir + "/results.csv", resultsCsv(runs));
  writeFileAtomic(dir + "/summary.json", summaryJson(spec, command, runs, ordersJson(runs, out)));
  int ok = 0, failed = 0, missing = 0;
  for (const auto& r : runs) (r.status == "ok" ? ok : r.status == "failed" ? failed : missing)++;
  out << dir << ": " << runs.size() << " runs (" << ok << " ok, " << failed << " failed, "
      << missing << " not run) -> " << dir << "/results.csv, " << dir << "/summary.json\n";
}

}  // namespace wctgv::study
