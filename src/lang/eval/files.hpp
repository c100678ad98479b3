// The one way quatcalc writes a file a user named (draw, drawpath, :draw, :export): the file is
// written whole to a temporary file beside it and renamed over the name, so that a reader sees the
// old file or the new one, never half of one, and nothing the name points at is opened for
// writing. What the name may be, as quatcalc(1) says under FILES:
//   - nothing yet (a new file, created with the umask's permissions), or a regular file, whose
//     permissions the new one keeps;
//   - not a FIFO, a device, a socket or a directory: opening a FIFO would wait for a reader
//     forever, and such a target is not a file a picture belongs in;
//   - not a symbolic link: the link is not followed (a link planted where a picture is written,
//     in a shared directory, must not redirect the write); name the file it points to instead;
//   - not read-only (no write permission for its owner, or none for this user) unless forced:
//     draw(…, "force"), :draw force FILE.svg EXPR, :export force FILE.html.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace qc::lang {

// Why a file was not written: the message says which rule above it broke ("cannot write 'a.svg':
// it is a FIFO, not a regular file").
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The word that lets a write replace a read-only file.
inline constexpr std::string_view k_force_word = "force";

// Writes all of `text` to `fd`, again after EINTR; false on an error (errno says which).
bool write_all(int fd, std::string_view text);

// Writes `contents` to `path` by the rules above; throws FileError.
void write_file(const std::string& path, std::string_view contents, bool force);

}  // namespace qc::lang
