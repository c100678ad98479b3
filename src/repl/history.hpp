// The REPL's history: the entries of past sessions, kept in one file that several sessions may
// share and that a crash must not damage.
//
// The file holds one entry a line, oldest first; an entry continued over several lines (an open
// bracket) stays one entry, its newlines written "\n" and its backslashes "\\". Every change is
// made under an exclusive flock(2): an accepted entry is appended with one write(2) to a descriptor
// opened O_APPEND, and when the file holds more than the limit, its newest entries are written to
// a temporary file in the same directory, which then replaces it by rename(2). A reader or writer
// that finds, once it holds the lock, that the path names another file (a rename happened while it
// waited) locks the new one instead. So a crash leaves the old file or the new one, never half of
// one, and two sessions at once only interleave their entries. A last line without its newline (a
// torn write) is ignored on reading and cut off before the next append.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace qc::repl {

// Besides the limit on entries, the history (the file and the session's) keeps at most this many
// bytes of them, the newest: a session of long pasted entries cannot make the file grow without end.
inline constexpr std::size_t max_history_bytes = std::size_t{1} << 20;

// $XDG_STATE_HOME/quatcalc/history if XDG_STATE_HOME is an absolute path, else
// $HOME/.local/state/quatcalc/history; nullopt if neither variable helps.
std::optional<std::string> default_history_path();

// The line an entry is stored as, and back.
std::string encode_entry(std::string_view entry);
std::string decode_entry(std::string_view line);

class HistoryFile {
 public:
  HistoryFile(std::string path, std::size_t limit) : path_(std::move(path)), limit_(limit) {}

  // The stored entries, oldest first, at most the limit (the newest); empty if there is no file.
  // A path that names a FIFO, a device or a directory makes the file unusable(): nothing is read
  // from it or written to it, and error() says why.
  std::vector<std::string> load();
  bool unusable() const { return unusable_; }

  // Appends an entry, creating the directories (mode 0700) and the file (0600) if need be, and
  // trims the file to the limit. On failure returns false and error() says why.
  bool append(std::string_view entry);

  const std::string& path() const { return path_; }
  const std::string& error() const { return error_; }

 private:
  bool fail(const std::string& what);

  std::string path_;
  std::size_t limit_;
  std::string error_;
  bool unusable_ = false;
};

// The session's view of the history: what has been recorded, for recall, and the file (if any)
// that each new entry is written to.
class History {
 public:
  // Without a file, entries are kept for this session only.
  History(std::optional<HistoryFile> file, std::size_t limit);

  // The entries read at the start, oldest first.
  const std::vector<std::string>& entries() const { return entries_; }

  // Records an accepted entry (trailing newlines and blanks dropped) unless it is blank or the
  // same as the entry before it; returns whether it was recorded. A file that cannot be written
  // is reported once on stderr, and the session goes on without it; an unusable() one is reported
  // at the start, and never opened again.
  bool record(std::string_view entry);

 private:
  void warn();
  std::optional<HistoryFile> file_;
  std::size_t limit_;
  std::vector<std::string> entries_;
  bool warned_ = false;
};

}  // namespace qc::repl
