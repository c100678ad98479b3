// The pseudo-terminal harness of the REPL tests (see terminal.hpp).
#include "terminal.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <signal.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

extern char** environ;

namespace qc::test {

namespace {

using Clock = std::chrono::steady_clock;

std::chrono::milliseconds left(Clock::time_point deadline) {
  auto d = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
  return d.count() > 0 ? d : std::chrono::milliseconds(0);
}

std::string name_of(const std::string& entry) { return entry.substr(0, entry.find('=')); }

// The environment a test's program sees: the test's own, without what could change the REPL's
// behaviour, then the fixed settings, then the test's changes.
std::vector<std::string> environment(const std::string& home, const std::vector<std::string>& changes) {
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    std::string entry(*e);
    std::string name = name_of(entry);
    if (name == "HOME" || name == "XDG_STATE_HOME" || name == "INPUTRC" || name == "TERM" || name == "NO_COLOR" ||
        name == "LANG" || name == "LANGUAGE" || name.starts_with("LC_") || name == "COLUMNS" || name == "LINES")
      continue;
    env.push_back(entry);
  }
  for (std::string entry : {"HOME=" + home, "XDG_STATE_HOME=" + home + "/state", std::string("INPUTRC=/dev/null"),
                            std::string("TERM=dumb"), std::string("NO_COLOR=1"), std::string("LC_ALL=C.UTF-8")})
    env.push_back(entry);
  for (const auto& change : changes) {
    std::string name = name_of(change);
    std::erase_if(env, [&](const std::string& e) { return name_of(e) == name; });
    if (change.find('=') != std::string::npos) env.push_back(change);
  }
  return env;
}

}  // namespace

Terminal::Terminal(const std::string& program, const std::vector<std::string>& args, const std::string& home,
                   const std::vector<std::string>& env) {
  std::vector<std::string> environment_strings = environment(home, env);
  std::vector<char*> envp;
  for (auto& e : environment_strings) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_strings{program};
  argv_strings.insert(argv_strings.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_strings) argv.push_back(a.data());
  argv.push_back(nullptr);

  winsize size{};
  size.ws_row = 24;
  size.ws_col = 80;
  pid_ = ::forkpty(&master_, nullptr, nullptr, &size);
  if (pid_ < 0) throw std::runtime_error("forkpty failed");
  if (pid_ == 0) {
    // As a terminal emulator would: the program starts with default signal handling, whatever the
    // test runner inherited (a shell runs a background job with SIGINT ignored).
    for (int s : {SIGINT, SIGQUIT, SIGTERM, SIGHUP, SIGTSTP, SIGPIPE}) ::signal(s, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    ::execve(program.c_str(), argv.data(), envp.data());
    ::_exit(127);
  }
  ::fcntl(master_, F_SETFD, FD_CLOEXEC);
}

Terminal::~Terminal() {
  if (!status_) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  if (master_ >= 0) ::close(master_);
}

void Terminal::send(std::string_view keys) {
  while (!keys.empty()) {
    ssize_t n = ::write(master_, keys.data(), keys.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot type into the terminal");
    keys.remove_prefix(static_cast<std::size_t>(n));
  }
}

bool Terminal::pump(std::chrono::milliseconds wait) {
  if (!output_open_) return false;
  pollfd p{master_, POLLIN, 0};
  int ready = ::poll(&p, 1, static_cast<int>(wait.count()));
  if (ready < 0 && errno == EINTR) return true;
  if (ready <= 0) return true;
  char buffer[4096];
  ssize_t n = ::read(master_, buffer, sizeof buffer);
  if (n < 0 && (errno == EINTR || errno == EAGAIN)) return true;
  if (n <= 0) {  // EIO: every descriptor of the terminal's other side is closed
    output_open_ = false;
    return false;
  }
  screen_.append(buffer, static_cast<std::size_t>(n));
  return true;
}

void Terminal::expect(std::string_view text, std::chrono::milliseconds timeout) {
  auto deadline = Clock::now() + timeout;
  for (;;) {
    std::size_t at = screen_.find(text, matched_);
    if (at != std::string::npos) {
      matched_ = at + text.size();
      return;
    }
    if (Clock::now() >= deadline || !pump(left(deadline)))
      fail("expected \"" + visible(text) + "\" on the screen");
  }
}

bool Terminal::canonical_mode() const {
  termios t{};
  if (::tcgetattr(master_, &t) != 0) return false;
  return (t.c_lflag & ICANON) != 0 && (t.c_lflag & ECHO) != 0;
}

void Terminal::expect_canonical_mode(std::chrono::milliseconds timeout) {
  auto deadline = Clock::now() + timeout;
  // A change of terminal mode makes no event to wait for: look again every few milliseconds.
  while (!canonical_mode()) {
    if (Clock::now() >= deadline) fail("expected the terminal to be in canonical mode");
    pump(std::min(left(deadline), std::chrono::milliseconds(5)));
  }
}

long Terminal::cpu_ticks() const {
  std::FILE* stat = std::fopen(("/proc/" + std::to_string(pid_) + "/stat").c_str(), "r");
  if (stat == nullptr) return -1;
  char line[1024] = {};
  const bool read = std::fgets(line, sizeof line, stat) != nullptr;
  std::fclose(stat);
  // after "PID (NAME) ": the state is field 3, utime and stime fields 14 and 15
  const char* after_name = read ? std::strrchr(line, ')') : nullptr;
  if (after_name == nullptr) return -1;
  unsigned long utime = 0, stime = 0;
  if (std::sscanf(after_name + 2, "%*c %*d %*d %*d %*d %*d %*u %*u %*u %*u %*u %lu %lu", &utime, &stime) != 2)
    return -1;
  return static_cast<long>(utime + stime);
}

void Terminal::expect_cpu(long since, long ticks, std::chrono::milliseconds timeout) {
  auto deadline = Clock::now() + timeout;
  // CPU time makes no event to wait for either: look again every few milliseconds.
  while (cpu_ticks() < since + ticks) {
    if (Clock::now() >= deadline) fail("expected the program to be computing");
    pump(std::min(left(deadline), std::chrono::milliseconds(2)));
  }
}

int Terminal::wait_exit(std::chrono::milliseconds timeout) {
  if (status_) return *status_;
  auto deadline = Clock::now() + timeout;
  while (pump(left(deadline)))
    if (Clock::now() >= deadline) fail("expected the program to end");
  for (;;) {
    int status = 0;
    pid_t r = ::waitpid(pid_, &status, WNOHANG);
    if (r == pid_) {
      status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      return *status_;
    }
    if (r < 0 && errno != EINTR) fail("waitpid failed");
    if (Clock::now() >= deadline) fail("expected the program to end");
    ::poll(nullptr, 0, 2);  // the terminal closed as the program exited; its status follows at once
  }
}

void Terminal::fail(const std::string& what) const {
  throw std::runtime_error(what + "; the screen so far:\n" + visible(screen_) + "\n(unmatched from offset " +
                           std::to_string(matched_) + ")");
}

std::string visible(std::string_view text) {
  std::string out;
  for (unsigned char c : text) {
    if (c == '\n') {
      out += "\\n\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == 0x1b) {
      out += "\\e";
    } else if (c < 0x20 || c == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out;
}

}  // namespace qc::test
