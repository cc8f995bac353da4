#include "study/jobs.hpp"

#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <ostream>
#include <thread>

#include "core/error.hpp"
#include "core/fs.hpp"
#include "core/interrupt.hpp"
#include "core/process.hpp"
#include "core/text.hpp"
#include "run/record.hpp"
#include "study/directory.hpp"

namespace wctgv::study {

std::string Job::command() const {
  std::string s;
  for (const auto& a : argv) s += (s.empty() ? "" : " ") + process::shellQuoted(a);
  return s;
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

int machineCores() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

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

}  // namespace wctgv::study
