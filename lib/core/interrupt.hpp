#pragma once
// The process's interrupt: one flag, set by SIGINT and SIGTERM once install_interrupt_handlers() has
// run, and polled by every long loop (the compression at its checkpoint windows, every CLP iteration,
// MC iterations, enumeration trials, the certificate's pieces). A loop that sees it stops where what
// it has is still valid; the command then writes that, marked interrupted, and exits with status 130.
// Phases with nothing to write, or whose output is already on disk, end the process at the signal
// instead (exit_at_once_on_interrupt): a CHOLMOD factorisation (20 s at N = 1e4) or a CGAL
// tessellation cannot poll. A second signal always ends the process at once (status 130).
#include <stdexcept>
#include <string>

namespace hardpack {

// SIGINT and SIGTERM set the flag from now on (idempotent).
void install_interrupt_handlers();

// From now on a signal writes `message` (one line) to stderr and ends the process with status 130, at
// once if the flag is set already. defer_interrupts() returns to setting the flag.
void exit_at_once_on_interrupt(const std::string& message);
void defer_interrupts();

bool interrupt_requested();
// What the handlers do; a library caller (or a test) may request an interrupt itself.
void request_interrupt();
// Clears the flag: a library caller that handled an interrupt and carries on (tests).
void clear_interrupt();

// What a computation that has nothing valid to return throws when it sees the flag; what() names the
// phase it was in.
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& phase) : std::runtime_error("interrupted during " + phase), phase_(phase) {}
  const std::string& phase() const { return phase_; }

 private:
  std::string phase_;
};

// Throws Interrupted(phase) when an interrupt was requested.
void throw_if_interrupted(const char* phase);

}  // namespace hardpack
