// Scratch space for tests, which write files only there: a temporary directory removed with
// everything in it when the object goes, and a scope that runs in it as the working directory
// (for code that writes where it is run, as draw(..., "rotation.svg") does).
#pragma once

#include <filesystem>
#include <string>

namespace qc::test {

class TempDir {
 public:
  TempDir();  // under $TMPDIR (when absolute), else /tmp
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The working directory is `dir` while this object lives, and the previous one after.
class InDirectory {
 public:
  explicit InDirectory(const std::string& dir);
  ~InDirectory();
  InDirectory(const InDirectory&) = delete;
  InDirectory& operator=(const InDirectory&) = delete;

 private:
  std::filesystem::path previous_;
};

}  // namespace qc::test
