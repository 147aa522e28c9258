// libFuzzer: a scenario's JSON, parsed and validated. Only ScenarioError is a
// clean rejection; the belief limit keeps accepted grids small.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scenario/scenario_error.h"
#include "scenario/scenario_json.h"
#include "scenario/validate.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hublab::ValidationLimits limits;
  limits.memory_bytes = std::uint64_t(64) << 20;
  try {
    const hublab::Scenario sc = hublab::parse_scenario(std::string(reinterpret_cast<const char*>(data), size), limits);
    (void)hublab::scenario_to_json(sc).dump();
  } catch (const hublab::ScenarioError&) {
  }
  return 0;
}
