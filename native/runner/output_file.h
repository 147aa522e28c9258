// Output that appears whole or not at all: written to a temporary file beside
// the target and renamed over it on commit(). Destroyed uncommitted, the
// temporary file is removed, so a failed command leaves nothing half-written.
//
// A target that exists and is not a regular file (/dev/null, /dev/stdout, a
// FIFO) is written into directly instead: renaming over it would replace the
// device with a regular file. A link to a regular file is replaced by the file
// (as sed -i and rsync do), never written through. The path is checked first
// (runner/checked_paths.h): exit 2 naming `field` for a directory, a missing
// folder, a dangling link or a loop.
#pragma once

#include <fstream>
#include <string>

#include "runner/checked_paths.h"

namespace hublab::cli {

class AtomicOutputFile {
 public:
  // `field`: the option or file the errors name.
  explicit AtomicOutputFile(std::string path, const std::string& field = "--out");
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, checks for write errors and renames into place. Throws std::runtime_error on failure.
  void commit();

 private:
  std::string path_, temp_path_;
  OutputKind kind_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `path` atomically.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace hublab::cli
