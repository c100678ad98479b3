// The history file on its own: the line format, the limit, a torn last line, and several writers
// at once (forked processes appending together must neither lose nor damage an entry).
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "repl/history.hpp"
#include "terminal.hpp"

using qc::repl::History;
using qc::repl::HistoryFile;
using qc::test::TempDir;

namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Runs `writers` processes, each appending `count` entries "w<writer> <n>", all at once.
void append_concurrently(const std::string& path, std::size_t limit, int writers, int count) {
  std::vector<pid_t> children;
  for (int w = 0; w < writers; ++w) {
    pid_t pid = fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
      HistoryFile file(path, limit);
      bool ok = true;
      for (int n = 0; n < count; ++n) {
        std::string entry = "w";
        entry.append(std::to_string(w)).append(" ").append(std::to_string(n));
        ok = file.append(entry) && ok;
      }
      _exit(ok ? 0 : 1);
    }
    children.push_back(pid);
  }
  for (pid_t pid : children) {
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 0);
  }
}

// Each writer's entries appear in the order it wrote them, each well formed.
void check_interleaving(const std::vector<std::string>& lines, int writers) {
  std::vector<int> last(static_cast<std::size_t>(writers), -1);
  for (const auto& line : lines) {
    INFO(line);
    REQUIRE(line.size() >= 4);
    REQUIRE(line[0] == 'w');
    std::size_t space = line.find(' ');
    REQUIRE(space != std::string::npos);
    int w = std::stoi(line.substr(1, space - 1));
    int n = std::stoi(line.substr(space + 1));
    REQUIRE(w >= 0);
    REQUIRE(w < writers);
    CHECK(n > last[static_cast<std::size_t>(w)]);
    last[static_cast<std::size_t>(w)] = n;
  }
}

}  // namespace

TEST_CASE("a history entry is one line: newlines and backslashes are escaped", "[repl][history]") {
  CHECK(qc::repl::encode_entry("1 + 2") == "1 + 2");
  CHECK(qc::repl::encode_entry("(1 +\n2)") == "(1 +\\n2)");
  CHECK(qc::repl::encode_entry("a\\n\\") == "a\\\\n\\\\");
  for (std::string entry : {"", "x", "(1 +\n\n2)", "\\", "\\n", "a\\\nb", "π√ε×"})
    CHECK(qc::repl::decode_entry(qc::repl::encode_entry(entry)) == entry);
  CHECK(qc::repl::decode_entry("a\\qb\\") == "a\\qb\\");  // an unknown escape stays as it is
}

TEST_CASE("the history file: created with its directories, appended to, trimmed to the limit", "[repl][history]") {
  TempDir dir;
  std::string path = dir.path() + "/a/b/quatcalc/history";
  HistoryFile file(path, 3);
  CHECK(file.load().empty());
  CHECK(!std::filesystem::exists(dir.path() + "/a"));  // reading creates nothing

  REQUIRE(file.append("1"));
  REQUIRE(file.append("(2 +\n3)"));
  CHECK(read_text(path) == "1\n(2 +\\n3)\n");
  CHECK((std::filesystem::status(path).permissions() & std::filesystem::perms::group_all) ==
        std::filesystem::perms::none);
  CHECK((std::filesystem::status(dir.path() + "/a/b").permissions() & std::filesystem::perms::others_all) ==
        std::filesystem::perms::none);

  REQUIRE(file.append("4"));
  REQUIRE(file.append("5"));
  REQUIRE(file.append("6"));
  CHECK(read_text(path) == "4\n5\n6\n");
  CHECK(file.load() == std::vector<std::string>{"4", "5", "6"});
  CHECK(HistoryFile(path, 2).load() == std::vector<std::string>{"5", "6"});  // the newest
  // the temporary file of each trim was renamed over the history
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() + "/a/b/quatcalc")) files += e.exists();
  CHECK(files == 1);
}

TEST_CASE("a torn last line is ignored, then cut off before the next entry", "[repl][history]") {
  TempDir dir;
  std::string path = dir.path() + "/history";
  std::ofstream(path, std::ios::binary) << "1\n2\n3 + (4";
  HistoryFile file(path, 100);
  CHECK(file.load() == std::vector<std::string>{"1", "2"});
  REQUIRE(file.append("5"));
  CHECK(read_text(path) == "1\n2\n5\n");
}

TEST_CASE("a file that cannot be written is reported and the session goes on", "[repl][history]") {
  TempDir dir;
  std::ofstream(dir.path() + "/plain-file") << "x";
  HistoryFile file(dir.path() + "/plain-file/history", 10);
  CHECK(!file.append("1"));
  CHECK(file.error().find("plain-file") != std::string::npos);
  History history(HistoryFile(dir.path() + "/plain-file/history", 10), 10);
  CHECK(history.record("1"));
  CHECK(history.record("2"));
  CHECK(history.entries() == std::vector<std::string>{"1", "2"});
}

TEST_CASE("a path that is a FIFO or a directory is unusable: never read or written", "[repl][history]") {
  TempDir dir;
  const std::string fifo = dir.path() + "/fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  HistoryFile file(fifo, 10);
  CHECK(file.load().empty());  // returns at once: no writer is waited for
  CHECK(file.unusable());
  CHECK(file.error() == fifo + " is not a regular file");
  CHECK(!file.append("1"));
  History history(HistoryFile(fifo, 10), 10);
  CHECK(history.record("1"));
  CHECK(history.entries() == std::vector<std::string>{"1"});
  HistoryFile directory(dir.path(), 10);
  CHECK(directory.load().empty());
  CHECK(directory.unusable());
  CHECK(std::filesystem::is_fifo(fifo));
}

TEST_CASE("two sessions appending at once interleave their entries and lose none", "[repl][history]") {
  TempDir dir;
  std::string path = dir.path() + "/quatcalc/history";
  append_concurrently(path, 1000, 4, 60);
  std::vector<std::string> lines = lines_of(read_text(path));
  CHECK(lines.size() == 240);
  check_interleaving(lines, 4);
}

TEST_CASE("writers at once while the file is trimmed keep it whole and bounded", "[repl][history]") {
  TempDir dir;
  std::string path = dir.path() + "/quatcalc/history";
  append_concurrently(path, 25, 4, 60);
  std::string text = read_text(path);
  std::vector<std::string> lines = lines_of(text);
  CHECK(lines.size() == 25);
  CHECK(text.back() == '\n');
  check_interleaving(lines, 4);
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path() + "/quatcalc")) files += e.exists();
  CHECK(files == 1);
}

TEST_CASE("the session's history skips blank entries and immediate repeats", "[repl][history]") {
  TempDir dir;
  std::string path = dir.path() + "/history";
  {
    History history(HistoryFile(path, 10), 10);
    CHECK(history.entries().empty());
    CHECK(history.record("1 + 1\n"));
    CHECK(!history.record("1 + 1"));
    CHECK(!history.record("1 + 1  \n"));
    CHECK(!history.record("\n"));
    CHECK(!history.record("  \t \n"));
    CHECK(history.record("(2 +\n3)\n"));
    CHECK(history.record("1 + 1\n"));
    CHECK(history.entries() == std::vector<std::string>{"1 + 1", "(2 +\n3)", "1 + 1"});
  }
  CHECK(read_text(path) == "1 + 1\n(2 +\\n3)\n1 + 1\n");
  History again(HistoryFile(path, 10), 10);
  CHECK(again.entries() == std::vector<std::string>{"1 + 1", "(2 +\n3)", "1 + 1"});
  CHECK(!again.record("1 + 1"));  // the repeat of the last stored entry
  History memory_only(std::nullopt, 2);
  CHECK(memory_only.record("a"));
  CHECK(memory_only.record("b"));
  CHECK(memory_only.record("c"));
  CHECK(memory_only.entries() == std::vector<std::string>{"b", "c"});
}

TEST_CASE("the history's place: XDG_STATE_HOME, else ~/.local/state", "[repl][history]") {
  const char* saved_state = std::getenv("XDG_STATE_HOME");
  const char* saved_home = std::getenv("HOME");
  std::string state = saved_state ? saved_state : "", home = saved_home ? saved_home : "";
  setenv("XDG_STATE_HOME", "/s", 1);
  setenv("HOME", "/h", 1);
  CHECK(qc::repl::default_history_path() == "/s/quatcalc/history");
  setenv("XDG_STATE_HOME", "relative", 1);  // the XDG spec: a relative path is to be ignored
  CHECK(qc::repl::default_history_path() == "/h/.local/state/quatcalc/history");
  unsetenv("XDG_STATE_HOME");
  CHECK(qc::repl::default_history_path() == "/h/.local/state/quatcalc/history");
  unsetenv("HOME");
  CHECK(!qc::repl::default_history_path());
  if (saved_state) setenv("XDG_STATE_HOME", state.c_str(), 1);
  if (saved_home) setenv("HOME", home.c_str(), 1);
}

TEST_CASE("history: at most max_history_bytes of entries, the newest, in the file and the session",
          "[repl][history][limits]") {
  TempDir dir;
  const std::string path = dir.path() + "/history";
  // 30 entries of 100000 bytes: each line is 100001 bytes with its newline, and 10 of them
  // (1000010 bytes) fit in 1 MiB (1048576) where 11 (1100011) do not
  REQUIRE(qc::repl::max_history_bytes == 1048576);
  {
    History history(HistoryFile(path, 1000), 1000);
    for (int n = 0; n < 30; ++n) history.record(std::string(99998, 'a') + std::to_string(n + 10));
    REQUIRE(history.entries().size() == 10);
    CHECK(history.entries().front().ends_with("30"));
    CHECK(history.entries().back().ends_with("39"));
  }
  std::vector<std::string> lines = lines_of(read_text(path));
  REQUIRE(lines.size() == 10);
  CHECK(lines.front().ends_with("30"));
  CHECK(lines.back().ends_with("39"));
  // a file made larger elsewhere is read back within the limit too
  std::ofstream(path, std::ios::app) << std::string(99998, 'b') << "40\n";
  std::vector<std::string> loaded = HistoryFile(path, 1000).load();
  REQUIRE(loaded.size() == 10);
  CHECK(loaded.front().ends_with("31"));
  CHECK(loaded.back().ends_with("40"));
}
