// The REPL's Output: what script mode prints, except that a text longer than the terminal (as
// :help functions is) goes through a pager — $PAGER, else `less -FRX` — when standard output is a
// terminal, as git and man do.
#pragma once

#include <string>
#include <string_view>

#include "print/stream_output.hpp"

namespace qc::repl {

class PagedOutput : public print::StreamOutput {
 public:
  using print::StreamOutput::StreamOutput;
  void text(std::string_view text) override;
};

// The pager command: $PAGER when it is set and not empty, else "less -FRX" (-F: quit at once if the
// text fits one screen, -R: pass colors, -X: leave the text on the screen).
std::string pager_command();

}  // namespace qc::repl
