// The REPL's signals. A handler can reach no Session, so this is the one place with global state:
// lock-free atomics that the handlers set and the loop reads. SIGINT sets the interrupt flag the
// evaluator polls at every AST node (it fails the statement with "interrupted") and, while a line
// is being read, cancels that line. SIGTERM, SIGHUP and SIGQUIT end the session after the terminal
// is restored; SIGWINCH tells readline the size changed.
//
// A wait for input blocks those signals, looks at the flags, and lets ppoll() unblock them
// atomically, so a signal that arrives just before the wait cannot be lost (ppoll returns EINTR).
// Elsewhere they are unblocked; SA_RESTART keeps the output's write() calls from failing with
// EINTR. A signal the process inherited as ignored (nohup, a background job) stays ignored.
#pragma once

#include <signal.h>

#include <atomic>

namespace qc::repl {

// What woke a wait for input.
struct Wake {
  bool readable = false;     // the descriptor has input (or end of file, or an error)
  bool interrupted = false;  // SIGINT
  bool resized = false;      // SIGWINCH
  int terminate = 0;         // SIGTERM, SIGHUP or SIGQUIT: the session must end
};

// Installs the handlers for its lifetime and restores the previous ones (and mask) afterwards.
class SignalScope {
 public:
  SignalScope();
  ~SignalScope();
  SignalScope(const SignalScope&) = delete;
  SignalScope& operator=(const SignalScope&) = delete;

  // The flag the Session's evaluator polls; SIGINT and the terminating signals set it.
  std::atomic<bool>& interrupt_flag();

  // Clears the SIGINT flag (before each entry, so a stale Ctrl-C interrupts nothing).
  void clear_interrupt();

  // For its lifetime an entry is running: SIGTERM, SIGHUP and SIGQUIT end the process at once
  // (the terminal is the user's then), even inside a long library call; SIGINT still stops the
  // evaluation at its next step.
  struct Evaluating {
    Evaluating();
    ~Evaluating();
    Evaluating(const Evaluating&) = delete;
    Evaluating& operator=(const Evaluating&) = delete;
  };

  // Blocks until `fd` is readable or one of the signals arrives; the flags reported are cleared,
  // except the interrupt flag (the caller clears it).
  Wake wait_for_input(int fd);

  // After the terminal is restored: ends the process by the terminating signal it received.
  [[noreturn]] void die_of(int signal_number);

 private:
  struct sigaction saved_[5];
  sigset_t saved_mask_;
  sigset_t wait_mask_;  // the mask during ppoll: the saved one with our signals unblocked
};

}  // namespace qc::repl
