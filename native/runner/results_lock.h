// One writer per results file. Two `hublab experiment` runs into one folder
// (or a --force or --resume beside a running one) would interleave their lines
// and garble the file; the second is refused instead, with exit 2 saying which
// process holds the file.
//
// The lock is an advisory flock(2) on "<results file>.lock" beside it, held
// until the process exits (the kernel releases it even after kill -9), and the
// lock file records who holds it ("pid 1234 on host node7 since ..."). The
// lock file is left in place: deleting a lock file while others may be
// opening it lets two writers hold "the" lock at once. Shards write separate
// results files, so the shards of one sweep may share a folder.
#pragma once

#include <string>

namespace hublab::cli {

class ResultsLock {
 public:
  // Takes the lock of `results_path` (its folder must exist). Throws
  // ScenarioError("--out", ...) when another process holds it.
  explicit ResultsLock(const std::string& results_path);
  ~ResultsLock();
  ResultsLock(const ResultsLock&) = delete;
  ResultsLock& operator=(const ResultsLock&) = delete;

  // The lock file's path: "<results file>.lock".
  static std::string lock_path(const std::string& results_path) { return results_path + ".lock"; }

 private:
  int fd_ = -1;
};

}  // namespace hublab::cli
