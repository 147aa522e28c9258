#include "runner/results_file.h"

#include <filesystem>
#include <limits>
#include <set>
#include <stdexcept>
#include <tuple>

#include "experiment/plan.h"
#include "runner/checked_paths.h"
#include "scenario/scenario_error.h"
#include "scenario/strict_json.h"

namespace hublab::cli {

ResultsContents read_results(const std::string& path) {
  const std::string file = "results file \"" + path + "\"";
  require_regular_input(path, file, std::numeric_limits<std::uintmax_t>::max());
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(file, "cannot be read");
  std::set<std::tuple<std::string, std::string, int>> keys;
  ResultsContents out;
  std::string line;
  std::uintmax_t offset = 0;
  bool header = true;
  std::size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const bool complete = !in.eof();  // a line without its newline was cut short
    if (!complete) {
      out.partial_tail = !line.empty();
      break;
    }
    const std::string where = file + " line " + std::to_string(line_no);
    try {
      const auto doc = parse_strict_json(line, header ? "header" : "record", header ? "header" : "record");
      if (header) {
        if (!doc.contains("hublab_results")) throw std::runtime_error("no hublab_results header");
        out.config = doc.at("config");
        out.shard = doc.at("shard").get<std::string>();
        header = false;
      } else {
        out.records.push_back(record_from_json(doc));
        const auto& r = out.records.back();
        if (!keys.emplace(r.policy, r.task, r.run).second)
          throw ScenarioError("record", "a second record of policy " + r.policy + ", task " + r.task + ", run " + std::to_string(r.run) +
                                            " (one episode, one record: remove the copy, or start over with --force)");
      }
    } catch (const std::exception& e) {  // ours (field: reason) and the JSON library's (a header's types)
      throw ScenarioError(where, e.what());
    }
    offset += line.size() + 1;
    out.complete_bytes = offset;
  }
  if (header) throw ScenarioError(file, "has no complete header line (an empty or damaged file: not one that hublab wrote)");
  return out;
}

ResultsWriter::ResultsWriter(const std::string& path, const nlohmann::json& config, const std::string& shard, bool append,
                             std::uintmax_t keep_bytes)
    : path_(path) {
  if (append) {
    std::filesystem::resize_file(path, keep_bytes);
    out_.open(path, std::ios::binary | std::ios::app);
  } else {
    out_.open(path, std::ios::binary | std::ios::trunc);
    if (out_) out_ << nlohmann::json{{"hublab_results", 1}, {"shard", shard}, {"config", config}}.dump() << '\n' << std::flush;
  }
  if (!out_) throw std::runtime_error("cannot write results file \"" + path + "\"");
}

void ResultsWriter::append(const EpisodeRecord& record) {
  const std::string line = record_to_line(record) + "\n";
  std::lock_guard<std::mutex> lock(mutex_);
  out_ << line << std::flush;
  if (!out_) throw std::runtime_error("writing results file \"" + path_ + "\" failed");
}

}  // namespace hublab::cli
