// libFuzzer target: scripts/fuzz builds it with clang (WCTGV_FUZZ=ON) and runs it.
#include "fuzz_entry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  wctgv::fuzz::run(wctgv::fuzz::Target::LegacyVtk, data, size);
  return 0;
}
