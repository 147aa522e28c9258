#include "runner/checked_paths.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

#include "scenario/scenario_error.h"
#include "scenario/validate.h"

namespace hublab::cli {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& path) { return "\"" + path + "\""; }

const char* kind_of(mode_t mode) {
  if (S_ISREG(mode)) return "a file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

// What stat() finds at a path, following links: a file of some kind, nothing,
// or something that cannot be followed (a dangling link, a loop, a file used as
// a folder), with its reason.
enum class Found { File, Nothing, Broken };
Found stat_followed(const std::string& path, struct stat& st, std::string& why) {
  if (::stat(path.c_str(), &st) == 0) return Found::File;
  const int err = errno;
  struct stat link{};
  if (err == ENOENT && ::lstat(path.c_str(), &link) == 0 && S_ISLNK(link.st_mode)) why = "is a dangling symbolic link";
  else if (err == ENOENT) return Found::Nothing;
  else if (err == ELOOP) why = "is a loop of symbolic links";
  else if (err == ENOTDIR) why = "has a part that is a file, not a folder";
  else why = std::strerror(err);
  return Found::Broken;
}

}  // namespace

void require_regular_input(const std::string& path, const std::string& field, std::uintmax_t max_bytes) {
  struct stat st{};
  std::string why;
  const Found found = stat_followed(path, st, why);
  if (found == Found::Nothing) throw ScenarioError(field, "cannot read " + quoted(path) + ": no such file");
  if (found == Found::Broken) throw ScenarioError(field, "cannot read " + quoted(path) + ": it " + why);
  if (!S_ISREG(st.st_mode)) throw ScenarioError(field, quoted(path) + " is " + kind_of(st.st_mode) + ", not a regular file");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    throw ScenarioError(field, quoted(path) + " is " + human_bytes(static_cast<double>(st.st_size)) + ", larger than the " +
                                   human_bytes(static_cast<double>(max_bytes)) + " such a file may be");
}

std::string read_regular_file(const std::string& path, const std::string& field, std::uintmax_t max_bytes) {
  require_regular_input(path, field, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(field, "cannot read " + quoted(path));
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

OutputKind check_output_file(const std::string& path, const std::string& field) {
  if (path.empty()) throw ScenarioError(field, "an empty path");
  struct stat st{};
  std::string why;
  const Found found = stat_followed(path, st, why);
  if (found == Found::Broken) throw ScenarioError(field, quoted(path) + " " + why);
  if (found == Found::File) {
    if (S_ISDIR(st.st_mode)) throw ScenarioError(field, quoted(path) + " is a directory, not a file");
    return S_ISREG(st.st_mode) ? OutputKind::Replace : OutputKind::Stream;
  }
  const fs::path parent = fs::path(path).parent_path();
  const std::string folder = parent.empty() ? "." : parent.string();
  const Found up = stat_followed(folder, st, why);
  if (up == Found::Nothing) throw ScenarioError(field, "the folder " + quoted(folder) + " does not exist");
  if (up == Found::Broken) throw ScenarioError(field, "the folder " + quoted(folder) + " " + why);
  if (!S_ISDIR(st.st_mode)) throw ScenarioError(field, quoted(folder) + " is " + kind_of(st.st_mode) + ", not a folder");
  return OutputKind::Replace;
}

bool create_output_folder(const fs::path& dir, const std::string& field) {
  if (dir.empty()) return false;
  struct stat st{};
  std::string why;
  // Each part in turn, so that the error names the part in the way.
  fs::path part;
  bool created = false;
  for (const auto& piece : dir) {
    part /= piece;
    const Found found = stat_followed(part.string(), st, why);
    if (found == Found::Broken) throw ScenarioError(field, "cannot create " + quoted(dir.string()) + ": " + quoted(part.string()) + " " + why);
    if (found == Found::File && !S_ISDIR(st.st_mode))
      throw ScenarioError(field, "cannot create " + quoted(dir.string()) + ": " + quoted(part.string()) + " is " + kind_of(st.st_mode) + ", not a folder");
    if (found == Found::Nothing) {
      std::error_code ec;
      fs::create_directory(part, ec);
      if (ec && !(ec == std::errc::file_exists && fs::is_directory(part))) throw ScenarioError(field, "cannot create " + quoted(part.string()) + ": " + ec.message());
      created = true;
    }
  }
  return created;
}

}  // namespace hublab::cli
