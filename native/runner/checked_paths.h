// What a path the user names must be before hublab reads or writes it, said as
// exit-2 errors (ScenarioError) naming the option or argument:
//
// - An input is read only when it is a regular file (after following links): a
//   FIFO would block forever, /dev/zero or /dev/urandom never end, and a file
//   larger than its reader can hold is refused before a byte is read.
// - An output file's folder must exist; a path that is a directory, a dangling
//   link or a link loop is refused. An existing device, FIFO or socket (/dev/null,
//   /dev/stdout, a pipe made with mkfifo) is written into directly and never
//   replaced: a regular file is replaced atomically (temp + rename), which would
//   turn /dev/null into a regular file if done to a device.
// - An output folder is created with its parents; a part of it that is a file,
//   a dangling link or a loop is refused.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace hublab::cli {

// The largest scenario or configuration file read (a scenario is a few
// kilobytes; its largest legitimate form, every prior weight of a big grid
// written out, is a few megabytes).
constexpr std::uintmax_t kMaxInputBytes = std::uintmax_t(256) << 20;

// Throws ScenarioError(field, ...) unless `path` names a regular file of at most
// `max_bytes` (after following links).
void require_regular_input(const std::string& path, const std::string& field, std::uintmax_t max_bytes);

// The whole of a regular input file (checked as above).
std::string read_regular_file(const std::string& path, const std::string& field, std::uintmax_t max_bytes = kMaxInputBytes);

// How an output path is written.
enum class OutputKind {
  Replace,  // absent or a regular file (or a link, which is replaced, not followed): temp + rename
  Stream,   // an existing device, FIFO or socket: written into, never replaced
};
// Throws ScenarioError(field, ...) for a path that cannot be an output file.
OutputKind check_output_file(const std::string& path, const std::string& field);

// Creates `dir` and its parents. Returns whether it did not exist before.
bool create_output_folder(const std::filesystem::path& dir, const std::string& field);

}  // namespace hublab::cli
