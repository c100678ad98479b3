// The signal handlers and the wait for input that they can interrupt (see signals.hpp).
#include "repl/signals.hpp"

#include <poll.h>
#include <pthread.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

namespace qc::repl {

namespace {

static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler needs lock-free atomics");

constexpr int k_signals[] = {SIGINT, SIGWINCH, SIGTERM, SIGHUP, SIGQUIT};

std::atomic<bool> g_interrupt{false};
std::atomic<bool> g_resized{false};
std::atomic<int> g_terminate{0};
std::atomic<bool> g_evaluating{false};

extern "C" void on_signal(int signal_number) {
  if (signal_number == SIGWINCH) {
    g_resized.store(true);
    return;
  }
  if (signal_number != SIGINT && g_evaluating.load()) {
    // While an entry runs the terminal is as the user had it (readline has let go of it), and a
    // library call may not return for a while: end at once, by the signal's default action.
    signal(signal_number, SIG_DFL);
    raise(signal_number);
    return;
  }
  if (signal_number != SIGINT) g_terminate.store(signal_number);
  g_interrupt.store(true);  // stops a running evaluation either way
}

sigset_t our_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : k_signals) sigaddset(&set, s);
  return set;
}

}  // namespace

SignalScope::SignalScope() {
  g_interrupt.store(false);
  g_resized.store(false);
  g_terminate.store(0);
  pthread_sigmask(SIG_SETMASK, nullptr, &saved_mask_);
  wait_mask_ = saved_mask_;
  for (int s : k_signals) sigdelset(&wait_mask_, s);
  struct sigaction action {};
  action.sa_handler = on_signal;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  for (std::size_t i = 0; i < std::size(k_signals); ++i) {
    sigaction(k_signals[i], nullptr, &saved_[i]);
    if (saved_[i].sa_handler == SIG_IGN) continue;
    sigaction(k_signals[i], &action, nullptr);
  }
}

SignalScope::~SignalScope() {
  for (std::size_t i = 0; i < std::size(k_signals); ++i) sigaction(k_signals[i], &saved_[i], nullptr);
  pthread_sigmask(SIG_SETMASK, &saved_mask_, nullptr);
}

std::atomic<bool>& SignalScope::interrupt_flag() { return g_interrupt; }

void SignalScope::clear_interrupt() { g_interrupt.store(false); }

SignalScope::Evaluating::Evaluating() { g_evaluating.store(true); }
SignalScope::Evaluating::~Evaluating() { g_evaluating.store(false); }

Wake SignalScope::wait_for_input(int fd) {
  sigset_t ours = our_signals();
  sigset_t before;
  pthread_sigmask(SIG_BLOCK, &ours, &before);
  Wake wake;
  for (;;) {
    wake.interrupted = g_interrupt.load();
    wake.resized = g_resized.exchange(false);
    wake.terminate = g_terminate.load();
    if (wake.interrupted || wake.resized || wake.terminate != 0) break;
    pollfd p{fd, POLLIN, 0};
    int n = ppoll(&p, 1, nullptr, &wait_mask_);
    if (n > 0) {
      wake.readable = true;  // POLLIN, POLLHUP or POLLERR: the read that follows tells which
      break;
    }
    if (n < 0 && errno != EINTR) {
      wake.readable = true;  // let the read report the error as end of input
      break;
    }
  }
  pthread_sigmask(SIG_SETMASK, &before, nullptr);
  return wake;
}

void SignalScope::die_of(int signal_number) {
  for (std::size_t i = 0; i < std::size(k_signals); ++i) sigaction(k_signals[i], &saved_[i], nullptr);
  signal(signal_number, SIG_DFL);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, signal_number);
  pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
  raise(signal_number);
  std::_Exit(128 + signal_number);
}

}  // namespace qc::repl
