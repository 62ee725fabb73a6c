#include "core/interrupt.hpp"

#include <atomic>
#include <csignal>
#include <unistd.h>

namespace hardpack {

namespace {

// Lock-free, hence safe to touch from a signal handler.
std::atomic<bool> requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void on_interrupt_signal(int) {
  if (requested.exchange(true)) {
    constexpr char message[] = "\nhardpack: second interrupt: stopped at once, nothing written\n";
    [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, message, sizeof message - 1);
    ::_exit(130);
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

bool interrupt_requested() { return requested.load(std::memory_order_relaxed); }

void request_interrupt() { requested.store(true); }

void clear_interrupt() { requested.store(false); }

void throw_if_interrupted(const char* phase) {
  if (interrupt_requested()) throw Interrupted(phase);
}

}  // namespace hardpack
