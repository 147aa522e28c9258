// An episode's record as JSON, the form an experiment's results file stores
// (one line per episode): every field declared once, in one table that
// writes it as a JSON document, writes it as text and reads it back.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiment/episode.h"

namespace hublab {

nlohmann::json record_to_json(const EpisodeRecord& record);
// record_to_json(record).dump(), byte for byte, written without building the
// JSON document: a long episode's codes as a JSON array take 16 bytes per step
// and more while it grows (a 2 M-step record: 80 MB), as text 2 to 3.
std::string record_to_line(const EpisodeRecord& record);
// Reads a record back, each field checked (ScenarioError naming it, "record.codes[3]").
EpisodeRecord record_from_json(const nlohmann::json& doc);

}  // namespace hublab
