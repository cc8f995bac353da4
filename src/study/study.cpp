#include "study/study.hpp"

#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <ostream>
#include <thread>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/json.hpp"
#include "core/text.hpp"
#include "foam/case_writer.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/convergence.hpp"
#include "study/process.hpp"

namespace wctgv::study {
namespace {

std::string casesDir(const std::string& dir) {
  return dir + "/cases";
}

int machineCores() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::string shellQuote(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                        "0123456789_./-+=:,") == std::string::npos)
    return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// A scene parameter as results carry it: text for the CSV, a JSON value for the summary.
struct Param {
  std::string key, text, json;
};

// The scene as its wctgvDict spells it (sph.<key> inside the sph block), so results carry every
// parameter under the name a spec varies it by, and no second list of keys exists. `solver` is
// left out: the run's own solver column names it.
std::vector<Param> paramsOf(const Scene& s) {
  const foam::Dictionary d = foam::Dictionary::parse(foam::sceneDictText(s), "wctgvDict");
  std::vector<Param> p;
  auto add = [&p](const std::string& key, const foam::Token& t) {
    if (t.kind == foam::Token::Kind::Number)
      p.push_back({key, t.text, std::isfinite(t.number) ? t.text : "null"});  // inf: inviscid
    else
      p.push_back({key, t.text, json::quote(t.text)});
  };
  for (const auto& e : d.entries()) {
    if (e.key == "FoamFile" || e.key == "solver") continue;
    if (e.dict)
      for (const auto& se : e.dict->entries()) add(e.key + "." + se.key, se.value.at(0));
    else
      add(e.key, e.value.at(0));
  }
  return p;
}

// errors.csv as written by metrics/error_table: a header, then numbers ("nan" included).
struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& column) const {
    const auto it = std::find(columns.begin(), columns.end(), column);
    return it == columns.end() ? std::nan("")
                               : rows[row][static_cast<std::size_t>(it - columns.begin())];
  }
};

Table readErrorsCsv(const std::string& path) {
  Table t;
  if (!fs::exists(path)) return t;
  const std::string text = readFile(path);
  std::size_t pos = 0;
  long line = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string row = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    if (row.empty()) continue;
    std::vector<std::string> cells;
    for (std::size_t a = 0;;) {
      const std::size_t b = row.find(',', a);
      cells.push_back(row.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    if (t.columns.empty()) {
      t.columns = cells;
      continue;
    }
    if (cells.size() != t.columns.size())
      throw InputError(path, line,
                       "expected " + std::to_string(t.columns.size()) + " values, got " +
                           std::to_string(cells.size()));
    std::vector<double> values;
    for (const auto& c : cells) {
      char* stop = nullptr;
      values.push_back(std::strtod(c.c_str(), &stop));
      if (c.empty() || *stop != '\0')
        throw InputError(path, line, "expected a number, got '" + c + "'");
    }
    t.rows.push_back(std::move(values));
  }
  return t;
}

struct Run {
  const Case* c;
  SolverKind kind;
  std::string solver;  // the name results carry
  std::string status;  // ok, failed, missing
  RunRecord record;
  Table errors;
};

const char* orderNorms[] = {"U_L2", "p_L2", "pMeanFree_L2", "omega_L2", "ke_relerr"};

// Every run the cases call for, with its record and errors.csv where it has finished.
std::vector<Run> readRuns(const std::vector<Case>& cases, const std::string& dir) {
  std::vector<Run> runs;
  for (const Case& c : cases) {
    const std::string path = casesDir(dir) + "/" + c.name;
    for (SolverKind kind : {SolverKind::Openfoam, SolverKind::Sph}) {
      if (!(kind == SolverKind::Openfoam ? c.openfoam : c.sph)) continue;
      Run r{&c, kind, solverName(c.scene, kind), "missing", {}, {}};
      if (const auto rec = readRunRecord(path, kind)) {
        r.record = *rec;
        r.status = rec->ok ? "ok" : "failed";
        r.errors = readErrorsCsv(resultsDir(path, kind) + "/errors.csv");
      }
      runs.push_back(std::move(r));
    }
  }

  return runs;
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
    for (const auto& p : paramsOf(r.c->scene)) prefix += "," + p.text;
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
std::string ordersJson(const std::vector<Run>& runs, std::ostream& out) {
  std::map<std::string, std::vector<const Run*>> groups;
  for (const auto& r : runs) {
    if (r.status != "ok" || r.errors.rows.empty()) continue;
    std::string key = r.solver;
    for (const auto& [k, v] : r.c->varied)
      if (k != "cells") key += "|" + k + "=" + v;
    groups[key].push_back(&r);
  }
  std::string orders;
  for (const auto& [key, members] : groups) {
    if (members.size() < 2) continue;
    const double t = members[0]->record.reachedTime;
    bool sameTime = true, distinctCells = false;
    for (const Run* m : members) {
      sameTime = sameTime && std::abs(m->record.reachedTime - t) <= 1e-9 * std::max(1.0, t);
      distinctCells = distinctCells || m->c->scene.cells != members[0]->c->scene.cells;
    }
    if (!sameTime || !distinctCells) continue;
    std::string fixed;
    for (const auto& [k, v] : members[0]->c->varied)
      if (k != "cells") {
        const auto params = paramsOf(members[0]->c->scene);
        const auto it = std::find_if(params.begin(), params.end(),
                                     [&k = k](const Param& p) { return p.key == k; });
        fixed += (fixed.empty() ? "" : ", ") + json::quote(k) + ": " +
                 (it == params.end() ? json::quote(v) : it->json);
      }
    std::string line;
    for (const char* norm : orderNorms) {
      std::vector<double> h, e;
      std::string cellsList, errorsList;
      for (const Run* m : members) {
        const double v = std::abs(m->errors.at(m->errors.rows.size() - 1, norm));
        h.push_back(1.0 / m->c->scene.cells);
        e.push_back(v);
        cellsList += (cellsList.empty() ? "" : ", ") + std::to_string(m->c->scene.cells);
        errorsList += (errorsList.empty() ? "" : ", ") + json::number(v);
      }
      if (std::any_of(e.begin(), e.end(), [](double v) { return !(v > 0) || !std::isfinite(v); }))
        continue;
      const double q = metrics::observedOrder(h, e);
      orders += std::string(orders.empty() ? "" : ",\n") +
                "    {\"solver\": " + json::quote(members[0]->solver) + ", \"fixed\": {" + fixed +
                "}, \"norm\": " + json::quote(norm) + ", \"order\": " + json::number(q) +
                ", \"cells\": [" + cellsList + "], \"errors\": [" + errorsList + "]}";
      line += std::string(line.empty() ? "" : ", ") + norm + " " +
              shortestText(std::round(q * 100) / 100);
    }
    if (!line.empty())
      out << "orders (" << members[0]->solver << (fixed.empty() ? "" : ", ") << fixed
          << "): " << line << "\n";
  }

  return orders;
}

std::string summaryJson(const Spec& spec, const std::string& command, const std::vector<Run>& runs,
                        const std::string& orders) {
  std::string s = "{\n  \"study\": " + json::quote(spec.name) +
                  ",\n  \"title\": " + json::quote(spec.title) +
                  ",\n  \"command\": " + json::quote(command) + ",\n  \"figures\": [";
  for (std::size_t i = 0; i < spec.figures.size(); ++i)
    s += (i ? ", " : "") + json::quote(spec.figures[i]);
  s += "],\n  \"vary\": [";
  for (std::size_t i = 0; i < spec.vary.size(); ++i)
    s += (i ? ", " : "") + json::quote(spec.vary[i].key);
  s += "],\n  \"runs\": [\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    const RunRecord& rec = r.record;
    s += "    {\"case\": " + json::quote(r.c->name) +
         ", \"dir\": " + json::quote("cases/" + r.c->name) +
         ", \"solver\": " + json::quote(r.solver) + ", \"status\": " + json::quote(r.status) +
         ", \"message\": " + json::quote(rec.message) +
         ", \"failedAt\": " + json::number(r.status == "failed" ? rec.failedAt : std::nan("")) +
         ", \"reachedTime\": " + json::number(rec.reachedTime) +
         ", \"wall_s\": " + json::number(r.status == "missing" ? std::nan("") : rec.wallSeconds) +
         ", \"cpu_s\": " + json::number(r.status == "missing" ? std::nan("") : rec.cpuSeconds) +
         ", \"acousticNoise\": " + json::number(rec.acousticNoise) +
         ", \"acousticNoiseMeanFree\": " + json::number(rec.acousticNoiseMeanFree) +
         ",\n     \"params\": {";
    const auto params = paramsOf(r.c->scene);
    for (std::size_t i = 0; i < params.size(); ++i)
      s += (i ? ", " : "") + json::quote(params[i].key) + ": " + params[i].json;
    s += "},\n     \"errorsCsv\": " +
         json::quote(resultsDir("cases/" + r.c->name, r.kind) + "/errors.csv") +
         ",\n     \"latest\": ";
    if (r.errors.rows.empty()) {
      s += "null";
    } else {
      s += "{";
      for (std::size_t i = 0; i < r.errors.columns.size(); ++i)
        s += (i ? ", " : "") + json::quote(r.errors.columns[i]) + ": " +
             json::number(r.errors.rows.back()[i]);
      s += "}";
    }
    s += "}" + std::string(k + 1 < runs.size() ? "," : "") + "\n";
  }
  s += "  ],\n  \"orders\": [\n" + orders + "\n  ]\n}\n";
  return s;
}

}  // namespace

std::string Job::command() const {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + shellQuote(a);
  return s;
}

std::vector<Case> prepare(const Spec& spec, const std::string& dir, const StudyOptions& o) {
  // Every case's scene is checked before anything is made: a value bad in one combination fails
  // with nothing written.
  std::vector<Case> cases = expand(spec);
  const std::string specCopy = dir + "/study.dict";
  if (fs::exists(specCopy)) {
    if (readFile(specCopy) != spec.text) {
      if (!o.force)
        throw UsageError(specCopy + ": this study was made from another spec; --force replaces " +
                         dir);
      fs::remove_all(dir);
    }
  } else if (fs::exists(dir) && !fs::is_empty(dir)) {
    if (!o.force)
      throw UsageError(dir + ": exists and is not a study (no study.dict); --force replaces it");
    fs::remove_all(dir);
  }
  std::error_code ec;
  fs::create_directories(casesDir(dir), ec);
  if (ec) throw IoError(casesDir(dir) + ": cannot create: " + ec.message());
  if (!fs::exists(specCopy)) writeFileAtomic(specCopy, spec.text);
  for (const Case& c : cases) {
    const std::string path = casesDir(dir) + "/" + c.name;
    if (fs::exists(foam::sceneDictPath(path))) {
      if (readFile(foam::sceneDictPath(path)) != foam::sceneDictText(c.scene))
        throw InputError(foam::sceneDictPath(path) +
                         ": differs from the scene the spec gives this case; --force starts over");
      continue;
    }
    foam::writeCase(path, c.scene, true);  // staged: a killed init leaves no half case
  }
  return cases;
}

std::vector<Job> pendingJobs(const Spec& spec, const std::vector<Case>& cases,
                             const std::string& dir, const StudyOptions& o) {
  const std::string exe =
      o.executable.empty() ? fs::read_symlink("/proc/self/exe").string() : o.executable;
  std::vector<Job> jobs;
  for (const Case& c : cases) {
    const std::string path = fs::absolute(casesDir(dir) + "/" + c.name).lexically_normal().string();
    if (c.openfoam && !readRunRecord(path, SolverKind::Openfoam))
      jobs.push_back({path,
                      SolverKind::Openfoam,
                      spec.processes,
                      {exe, "run-case", path, "--solver", "openfoam", "--processes",
                       std::to_string(spec.processes)}});
    if (c.sph && !readRunRecord(path, SolverKind::Sph))
      jobs.push_back(
          {path,
           SolverKind::Sph,
           o.sphThreads,
           {exe, "run-case", path, "--solver", "sph", "--threads", std::to_string(o.sphThreads)}});
  }
  return jobs;
}

int runJobs(const std::vector<Job>& jobs, const StudyOptions& o, std::ostream& out) {
  const int cores = o.cores > 0 ? o.cores : machineCores();
  std::map<pid_t, std::size_t> running;
  int free = cores, failures = 0;
  std::size_t next = 0, done = 0;
  while (!running.empty() || next < jobs.size()) {
    // A job wider than the machine runs alone rather than never.
    while (next < jobs.size() && (std::min(jobs[next].slots, cores) <= free)) {
      const Job& j = jobs[next];
      running[spawn(j.argv, j.casePath + "/log.run-" + toString(j.kind))] = next;
      free -= std::min(j.slots, cores);
      ++next;
    }
    // Ctrl-C: the runs get it too (in a terminal, or passed on here) and stop between steps
    // without a record, so the study resumes them; no new run starts.
    const auto [pid, status] = wait(-1, [&running] {
      for (const auto& [child, job] : running) ::kill(child, SIGINT);
    });
    if (interruptSignal()) next = jobs.size();
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const Job& j = jobs[it->second];
    running.erase(it);
    free += std::min(j.slots, cores);
    ++done;
    const std::string name = fs::path(j.casePath).filename().string();
    out << "[" << done << "/" << jobs.size() << "] " << name << " " << toString(j.kind) << ": ";
    const auto record = succeeded(status) ? readRunRecord(j.casePath, j.kind) : std::nullopt;
    if (!record) {
      ++failures;
      out << "no result, run-case " << describe(status) << " (log: " << j.casePath << "/log.run-"
          << toString(j.kind) << ")\n";
    } else if (record->ok) {
      out << "ok in " << shortestText(std::round(record->wallSeconds * 100) / 100) << " s\n";
    } else {
      out << "failed at t = " << shortestText(record->failedAt) << ": " << record->message << "\n";
    }
    out.flush();
  }
  throwIfInterrupted("study");
  return failures;
}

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
