// Wall and CPU time of a run, of this process (RUSAGE_SELF) or of its finished children
// (RUSAGE_CHILDREN).
#pragma once

#include <sys/resource.h>

#include <chrono>

namespace wctgv::run {

class Stopwatch {
 public:
  explicit Stopwatch(int who) : who_(who), cpu0_(cpuSeconds(who)) {}
  double wall() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  double cpu() const { return cpuSeconds(who_) - cpu0_; }

 private:
  static double cpuSeconds(int who) {
    rusage u{};
    getrusage(who, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  int who_;
  double cpu0_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace wctgv::run
