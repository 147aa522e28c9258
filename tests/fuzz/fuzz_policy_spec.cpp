// libFuzzer: a policy specification, parsed, then built for the fruit preset
// (every option read and checked). Only ScenarioError is a clean rejection.
#include <cstddef>
#include <cstdint>
#include <string>

#include "registry/policy_registry.h"
#include "scenario/presets.h"
#include "scenario/scenario_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const hublab::Scenario fruit = hublab::load_preset("fruit");
  try {
    const hublab::PolicyFactory factory(hublab::parse_policy_spec(std::string(reinterpret_cast<const char*>(data), size)), fruit);
    (void)factory.selection();
  } catch (const hublab::ScenarioError&) {
  }
  return 0;
}
