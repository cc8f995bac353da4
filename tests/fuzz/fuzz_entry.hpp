// One entry per parser, shared by the libFuzzer targets (clang, WCTGV_FUZZ) and the GCC replay
// test: both run an input through exactly the same code. A wctgv::Error is the expected outcome
// of a bad input and is returned; anything else (another exception, a signal) escapes, which is
// what the fuzzer reports as a crash and the replay test as a failure.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wctgv::fuzz {

enum class Target { FoamFile, Field, Dictionary, Mesh, ParticleCsv, VtkXml, LegacyVtk };

const std::vector<Target>& allTargets();
std::string name(Target target);  // as the folders under tests/fuzz/{corpus,regressions}

struct Rejection {
  int exitCode = 0;
  std::string message;
};

// Empty when the input parsed; the wctgv::Error otherwise.
std::optional<Rejection> run(Target target, const std::uint8_t* data, std::size_t size);

// The name the entry gives the input in messages: a rejection must name it.
std::string fileNameOf(Target target);

}  // namespace wctgv::fuzz
