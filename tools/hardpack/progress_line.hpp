#pragma once
// A progress line on stderr: on a terminal at most once a second, rewritten in place; otherwise (a
// log file) one line at most every 5 seconds.
#include <chrono>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace hardpack::cli {

class ProgressLine {
 public:
  explicit ProgressLine(bool quiet) : quiet_(quiet), terminal_(::isatty(2) != 0) {}

  bool due() const {
    return !quiet_ && std::chrono::steady_clock::now() - last_ >= std::chrono::seconds(terminal_ ? 1 : 5);
  }

  void show(const std::string& text) {
    last_ = std::chrono::steady_clock::now();
    std::fprintf(stderr, terminal_ ? "\r%-100s" : "%s\n", text.c_str());
    shown_ = true;
  }

  void done() {
    if (shown_ && terminal_) std::fputc('\n', stderr);
  }

 private:
  bool quiet_, terminal_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace hardpack::cli
