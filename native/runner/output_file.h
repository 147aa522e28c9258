// Output that appears whole or not at all: written to a temporary file beside
// the target and renamed over it on commit(). Destroyed uncommitted, the
// temporary file is removed, so a failed command leaves nothing half-written.
#pragma once

#include <fstream>
#include <string>

namespace hublab::cli {

class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, checks for write errors and renames into place. Throws std::runtime_error on failure.
  void commit();

 private:
  std::string path_, temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace hublab::cli
