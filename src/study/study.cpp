#include "study/study.hpp"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <ostream>
#include <thread>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/json.hpp"
#include "core/process.hpp"
#include "core/text.hpp"
#include "core/time.hpp"
#include "foam/case_reader.hpp"
#include "foam/case_writer.hpp"
#include "foam/scene_dict.hpp"
#include "metrics/convergence.hpp"
#include "metrics/error_table.hpp"
#include "metrics/norm_table.hpp"
#include "study/lock.hpp"

namespace wctgv::study {
namespace {

std::string casesDir(const std::string& dir) {
  return dir + "/cases";
}

int machineCores() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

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

std::string Job::command() const {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + process::shellQuoted(a);
  return s;
}

namespace {

// `dir/name`, or `dir/name.1`, `.2`, ... where that is taken.
fs::path freeName(const fs::path& dir, const std::string& name) {
  fs::path p = dir / name;
  for (int i = 1; fs::exists(p); ++i) p = dir / (name + "." + std::to_string(i));
  return p;
}

void renameOrThrow(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::rename(from, to, ec);
  if (ec) throw IoError(from.string() + ": cannot move to " + to.string() + ": " + ec.message());
}

// Another spec on a study: a case directory is identified by its scene (its wctgvDict's text),
// so each case of the new spec whose scene a directory already has takes that directory with its
// finished runs (renamed where the new spec names it otherwise); the directories of scenes the
// new spec no longer has are removed, or with `keep` moved to DIR/kept/. The cases pass through
// DIR/.previous, so that an adoption stopped half-way is finished by the next one.
void adopt(const std::vector<Case>& cases, const std::string& dir, bool keep, std::ostream& out) {
  const fs::path previous = fs::path(dir) / ".previous";
  std::error_code ec;
  fs::create_directories(previous, ec);
  if (ec) throw IoError(previous.string() + ": cannot create: " + ec.message());
  if (fs::is_directory(casesDir(dir)))
    for (const auto& e : fs::directory_iterator(casesDir(dir)))
      renameOrThrow(e.path(), freeName(previous, e.path().filename().string()));
  std::map<std::string, fs::path> byScene;
  for (const auto& e : fs::directory_iterator(previous))
    if (fs::is_regular_file(foam::sceneDictPath(e.path().string())))
      byScene.emplace(readFile(foam::sceneDictPath(e.path().string())), e.path());
  fs::create_directories(casesDir(dir), ec);
  if (ec) throw IoError(casesDir(dir) + ": cannot create: " + ec.message());
  int reused = 0, dropped = 0;
  for (const Case& c : cases) {
    const auto it = byScene.find(foam::sceneDictText(c.scene));
    if (it == byScene.end()) continue;
    renameOrThrow(it->second, fs::path(casesDir(dir)) / c.name);
    byScene.erase(it);
    ++reused;
  }
  for (const auto& e : fs::directory_iterator(previous)) {
    ++dropped;
    if (keep) {
      fs::create_directories(fs::path(dir) / "kept");
      renameOrThrow(e.path(), freeName(fs::path(dir) / "kept", e.path().filename().string()));
    } else {
      fs::remove_all(e.path());
    }
  }
  fs::remove(previous);
  // What was collected from the other spec's runs; the next collect writes this spec's.
  for (const char* stale : {"results.csv", "summary.json", "jobs.txt"})
    fs::remove(fs::path(dir) / stale);
  out << dir << ": another spec: " << reused << " case(s) of an unchanged scene kept with their "
      << "runs, " << (cases.size() - static_cast<std::size_t>(reused)) << " to make, " << dropped
      << (keep ? " moved to " + dir + "/kept/" : std::string(" removed")) << "\n";
}

// Whether DIR holds nothing but a study's lock (study/lock.hpp).
bool emptyButTheLock(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != kLockFile) return false;
  return true;
}

// --force: everything in DIR but the lock, which the study holding it keeps.
void removeAllButTheLock(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir)) {
    fs::remove(dir, ec);
  } else {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename() != kLockFile) fs::remove_all(e.path(), ec);
  }
  if (ec) throw IoError(dir + ": cannot remove: " + ec.message());
}

}  // namespace

std::vector<Case> prepare(const Spec& spec, const std::string& dir, const StudyOptions& o,
                          std::ostream& out) {
  // Every case's scene is checked before anything is made: a value bad in one combination fails
  // with nothing written.
  std::vector<Case> cases = expand(spec);
  for (const Case& c : cases) foam::requireFewSteps(c.scene, o.allowLong);
  const std::string specCopy = dir + "/study.dict";
  if (fs::exists(specCopy)) {
    if (o.force) {
      removeAllButTheLock(dir);
    } else if (readFile(specCopy) != spec.text) {
      adopt(cases, dir, o.keep, out);
      writeFileAtomic(specCopy, spec.text);  // last: a stopped adoption is made again
    }
  } else if (fs::exists(dir) && !(fs::is_directory(dir) && emptyButTheLock(dir))) {
    if (!o.force)
      throw UsageError(dir + ": exists and is not a study (no study.dict); --force replaces it");
    removeAllButTheLock(dir);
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
    // Staged: a killed init leaves no half case.
    foam::writeCase(path, c.scene, true, o.allowLong);
  }
  return cases;
}

std::vector<Job> pendingJobs(const Spec& spec, const std::vector<Case>& cases,
                             const std::string& dir, const StudyOptions& o) {
  const std::string exe =
      o.executable.empty() ? fs::read_symlink("/proc/self/exe").string() : o.executable;
  run::RunOptions ro;
  ro.settings = spec.settings;
  // The study's own split of the cores, under what the spec says: runs side by side, one thread
  // each by default (processes x threads, each job's slots).
  ro.settings.emplace("threads", std::to_string(o.sphThreads));
  ro.against = spec.against;
  std::vector<Job> jobs;
  for (const Case& c : cases) {
    const std::string path = fs::absolute(casesDir(dir) + "/" + c.name).lexically_normal().string();
    for (const run::Runner* runner : run::runners()) {
      if (!c.runs(runner->name()) || run::readRunRecord(runner->resultsDir(path, c.against)))
        continue;
      std::vector<std::string> argv = {exe, "run-case", path, "--solver", runner->name()};
      for (auto& f : runner->flags(ro)) argv.push_back(std::move(f));
      if (c.against != metrics::Against::Analytic) {
        argv.push_back("--against");
        argv.push_back(metrics::toString(c.against));
      }
      jobs.push_back(
          {path, runner, c.against, runner->slots(ro), std::move(argv), c.scene.endTime});
    }
  }
  return jobs;
}

namespace {

using Clock = std::chrono::steady_clock;

std::string jobLog(const Job& j) {
  return j.casePath + "/log.run-" + j.runner->name();
}

// The simulated (dimensionless) time a running job has reached, -1 when not known yet.
double reachedTime(const Job& j) {
  return j.runner->reachedTime(j.casePath, jobLog(j));
}

std::string duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string((s % 3600) / 60) + " min";
}

}  // namespace

std::optional<double> secondsLeft(const std::vector<RunProgress>& running,
                                  const std::vector<double>& finishedWalls, std::size_t left,
                                  int cores) {
  double remaining = 0, projected = 0;
  int known = 0;
  for (const RunProgress& r : running)
    if (r.reached > 0 && r.endTime > 0) {
      const double total = r.elapsed * r.endTime / std::min(r.reached, r.endTime);
      remaining += std::max(0.0, total - r.elapsed);
      projected += total;
      ++known;
    }
  double mean = 0;
  for (double w : finishedWalls) mean += w / static_cast<double>(finishedWalls.size());
  if (finishedWalls.empty() && known > 0) mean = projected / static_cast<double>(known);
  if (!(mean > 0 || (known > 0 && left == 0))) return std::nullopt;
  const double l = static_cast<double>(left);
  const double inFlight = static_cast<double>(running.size()) + l;
  return (remaining + mean * l) / std::max(1.0, std::min(static_cast<double>(cores), inFlight));
}

int runJobs(const std::vector<Job>& jobs, const StudyOptions& o, std::ostream& out) {
  const int cores = o.cores > 0 ? o.cores : machineCores();
  std::map<pid_t, std::size_t> running;
  std::map<std::size_t, Clock::time_point> started;
  std::vector<double> walls;  // of the finished runs
  int free = cores, failures = 0;
  std::size_t next = 0, done = 0;
  Clock::time_point shown = Clock::now();
  bool drawn = false;
  auto clearLine = [&] {
    if (drawn && o.redraw) *o.progress << "\r\033[K" << std::flush;
    drawn = false;
  };
  // "study: 3 done, 2 running, 3 left; <case> openfoam t = 0.42/1, ...; ETA 1 min 5 s"
  auto showProgress = [&] {
    if (!o.progress) return;
    const auto now = Clock::now();
    const double every = o.progressEvery > 0 ? o.progressEvery : o.redraw ? 1.0 : 10.0;
    if (std::chrono::duration<double>(now - shown).count() < every) return;
    shown = now;
    std::string line = "study: " + std::to_string(done) + " done, " +
                       std::to_string(running.size()) + " running, " +
                       std::to_string(jobs.size() - next) + " left";
    std::vector<RunProgress> progress;
    std::string each;
    for (const auto& [pid, k] : running) {
      const Job& j = jobs[k];
      double t = -1;
      try {
        t = reachedTime(j);
      } catch (const Error&) {  // a log or dictionary being written: next time
      }
      progress.push_back({std::chrono::duration<double>(now - started[k]).count(), t, j.endTime});
      each += (each.empty() ? "; " : ", ") + fs::path(j.casePath).filename().string() + " " +
              j.runner->name() + " t = " + (t < 0 ? std::string("?") : fourDigits(t)) + "/" +
              fourDigits(j.endTime);
    }
    line += each;
    if (const auto eta = secondsLeft(progress, walls, jobs.size() - next, cores))
      line += "; ETA " + duration(*eta);
    if (o.redraw)
      *o.progress << "\r\033[K" << line << std::flush;
    else
      *o.progress << line << "\n" << std::flush;
    drawn = true;
  };
  while (!running.empty() || next < jobs.size()) {
    // A job wider than the machine runs alone rather than never.
    while (next < jobs.size() && (std::min(jobs[next].slots, cores) <= free)) {
      const Job& j = jobs[next];
      running[process::spawn(j.argv, jobLog(j))] = next;
      started[next] = Clock::now();
      free -= std::min(j.slots, cores);
      ++next;
    }
    // Ctrl-C: the runs get it too (in a terminal, or passed on here) and stop between steps
    // without a record, so the study resumes them; no new run starts.
    const auto [pid, status] = process::wait(
        -1,
        [&running] {
          for (const auto& [child, job] : running) ::kill(child, SIGINT);
        },
        showProgress);
    if (interruptSignal()) next = jobs.size();
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t index = it->second;
    const Job& j = jobs[index];
    running.erase(it);
    free += std::min(j.slots, cores);
    ++done;
    walls.push_back(std::chrono::duration<double>(Clock::now() - started[index]).count());
    clearLine();
    const std::string name = fs::path(j.casePath).filename().string();
    out << "[" << done << "/" << jobs.size() << "] " << name << " " << j.runner->name() << ": ";
    const auto record = process::succeeded(status)
                            ? run::readRunRecord(j.runner->resultsDir(j.casePath, j.against))
                            : std::nullopt;
    if (!record) {
      ++failures;
      out << "no result, run-case " << process::describe(status) << " (log: " << jobLog(j) << ")\n";
    } else if (record->ok) {
      out << "ok in " << fourDigits(record->wallSeconds) << " s\n";
    } else {
      out << "failed at t = " << shortestText(record->failedAt) << ": " << record->message << "\n";
    }
    out.flush();
  }
  clearLine();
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
