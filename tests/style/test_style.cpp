// The code's style as .clang-format states it, checked where a reader notices it first: no line
// of src/, tests/ or bench/ is wider than the ColumnLimit (in columns a terminal shows: combining
// marks take none), except a "// grammar:" comment, which grammar/quatcalc.ebnf writes on one line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
const fs::path k_root = QUATCALC_SOURCE_DIR;

// Code points less combining marks (U+0300 to U+036F), as commands.cpp's display_width.
std::size_t display_width(const std::string& line) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    auto c = static_cast<unsigned char>(line[i]);
    bool continuation = (c & 0xC0) == 0x80;
    bool combining = c == 0xCC || (c == 0xCD && i + 1 < line.size() && static_cast<unsigned char>(line[i + 1]) < 0xB0);
    if (!continuation && !combining) ++w;
  }
  return w;
}

std::size_t column_limit() {
  std::ifstream in(k_root / ".clang-format");
  REQUIRE(in.good());
  std::regex limit(R"(^ColumnLimit:\s*(\d+))");
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, limit)) return std::stoul(m[1]);
  }
  FAIL(".clang-format has no ColumnLimit");
  return 0;
}

}  // namespace

TEST_CASE("no source line is wider than .clang-format's ColumnLimit", "[style]") {
  const std::size_t limit = column_limit();
  CHECK(limit == 120);
  std::vector<std::string> wide;
  std::size_t files = 0;
  for (const char* dir : {"src", "tests", "bench"}) {
    for (const auto& entry : fs::recursive_directory_iterator(k_root / dir)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      ++files;
      std::ifstream in(entry.path());
      int n = 0;
      for (std::string line; std::getline(in, line);) {
        ++n;
        if (display_width(line) > limit && line.find("// grammar: ") == std::string::npos)
          wide.push_back(fs::relative(entry.path(), k_root).string() + ":" + std::to_string(n));
      }
    }
  }
  CHECK(files > 50);
  CHECK(wide == std::vector<std::string>{});
  // the check can fail: a line one column too wide is found
  CHECK(display_width(std::string(limit + 1, 'x')) > limit);
  CHECK(display_width("q\xCC\x8C") == 1);  // q̌
}
