#include "io/output_claim.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/validation_error.hpp"
#include "io/atomic_file.hpp"

namespace hardpack {
namespace {

namespace fs = std::filesystem;

fs::path directory_of(const fs::path& path) { return path.has_parent_path() ? path.parent_path() : fs::path("."); }

// Symbolic links resolved where the path exists, "." and ".." removed.
fs::path normalised(const std::string& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(path, error);
  return (error ? fs::absolute(path) : canonical).lexically_normal();
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code error;
  if (fs::exists(a, error) && fs::exists(b, error)) return fs::equivalent(a, b, error);
  return normalised(a) == normalised(b);
}

// Creates and removes a file in `directory`: the system's reason when that fails, else "".
std::string write_probe(const fs::path& directory) {
  const fs::path probe = directory / (".hardpack-probe." + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(probe.c_str());
  return "";
}

void check_output_directory(const std::string& directory) {
  fs::path existing = fs::absolute(directory).lexically_normal();
  std::error_code error;
  while (!fs::exists(existing, error) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, error))
    throw ValidationError(directory + ": cannot be created: " + existing.string() + " is not a directory");
  if (const std::string reason = write_probe(existing); !reason.empty())
    throw ValidationError(directory + ": cannot write into " + existing.string() + ": " + reason);
}

// The PID written in a lock file, for the message that refuses a second writer.
std::string lock_holder(const std::string& lock_path) {
  std::string pid;
  std::ifstream(lock_path) >> pid;
  return pid.empty() ? "another process" : "process " + pid;
}

// The PID in the lock file, for the message that refuses a second writer; only that message reads it.
void record_holder(int descriptor) {
  const std::string pid = std::to_string(::getpid()) + "\n";
  const bool recorded = ::ftruncate(descriptor, 0) == 0 && ::write(descriptor, pid.data(), pid.size()) > 0;
  static_cast<void>(recorded);
}

}  // namespace

OutputClaim::OutputClaim(const std::vector<std::string>& inputs, const std::vector<std::string>& files,
                         const std::vector<std::string>& directories) {
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string& file = files[k];
    if (file.empty()) continue;
    for (const std::string& input : inputs)
      if (!input.empty() && same_file(file, input))
        throw ValidationError(file + ": is an input of this command (" + input + "); writing it would destroy it");
    for (std::size_t j = 0; j < k; ++j)
      if (!files[j].empty() && same_file(file, files[j]))
        throw ValidationError(file + ": given for two outputs (also " + files[j] + ")");
    std::error_code error;
    if (fs::is_directory(file, error)) throw ValidationError(file + ": is a directory, not a file");
  }
  for (const std::string& directory : directories)
    if (!directory.empty()) check_output_directory(directory);
  try {
    for (const std::string& file : files)
      if (!file.empty()) lock(file);
  } catch (...) {
    release();
    throw;
  }
}

OutputClaim::~OutputClaim() { release(); }

void OutputClaim::lock(const std::string& file) {
  const std::string lock_path = file + ".lock";
  // Lock, then check that the lock file is still the one at the path (a claim that ended may have
  // removed it in between), so that two processes never hold locks on different files.
  for (;;) {
    const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (fd < 0)
      throw ValidationError(file + ": cannot write into " + directory_of(file).string() + ": " + std::strerror(errno));
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      const int reason = errno;
      ::close(fd);
      if (reason == EWOULDBLOCK)
        throw ValidationError(file + ": " + lock_holder(lock_path) + " is writing it (lock " + lock_path +
                              "); wait for it to finish or choose another output");
      throw ValidationError(file + ": cannot lock " + lock_path + ": " + std::strerror(reason));
    }
    struct stat locked {}, named {};
    if (::fstat(fd, &locked) == 0 && ::stat(lock_path.c_str(), &named) == 0 && locked.st_dev == named.st_dev &&
        locked.st_ino == named.st_ino) {
      record_holder(fd);
      locks_.push_back({lock_path, fd});
      break;
    }
    ::close(fd);
  }
  remove_stale_temporaries(file);
}

void OutputClaim::release() {
  for (const Lock& held : locks_) {
    ::unlink(held.path.c_str());
    ::close(held.descriptor);
  }
  locks_.clear();
}

}  // namespace hardpack
