// Runs a program with arguments, standard input and environment of the test's choosing, and
// returns its exit status and what it wrote to stdout and stderr, kept apart. Used by the CLI
// tests and the golden-example runner, which test the real quatcalc binary.
#pragma once

#include <string>
#include <vector>

namespace qc::test {

struct Completed {
  int status = -1;  // exit status, or 128 + signal number
  std::string out;
  std::string err;
};

// `env` entries "NAME=value" are added to (or replace in) the current environment.
Completed run_process(const std::string& program, const std::vector<std::string>& args,
                      const std::string& input = {}, const std::vector<std::string>& env = {},
                      int timeout_seconds = 60);

// The quatcalc binary under test (its path is compiled in by CMake).
std::string quatcalc_path();
std::string source_dir();

}  // namespace qc::test
