// The files draw, drawpath, :draw and :export write, through the real binary (lang/eval/files.hpp,
// quatcalc(1) FILES): a FIFO or a directory is an error at once, never a wait; a symbolic link is
// not written through; a read-only file is kept unless the write is forced; an existing file is
// replaced by a new one (rename), not rewritten in place.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "subprocess.hpp"
#include "terminal.hpp"

using qc::test::TempDir;

namespace {

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// A session on standard input; 60 s is far beyond what these few statements take, and a writer
// that waits on a FIFO ends there, failed, instead of hanging the suite.
qc::test::Completed session(const std::string& input) {
  return qc::test::run_process(qc::test::quatcalc_path(), {"--interactive", "--no-history"}, input, {"NO_COLOR=1"},
                               60);
}

mode_t mode_of(const std::string& path) {
  struct stat st {};
  REQUIRE(::lstat(path.c_str(), &st) == 0);
  return st.st_mode;
}

}  // namespace

TEST_CASE("files: a FIFO is an error of draw, :draw and :export, at once", "[files][robust]") {
  TempDir dir;
  const std::string svg = dir.path() + "/fifo.svg", html = dir.path() + "/fifo.html";
  REQUIRE(::mkfifo(svg.c_str(), 0600) == 0);
  REQUIRE(::mkfifo(html.c_str(), 0600) == 0);
  auto r = session("draw(k, \"" + svg + "\")\n:draw " + svg + " k\n:export " + html + "\n2+2\n");
  CHECK(r.status == 0);  // an interactive session exits 0
  CHECK(r.out.find("4\n") != std::string::npos);
  CHECK(r.err.find("[1]:1:1: error: cannot write '" + svg + "': it is a FIFO, not a regular file\n") !=
        std::string::npos);
  CHECK(r.err.find("[2]:1:") != std::string::npos);
  CHECK(r.err.find("[3]:1:9: error: cannot write '" + html + "': it is a FIFO, not a regular file\n") !=
        std::string::npos);
  CHECK(S_ISFIFO(mode_of(svg)));
  CHECK(S_ISFIFO(mode_of(html)));
}

TEST_CASE("files: a directory is an error too", "[files][robust]") {
  TempDir dir;
  const std::string svg = dir.path() + "/d.svg";
  std::filesystem::create_directory(svg);
  auto r = qc::test::run_process(qc::test::quatcalc_path(), {"-e", "draw(i, \"" + svg + "\")"}, {}, {"NO_COLOR=1"});
  CHECK(r.status == 1);
  CHECK(r.err.find("cannot write '" + svg + "': it is a directory, not a regular file") != std::string::npos);
}

TEST_CASE("files: a symbolic link is not written through, and the file it names is kept", "[files][robust]") {
  TempDir dir;
  const std::string target = dir.path() + "/target.txt", link = dir.path() + "/link.svg";
  write(target, "keep\n");
  REQUIRE(::symlink(target.c_str(), link.c_str()) == 0);
  auto r = qc::test::run_process(qc::test::quatcalc_path(), {"-e", "draw(i, \"" + link + "\")"}, {}, {"NO_COLOR=1"});
  CHECK(r.status == 1);
  CHECK(r.err.find("cannot write '" + link + "': it is a symbolic link, which quatcalc does not write through") !=
        std::string::npos);
  CHECK(read(target) == "keep\n");
  CHECK(S_ISLNK(mode_of(link)));
}

TEST_CASE("files: a read-only file is refused unless forced, and keeps its mode", "[files]") {
  TempDir dir;
  const std::string svg = dir.path() + "/ro.svg", html = dir.path() + "/ro.html";
  write(svg, "old\n");
  write(html, "old\n");
  REQUIRE(::chmod(svg.c_str(), 0444) == 0);
  REQUIRE(::chmod(html.c_str(), 0444) == 0);
  // refused even for root, who may write anything: the mode is what the user said
  auto r = session("draw(k, \"" + svg + "\")\n:export " + html + "\n");
  CHECK(r.err.find("[1]:1:1: error: cannot write '" + svg + "': the file is read-only; add \"force\" to replace it") !=
        std::string::npos);
  CHECK(r.err.find("[2]:1:9: error: cannot write '" + html + "': the file is read-only") != std::string::npos);
  CHECK(read(svg) == "old\n");
  CHECK(read(html) == "old\n");
  r = session("draw(k, \"" + svg + "\", \"force\")\n:draw force " + svg + " i\n:export force " + html + "\n");
  CHECK(r.err.empty());
  CHECK(r.out.find("\"" + svg + "\"\n> \"" + svg + "\"\n> wrote " + html) != std::string::npos);
  CHECK(read(svg).rfind("<?xml", 0) == 0);
  CHECK(read(html).rfind("<!DOCTYPE html>", 0) == 0);
  CHECK((mode_of(svg) & 07777) == 0444);
  CHECK((mode_of(html) & 07777) == 0444);
}

TEST_CASE("files: an existing file is replaced by a new one, with its mode", "[files]") {
  TempDir dir;
  const std::string svg = dir.path() + "/pic.svg", other_name = dir.path() + "/same-inode.svg";
  write(svg, "old\n");
  REQUIRE(::chmod(svg.c_str(), 0640) == 0);
  // a second name of the same file: written in place, it would change too; replaced, it keeps the old
  REQUIRE(::link(svg.c_str(), other_name.c_str()) == 0);
  auto r = qc::test::run_process(qc::test::quatcalc_path(), {"-e", "draw(i, \"" + svg + "\")"}, {}, {"NO_COLOR=1"});
  CHECK(r.status == 0);
  CHECK(read(svg).rfind("<?xml", 0) == 0);
  CHECK(read(other_name) == "old\n");
  CHECK((mode_of(svg) & 07777) == 0640);
  // nothing is left beside it (the temporary file was renamed)
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir.path())) ++files;
  CHECK(files == 2);
}
