// The desktop's picture viewer, for :show and --open: xdg-open where it is on PATH.
#pragma once

#include <string>

namespace qc::cli {

// Hands the file to xdg-open, in a process of its own that quatcalc does not wait for (its output
// goes to /dev/null); false when no xdg-open is on PATH or it could not be started.
bool open_in_viewer(const std::string& path);

}  // namespace qc::cli
