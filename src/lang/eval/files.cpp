// Writing a named file whole, by a temporary file and rename(2) (see files.hpp for the rules).
#include "lang/eval/files.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace qc::lang {

namespace {

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw FileError("cannot write '" + path + "': " + why);
}

const char* kind_of_file(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISDIR(mode)) return "a directory";
  return "something else";
}

std::string directory_of(const std::string& path) {
  std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

bool write_all(int fd, std::string_view text) {
  while (!text.empty()) {
    ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

void write_file(const std::string& path, std::string_view contents, bool force) {
  if (path.empty() || path.back() == '/') refuse(path, "the name is not a file's");
  struct stat named {};
  mode_t mode = 0;
  if (::lstat(path.c_str(), &named) == 0) {
    if (S_ISLNK(named.st_mode))
      refuse(path, "it is a symbolic link, which quatcalc does not write through; name the file it points to");
    if (!S_ISREG(named.st_mode))
      refuse(path, std::string("it is ") + kind_of_file(named.st_mode) + ", not a regular file");
    // read-only: no write permission for its owner (as root may write anything, the mode is what
    // the user said), or none for this user
    const bool read_only = (named.st_mode & S_IWUSR) == 0 || ::access(path.c_str(), W_OK) != 0;
    if (read_only && !force)
      refuse(path, "the file is read-only; add \"" + std::string(k_force_word) + "\" to replace it");
    mode = named.st_mode & 07777;
  } else if (errno != ENOENT) {
    refuse(path, std::strerror(errno));
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    mode = 0666 & ~mask;
  }

  // the temporary file beside the target (a rename only replaces within one file system)
  std::string dir = directory_of(path);
  std::string base = path.substr(path.rfind('/') == std::string::npos ? 0 : path.rfind('/') + 1);
  std::string temp = (dir == "/" ? "" : dir) + "/." + base + ".XXXXXX";
  int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) refuse(path, std::strerror(errno));
  bool ok = ::fchmod(fd, mode) == 0 && write_all(fd, contents);
  int error = errno;
  if (::close(fd) != 0 && ok) {
    ok = false;
    error = errno;
  }
  if (ok && ::rename(temp.c_str(), path.c_str()) != 0) {
    ok = false;
    error = errno;
  }
  if (!ok) {
    ::unlink(temp.c_str());
    refuse(path, std::strerror(error));
  }
}

}  // namespace qc::lang
