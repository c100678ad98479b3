// The history file: locked appends, trimming by rename, and the session's record of entries (see
// history.hpp for the file's format and why it survives crashes and concurrent sessions).
#include "repl/history.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "lang/eval/files.hpp"

namespace qc::repl {

namespace {

// open_locked's result for a path that names something other than a regular file.
constexpr int not_regular = -2;

// A descriptor for `path` holding `lock`, on the file the path names now: a trim may have renamed
// a new file over the one opened while this process waited for the lock. A FIFO or a device is
// not_regular: it is opened without blocking (a FIFO with no writer would wait forever) and closed
// again before anything reads it.
int open_locked(const std::string& path, int flags, int lock) {
  for (;;) {
    int fd = ::open(path.c_str(), flags | O_CLOEXEC | O_NONBLOCK, 0600);
    if (fd < 0) return -1;
    struct stat opened {};
    if (::fstat(fd, &opened) != 0 || !S_ISREG(opened.st_mode)) {
      ::close(fd);
      return not_regular;
    }
    int r;
    do r = ::flock(fd, lock);
    while (r != 0 && errno == EINTR);
    struct stat held {}, named {};
    if (r == 0 && ::fstat(fd, &held) == 0 && ::stat(path.c_str(), &named) == 0 && held.st_dev == named.st_dev &&
        held.st_ino == named.st_ino)
      return fd;
    int saved = errno;
    ::close(fd);
    if (r != 0) {
      errno = saved;
      return -1;
    }
  }
}

bool read_all(int fd, std::string& text) {
  text.clear();
  char buffer[65536];
  off_t at = 0;
  for (;;) {
    ssize_t n = ::pread(fd, buffer, sizeof buffer, at);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    if (n == 0) return true;
    text.append(buffer, static_cast<std::size_t>(n));
    at += n;
  }
}

// The index of the first of the newest `lines` that fit both limits (each line with its newline).
std::size_t newest_within(const std::vector<std::string_view>& lines, std::size_t limit) {
  std::size_t first = lines.size(), bytes = 0;
  while (first > 0 && lines.size() - first < limit && bytes + lines[first - 1].size() + 1 <= max_history_bytes)
    bytes += lines[--first].size() + 1;
  return first;
}

// The complete lines of `text` (a last line without '\n' is a torn write and not one of them).
std::vector<std::string_view> complete_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string_view::npos; begin = end + 1)
    lines.push_back(text.substr(begin, end - begin));
  return lines;
}

bool make_directories(const std::string& dir) {
  std::size_t slash = 0;
  while ((slash = dir.find('/', slash + 1)) != std::string::npos) {
    std::string part = dir.substr(0, slash);
    if (::mkdir(part.c_str(), 0700) != 0 && errno != EEXIST) return false;
  }
  return ::mkdir(dir.c_str(), 0700) == 0 || errno == EEXIST;
}

std::string directory_of(const std::string& path) {
  std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

std::optional<std::string> default_history_path() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state != nullptr && state[0] == '/') return std::string(state) + "/quatcalc/history";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] == '/') return std::string(home) + "/.local/state/quatcalc/history";
  return std::nullopt;
}

std::string encode_entry(std::string_view entry) {
  std::string line;
  for (char c : entry) {
    if (c == '\\') {
      line += "\\\\";
    } else if (c == '\n') {
      line += "\\n";
    } else {
      line += c;
    }
  }
  return line;
}

std::string decode_entry(std::string_view line) {
  std::string entry;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == '\\' && i + 1 < line.size() && (line[i + 1] == 'n' || line[i + 1] == '\\')) {
      entry += line[++i] == 'n' ? '\n' : '\\';
    } else {
      entry += line[i];
    }
  }
  return entry;
}

bool HistoryFile::fail(const std::string& what) {
  error_ = what + " " + path_ + ": " + std::strerror(errno);
  return false;
}

std::vector<std::string> HistoryFile::load() {
  std::vector<std::string> entries;
  int fd = open_locked(path_, O_RDONLY, LOCK_SH);
  if (fd == not_regular) {
    unusable_ = true;
    error_ = path_ + " is not a regular file";
    return entries;
  }
  if (fd < 0) return entries;  // no file yet, or none we may read: an empty history
  std::string text;
  bool ok = read_all(fd, text);
  ::close(fd);
  if (!ok) return entries;
  std::vector<std::string_view> lines = complete_lines(text);
  for (std::size_t i = newest_within(lines, limit_); i < lines.size(); ++i)
    if (!lines[i].empty() && lines[i].find('\0') == std::string_view::npos) entries.push_back(decode_entry(lines[i]));
  return entries;
}

bool HistoryFile::append(std::string_view entry) {
  if (!make_directories(directory_of(path_))) return fail("cannot create the directory of");
  if (unusable_) return false;
  int fd = open_locked(path_, O_RDWR | O_CREAT | O_APPEND, LOCK_EX);
  if (fd == not_regular) {
    unusable_ = true;
    error_ = path_ + " is not a regular file";
    return false;
  }
  if (fd < 0) return fail("cannot open");
  std::string text;
  if (!read_all(fd, text)) {
    ::close(fd);
    return fail("cannot read");
  }
  // A torn last line (a crash in the middle of a write) is cut off, so that it cannot run into this
  // entry.
  std::size_t kept = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
  if (kept < text.size()) {
    if (::ftruncate(fd, static_cast<off_t>(kept)) != 0) {
      ::close(fd);
      return fail("cannot truncate");
    }
    text.resize(kept);
  }
  std::string line = encode_entry(entry) + "\n";
  if (!lang::write_all(fd, line)) {
    ::close(fd);
    return fail("cannot write");
  }
  text += line;

  std::vector<std::string_view> lines = complete_lines(text);
  if (std::size_t first = newest_within(lines, limit_); first > 0) {
    std::string newest;
    for (std::size_t i = first; i < lines.size(); ++i) (newest += lines[i]) += '\n';
    std::string temp = path_ + ".XXXXXX";
    int out = ::mkstemp(temp.data());
    if (out < 0) {
      ::close(fd);
      return fail("cannot create a temporary file next to");
    }
    bool written = lang::write_all(out, newest) && ::fsync(out) == 0;
    written = ::close(out) == 0 && written;
    if (!written || ::rename(temp.c_str(), path_.c_str()) != 0) {
      int saved = errno;
      ::unlink(temp.c_str());
      ::close(fd);
      errno = saved;
      return fail("cannot replace");
    }
  }
  ::close(fd);  // releases the lock, after the rename: a waiter then finds the new file
  return true;
}

History::History(std::optional<HistoryFile> file, std::size_t limit) : file_(std::move(file)), limit_(limit) {
  if (!file_) return;
  entries_ = file_->load();
  if (file_->unusable()) warn();
}

void History::warn() {
  std::fprintf(stderr, "quatcalc: history not saved: %s\n", file_->error().c_str());
  warned_ = true;
}

bool History::record(std::string_view entry) {
  while (!entry.empty() && (entry.back() == '\n' || entry.back() == ' ' || entry.back() == '\t' ||
                            entry.back() == '\r'))
    entry.remove_suffix(1);
  if (entry.find_first_not_of(" \t\r\n") == std::string_view::npos) return false;
  if (!entries_.empty() && entries_.back() == entry) return false;
  entries_.emplace_back(entry);
  std::size_t bytes = 0;
  for (const std::string& e : entries_) bytes += e.size() + 1;
  while (entries_.size() > 1 && (entries_.size() > limit_ || bytes > max_history_bytes)) {
    bytes -= entries_.front().size() + 1;
    entries_.erase(entries_.begin());
  }
  if (file_ && !warned_ && !file_->append(entry)) warn();
  return true;
}

}  // namespace qc::repl
