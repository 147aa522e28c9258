// An experiment's results file: JSON lines, the first a header holding the
// whole configuration, then one line per finished episode, appended and
// flushed as each finishes. An interrupted run leaves at most one partial
// last line, which reading drops, so --resume loses and repeats nothing.
#pragma once

#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>
#include <fstream>

#include "experiment/episode.h"

namespace hublab::cli {

struct ResultsContents {
  nlohmann::json config;    // the header's configuration
  std::string shard;        // "i/n", "1/1" for a whole experiment
  std::vector<EpisodeRecord> records;
  std::uintmax_t complete_bytes = 0;  // length of the file up to its last complete line
  bool partial_tail = false;          // a partial last line was found (and ignored)
};

// Reads a results file. Throws ScenarioError (exit 2) naming the file and line
// for what is not a regular file, a missing or malformed header, a malformed
// complete line (syntax, types, ranges: strict JSON, so 1e999 or a NUL byte is
// refused too) and a second record of one episode.
ResultsContents read_results(const std::string& path);

// Appends records, one line each, from any thread.
class ResultsWriter {
 public:
  // Creates `path` with a header line, or, with `append`, truncates it to
  // `keep_bytes` (dropping a partial last line) and appends after it.
  ResultsWriter(const std::string& path, const nlohmann::json& config, const std::string& shard, bool append,
                std::uintmax_t keep_bytes);
  void append(const EpisodeRecord& record);

 private:
  std::mutex mutex_;
  std::ofstream out_;
  std::string path_;
};

}  // namespace hublab::cli
