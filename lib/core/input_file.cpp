#include "core/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "core/validation_error.hpp"

namespace hardpack {

std::ifstream open_input_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ValidationError(path + ": cannot be read: " + std::strerror(errno));
  // A directory opens, and then reads as an empty file.
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw ValidationError(path + ": cannot be read: " + std::strerror(EISDIR));
  return in;
}

}  // namespace hardpack
