// quatcalc's entry point: everything happens in cli::run.
#include "cli/cli.hpp"

int main(int argc, char** argv) { return qc::cli::run(argc, argv); }
