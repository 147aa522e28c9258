// libFuzzer: the WebAssembly module's entry points through their C++ side
// (core/api): a session's JSON config opened and stepped 3 times, and the
// catalog's scenario check, which must never throw. A config rejects with
// ScenarioError; a valid one must step.
#include <cstddef>
#include <cstdint>
#include <string>

#include "api/catalog.h"
#include "api/episode_session.h"
#include "api/session_config.h"
#include "scenario/scenario_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  hublab::ValidationLimits limits;
  limits.memory_bytes = std::uint64_t(64) << 20;
  (void)hublab::check_scenario_text(text, limits).dump();
  try {
    hublab::EpisodeSession session(hublab::parse_session_config(text));
    for (int i = 0; i < 3 && !session.done(); ++i) session.advance(1);
    (void)session.info();
  } catch (const hublab::ScenarioError&) {
  }
  return 0;
}
