// The golden runner: runs one examples/*.qc with the real quatcalc and checks it against the
// expectations written in the example itself, in file order:
//   STATEMENT   # expect: TEXT            the next line on stdout is TEXT
//   STATEMENT   # expect error: MESSAGE   stderr reports `FILE:L:C: error: MESSAGE` on this line L
//   STATEMENT   # expect warning: MESSAGE likewise for a warning
// (a value and a warning may both be expected on one line, the value first)
// stdout must hold exactly the expected lines; the exit status must be 1 when an error is
// expected and 0 otherwise. Extra options for quatcalc may follow the file name.
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "subprocess.hpp"

namespace {

struct Expected {
  std::vector<std::string> out;
  std::vector<std::string> diagnostics;  // "L: error: MESSAGE"
};

Expected read_expectations(const std::string& path) {
  std::ifstream in(path);
  Expected e;
  std::string line;
  const std::string value_tag = "# expect: ", error_tag = "# expect error: ", warning_tag = "# expect warning: ";
  for (int n = 1; std::getline(in, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (auto p = line.find(value_tag); p != std::string::npos) {
      // a value and a diagnostic may be expected on one line: the value ends at the next "# expect"
      std::string value = line.substr(p + value_tag.size());
      if (auto next = value.find("# expect"); next != std::string::npos) {
        value.erase(next);
        while (!value.empty() && value.back() == ' ') value.pop_back();
      }
      e.out.push_back(value);
    }
    if (auto p = line.find(error_tag); p != std::string::npos)
      e.diagnostics.push_back(std::to_string(n) + ": error: " + line.substr(p + error_tag.size()));
    if (auto p = line.find(warning_tag); p != std::string::npos)
      e.diagnostics.push_back(std::to_string(n) + ": warning: " + line.substr(p + warning_tag.size()));
  }
  return e;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

bool compare(const char* what, const std::vector<std::string>& want, const std::vector<std::string>& got) {
  bool ok = want == got;
  if (!ok) {
    std::cerr << what << " differ:\n";
    for (std::size_t i = 0; i < std::max(want.size(), got.size()); ++i) {
      std::string w = i < want.size() ? want[i] : "<nothing>", g = i < got.size() ? got[i] : "<nothing>";
      std::cerr << (w == g ? "    " : "  ! ") << "expected: " << w << "\n"
                << (w == g ? "    " : "  ! ") << "got:      " << g << "\n";
    }
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: run_example FILE.qc [quatcalc options]\n";
    return 2;
  }
  std::string path = argv[1];
  Expected expected = read_expectations(path);
  std::vector<std::string> args(argv + 2, argv + argc);
  args.push_back(path);
  qc::test::Completed run = qc::test::run_process(qc::test::quatcalc_path(), args, {}, {"NO_COLOR=1"});

  std::vector<std::string> diagnostics;
  std::string escaped_path = std::regex_replace(path, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
  std::regex header(std::string("^").append(escaped_path).append(R"(:(\d+):\d+: (error|warning): (.*)$)"));
  for (const auto& line : lines_of(run.err)) {
    std::smatch m;
    if (std::regex_match(line, m, header)) diagnostics.push_back(m[1].str() + ": " + m[2].str() + ": " + m[3].str());
  }
  bool ok = compare("stdout lines", expected.out, lines_of(run.out));
  ok = compare("diagnostics", expected.diagnostics, diagnostics) && ok;
  bool any_error = false;
  for (const auto& d : expected.diagnostics) any_error = any_error || d.find(": error: ") != std::string::npos;
  int want_status = any_error ? 1 : 0;
  if (run.status != want_status) {
    std::cerr << "exit status " << run.status << ", expected " << want_status << "\n";
    ok = false;
  }
  if (!ok) std::cerr << "--- stderr was:\n" << run.err;
  std::cout << path << ": " << expected.out.size() << " values, " << expected.diagnostics.size() << " diagnostics "
            << (ok ? "ok" : "FAILED") << "\n";
  return ok ? 0 : 1;
}
