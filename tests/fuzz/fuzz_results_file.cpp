// libFuzzer: an experiment's results file, as --resume and merge read it.
// Its reader's only rejection is ScenarioError (exit 2 naming the file and line:
// docs/RELIABILITY.md); anything else (the JSON library's own errors) escapes and fails.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "experiment/plan.h"
#include "runner/results_file.h"
#include "scenario/scenario_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/hublab-fuzz-results-" + std::to_string(getpid()) + ".jsonl";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    // What --resume and merge do with it: read, rebuild the configuration, check each record against it.
    const auto contents = hublab::cli::read_results(path);
    const hublab::ExperimentConfig cfg = hublab::config_from_json(contents.config);
    for (const auto& r : contents.records) hublab::check_record(cfg, r);
  } catch (const hublab::ScenarioError&) {
  }
  std::remove(path.c_str());
  return 0;
}
