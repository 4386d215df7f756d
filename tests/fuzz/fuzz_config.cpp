// libFuzzer target: a configuration document plus --set overrides through the app's own
// configuration reading, and for a feasible walk its first frames (config_input.h says how
// an input is framed and what counts as a finding). Built by GAITSCOPE_FUZZ=ON, run by
// scripts/fuzz; see README.md.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "config_input.h"

using namespace gaitscope::params;
using namespace gaitscope::solver;
using namespace gaitscope::analysis;
using namespace gaitscope::io;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const gaitscope::fuzz::ConfigOutcome outcome =
      gaitscope::fuzz::runConfigInput(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!outcome.finding.empty()) {
    std::fprintf(stderr, "fuzz_config finding: %s\n", outcome.finding.c_str());
    std::abort();
  }
  return 0; // an exception other than the two expected ones is uncaught: a crash
}
