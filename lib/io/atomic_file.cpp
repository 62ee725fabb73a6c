#include "io/atomic_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace hardpack {
namespace {

namespace fs = std::filesystem;

std::string system_reason() { return std::strerror(errno); }

fs::path directory_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

// So that the rename itself survives a power cut; a file system that cannot flush directories is
// not an error.
void flush_directory(const fs::path& directory) {
  const int fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

// Writes `contents` to path.tmp.PID, flushes it and renames it over `path`: "" when done, else what
// failed and the system's reason (the temporary file is then removed).
std::string write_and_rename(const std::string& path, const std::string& contents) {
  const std::string temporary = path + ".tmp." + std::to_string(::getpid());
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return "cannot create " + temporary + ": " + system_reason();
  std::string failure;
  for (std::size_t written = 0; written < contents.size() && failure.empty();) {
    const ssize_t n = ::write(fd, contents.data() + written, contents.size() - written);
    if (n >= 0) written += static_cast<std::size_t>(n);
    else if (errno != EINTR) failure = "cannot write " + temporary + ": " + system_reason();
  }
  if (failure.empty() && ::fsync(fd) != 0) failure = "cannot flush " + temporary + " to the disk: " + system_reason();
  if (::close(fd) != 0 && failure.empty()) failure = "cannot close " + temporary + ": " + system_reason();
  if (failure.empty() && std::rename(temporary.c_str(), path.c_str()) != 0)
    failure = "cannot rename " + temporary + " to it: " + system_reason();
  if (!failure.empty()) {
    ::unlink(temporary.c_str());
    return failure;
  }
  flush_directory(directory_of(path));
  return "";
}

// Where contents that could not be written are kept: $TMPDIR (else /tmp), then the current directory.
std::vector<fs::path> keeping_directories() {
  const char* tmpdir = std::getenv("TMPDIR");
  std::vector<fs::path> directories{tmpdir && *tmpdir ? fs::path(tmpdir) : fs::path("/tmp")};
  std::error_code error;
  const fs::path current = fs::current_path(error);
  if (!error) directories.push_back(current);
  return directories;
}

bool process_is_gone(long pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

// The PID of a temporary file that `name` (a file beside the target) is, for the target `target`; 0
// when it is not one.
long temporary_pid(const std::string& name, const std::string& target) {
  if (name.size() <= target.size() || name.compare(0, target.size(), target) != 0 || name[target.size()] != '.') return 0;
  const std::size_t marker = name.find(".tmp.", target.size());
  if (marker == std::string::npos) return 0;
  const char* digits = name.data() + marker + 5;
  const char* end = name.data() + name.size();
  long pid = 0;
  const auto [rest, error] = std::from_chars(digits, end, pid);
  if (error != std::errc() || pid <= 0) return 0;
  // Nothing after the PID but an extension (OUT.png.tmp.PID.png, the drawing script's file).
  if (rest != end && (*rest != '.' || std::string_view(rest + 1, end).find('.') != std::string_view::npos)) return 0;
  return pid;
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& contents) {
  remove_stale_temporaries(path);
  const std::string failure = write_and_rename(path, contents);
  if (failure.empty()) return;
  std::string attempts;
  const std::string kept_name = "hardpack-kept-" + std::to_string(::getpid()) + "-" + fs::path(path).filename().string();
  for (const fs::path& directory : keeping_directories()) {
    const std::string kept = (directory / kept_name).string();
    const std::string kept_failure = write_and_rename(kept, contents);
    if (kept_failure.empty())
      throw std::runtime_error(path + ": " + failure + "; the result is kept in " + kept + " instead");
    attempts += "; " + kept_failure;
  }
  throw std::runtime_error(path + ": " + failure + attempts + "; the result is lost");
}

void remove_stale_temporaries(const std::string& path) {
  const fs::path target(path);
  const std::string target_name = target.filename().string();
  std::error_code error;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory_of(target), error)) {
    const long pid = temporary_pid(entry.path().filename().string(), target_name);
    if (pid != 0 && pid != ::getpid() && process_is_gone(pid)) fs::remove(entry.path(), error);
  }
}

}  // namespace hardpack
