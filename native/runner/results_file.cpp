#include "runner/results_file.h"

#include <filesystem>
#include <stdexcept>

#include "experiment/plan.h"

namespace hublab::cli {

ResultsContents read_results(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read results file \"" + path + "\"");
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
    try {
      const auto doc = nlohmann::json::parse(line);
      if (header) {
        if (!doc.contains("hublab_results")) throw std::runtime_error("no hublab_results header");
        out.config = doc.at("config");
        out.shard = doc.at("shard").get<std::string>();
        header = false;
      } else {
        out.records.push_back(record_from_json(doc));
      }
    } catch (const std::exception& e) {
      throw std::runtime_error("results file \"" + path + "\" line " + std::to_string(line_no) + ": " + e.what());
    }
    offset += line.size() + 1;
    out.complete_bytes = offset;
  }
  if (header) throw std::runtime_error("results file \"" + path + "\" has no complete header line");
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
