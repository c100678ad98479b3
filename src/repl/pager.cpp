#include "repl/pager.hpp"

#include <signal.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace qc::repl {

namespace {

int terminal_rows() {
  winsize size{};
  if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_row > 0) return size.ws_row;
  return 24;
}

// Writes `text` through the pager; false if the pager could not be started (nothing was shown).
bool page(std::string_view text) {
  std::fflush(stdout);
  std::FILE* pipe = ::popen(pager_command().c_str(), "w");
  if (pipe == nullptr) return false;
  // A pager that quits before reading everything (q in less) must not end the session by SIGPIPE.
  struct sigaction ignore {}, saved {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &saved);
  std::fwrite(text.data(), 1, text.size(), pipe);
  int status = ::pclose(pipe);
  sigaction(SIGPIPE, &saved, nullptr);
  // 127: the shell found no such command, and said so on stderr
  return !(WIFEXITED(status) && WEXITSTATUS(status) == 127);
}

}  // namespace

std::string pager_command() {
  const char* pager = std::getenv("PAGER");
  return pager != nullptr && *pager != '\0' ? pager : "less -FRX";
}

void PagedOutput::text(std::string_view text) {
  bool long_text = std::count(text.begin(), text.end(), '\n') >= terminal_rows() - 1;
  if (session().settings.format != lang::OutputFormat::json && long_text && isatty(STDOUT_FILENO) != 0 &&
      page(text))
    return;
  print::StreamOutput::text(text);
}

}  // namespace qc::repl
