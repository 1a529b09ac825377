// tests/fuzz/fuzz_scenario.cpp — libFuzzer target: the scenario loader (hil/sim/scenario.cpp with
// yaml_fields.cpp and yaml-cpp) on arbitrary text. It must return a scenario or a ConfigError
// with a place and a field, never throw, crash or hang; a loaded scenario builds a world that
// steps.
// SPDX-License-Identifier: Apache-2.0
#include <string>

#include "hil/sim/scenario.hpp"
#include "hil/sim/world.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16384) {
    return 0;  // scenarios are a few KB; longer inputs only slow the search down
  }
  const std::string text(reinterpret_cast<const char*>(data), size);
  const hil::sim::LoadResult<hil::sim::Scenario> loaded =
      hil::sim::loadScenarioText(text, "fuzz.yaml", PIPENAV_SOURCE_DIR);
  if (!loaded) {
    const hil::sim::ConfigError& e = loaded.error();
    FUZZ_CHECK(e.line() >= 0 && e.column() >= 0);
    FUZZ_CHECK(!e.field().empty() && !e.problem().empty());
    FUZZ_CHECK(std::string(e.what()).rfind("fuzz.yaml:", 0) == 0);
    return 0;
  }
  hil::sim::World world(loaded.value(), 1);
  world.run(10);
  return 0;
}
