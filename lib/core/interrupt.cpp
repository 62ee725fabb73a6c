#include "core/interrupt.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>
#include <unistd.h>

namespace hardpack {

namespace {

// Lock-free, hence safe to touch from a signal handler.
std::atomic<bool> requested{false};
std::atomic<bool> exit_at_once{false};
static_assert(std::atomic<bool>::is_always_lock_free);
char exit_message[1024];  // written only while exit_at_once is false

[[noreturn]] void exit_now(const char* message, std::size_t length) {
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, message, length);
  ::_exit(130);
}

extern "C" void on_interrupt_signal(int) {
  if (exit_at_once.load()) exit_now(exit_message, std::strlen(exit_message));
  if (requested.exchange(true)) {
    constexpr char message[] = "\nhardpack: second interrupt: stopped at once, nothing written\n";
    exit_now(message, sizeof message - 1);
  }
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &action, nullptr);
  ::sigaction(SIGTERM, &action, nullptr);
}

void exit_at_once_on_interrupt(const std::string& message) {
  exit_at_once.store(false);
  const std::size_t length = std::min(message.size(), sizeof exit_message - 2);
  std::memcpy(exit_message, message.data(), length);
  exit_message[length] = '\n';
  exit_message[length + 1] = '\0';
  exit_at_once.store(true);
  if (interrupt_requested()) exit_now(exit_message, length + 1);
}

void defer_interrupts() { exit_at_once.store(false); }

bool interrupt_requested() { return requested.load(std::memory_order_relaxed); }

void request_interrupt() { requested.store(true); }

void clear_interrupt() { requested.store(false); }

void throw_if_interrupted(const char* phase) {
  if (interrupt_requested()) throw Interrupted(phase);
}

}  // namespace hardpack
