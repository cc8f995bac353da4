// The one error tree of the toolkit. Every failure a user can cause or meet is one of these; the
// executable's main maps each to its exit code (as CLI11 does with its ParseError family), so a
// script driving wctgv can tell a bad flag from a bad file from a numerical blow-up.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

namespace wctgv {

enum class ExitCode : int {
  Success = 0,
  Usage = 2,      // a flag or parameter value out of range
  Input = 3,      // a file's content is not what was expected
  Io = 4,         // a file or directory cannot be read, written or created
  Numerical = 5,  // NaN/Inf or runaway growth in a computed field
  External = 6,   // an external program (OpenFOAM) failed
  Check = 7,      // a verification check was not met (--require-order, a study's expect block)
  // SIGINT or SIGTERM: stopped between two steps, what was written is complete (the shell's
  // 128 + SIGINT, so a script sees the usual "interrupted" status).
  Interrupted = 130,
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const noexcept { return code_; }
  int exitCode() const noexcept { return static_cast<int>(code_); }

 private:
  ExitCode code_;
};

// A parameter the user gave is outside its valid range: name the parameter and what is valid.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(ExitCode::Usage, message) {}
};

// One named parameter out of range. `key` is its name in system/wctgvDict, so a reader can point
// at the entry's line; the message names it as the command-line flag does.
class InvalidParameter : public UsageError {
 public:
  InvalidParameter(std::string key, const std::string& message)
      : UsageError(message), key_(std::move(key)) {}
  const std::string& key() const noexcept { return key_; }

 private:
  std::string key_;
};

// A file was read but its content is wrong: "FILE:LINE: what was expected, what was found".
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(ExitCode::Input, message) {}
  InputError(const std::string& file, long line, const std::string& message)
      : Error(ExitCode::Input, file + ":" + std::to_string(line) + ": " + message) {}
};

class IoError : public Error {
 public:
  explicit IoError(const std::string& message) : Error(ExitCode::Io, message) {}
};

// A computed field blew up. `time` (dimensionless) is when, where the computing code knows it:
// a stability study records it as the time of blow-up.
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& message, double time = std::nan(""))
      : Error(ExitCode::Numerical, message), time_(time) {}
  double time() const noexcept { return time_; }

 private:
  double time_;
};

class ExternalError : public Error {
 public:
  explicit ExternalError(const std::string& message) : Error(ExitCode::External, message) {}
};

// A stop asked for by SIGINT/SIGTERM (core/interrupt.hpp), raised where the work can stop cleanly.
class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& message) : Error(ExitCode::Interrupted, message) {}
};

// A verification check was not met (--require-order, `wctgv report` on an expect block): the
// measured value and the bound.
class CheckFailed : public Error {
 public:
  explicit CheckFailed(const std::string& message) : Error(ExitCode::Check, message) {}
};

}  // namespace wctgv

// Invariants of the code itself (not of user input): checked in debug builds only, as MFEM's
// MFEM_ASSERT. User input is always checked and reported through the Error tree above.
#ifdef NDEBUG
#define WCTGV_ASSERT(cond, msg) ((void)0)
#else
#define WCTGV_ASSERT(cond, msg)                                                                   \
  do {                                                                                            \
    if (!(cond)) {                                                                                \
      std::fprintf(stderr, "%s:%d: assertion '%s' failed: %s\n", __FILE__, __LINE__, #cond, msg); \
      std::abort();                                                                               \
    }                                                                                             \
  } while (0)
#endif
