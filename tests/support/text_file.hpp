#pragma once
// A file's whole text, and a file written with a text, for tests.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace hardpack::testing {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace hardpack::testing
