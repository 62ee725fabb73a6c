#pragma once
// The CLI as a child process that a test signals in a chosen phase: start it with stderr going to a
// file, wait until stderr shows the phase's progress line, send the signal, and wait for the exit,
// each wait bounded (a child still running at the bound is killed and reported as such).
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace hardpack::testing {

class CliChild {
 public:
  // Starts HARDPACK_CLI with `args`, stderr to `errors` (stdout to /dev/null).
  CliChild(const std::vector<std::string>& args, std::filesystem::path errors) : errors_(std::move(errors)) {
    std::vector<std::string> words{HARDPACK_CLI};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      const int fd = ::open(errors_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(fd, STDERR_FILENO);
      ::dup2(null, STDOUT_FILENO);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  ~CliChild() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  CliChild(const CliChild&) = delete;
  CliChild& operator=(const CliChild&) = delete;

  bool started() const { return pid_ > 0; }

  std::string errors() const {
    std::ifstream in(errors_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  // Waits until stderr contains `text`; false if the child exits first or `limit` passes.
  bool wait_for(const std::string& text, std::chrono::seconds limit) {
    const auto end = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < end) {
      if (errors().find(text) != std::string::npos) return true;
      if (reap(WNOHANG)) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }

  struct Exit {
    int status = -1;      // exit status; -1: killed by a signal; -2: still running at the limit (then killed)
    double seconds = 0;   // from the signal to the exit
  };

  // Sends `signal` and waits up to `limit` for the exit.
  Exit interrupt(int signal, std::chrono::seconds limit) {
    const auto sent = std::chrono::steady_clock::now();
    ::kill(pid_, signal);
    while (std::chrono::steady_clock::now() - sent < limit && !reap(WNOHANG))
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    if (!exited_) {
      ::kill(pid_, SIGKILL);
      reap(0);
      return {-2, seconds};
    }
    return {WIFEXITED(status_) ? WEXITSTATUS(status_) : -1, seconds};
  }

 private:
  bool reap(int options) {
    if (!exited_ && ::waitpid(pid_, &status_, options) == pid_) exited_ = true;
    return exited_;
  }

  std::filesystem::path errors_;
  pid_t pid_ = -1;
  int status_ = 0;
  bool exited_ = false;
};

}  // namespace hardpack::testing
