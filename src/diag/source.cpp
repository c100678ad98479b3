// Line table and byte-to-location mapping for a Source. Columns count code points by counting the
// bytes that are not UTF-8 continuation bytes (10xxxxxx); the lexer has already rejected input that
// is not UTF-8, and on such input this still gives a column near the offending byte.
#include "diag/source.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <utility>

namespace qc::diag {
namespace {

constexpr std::string_view byte_order_mark = "\xEF\xBB\xBF";

int count_code_points(std::string_view bytes) {
  return static_cast<int>(std::count_if(bytes.begin(), bytes.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  }));
}

}  // namespace

Source::Source(std::string name, std::string text) : name_(std::move(name)), text_(std::move(text)) {
  if (text_.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("source text '" + name_ + "' is larger than 4 GiB");
  }
  const auto size = static_cast<std::uint32_t>(text_.size());
  line_starts_.push_back(text_.starts_with(byte_order_mark) ? byte_order_mark.size() : 0);
  for (std::uint32_t i = 0; i < size; ++i) {
    if (text_[i] == '\n' && i + 1 < size) line_starts_.push_back(i + 1);
  }
}

Source::Source(std::string name, std::string text, int first_line) : Source(std::move(name), std::move(text)) {
  line_offset_ = first_line - 1;
}

Location Source::locate(std::uint32_t byte) const {
  byte = std::min(byte, static_cast<std::uint32_t>(text_.size()));
  const auto after = std::upper_bound(line_starts_.begin(), line_starts_.end(), byte);
  if (after == line_starts_.begin()) return {1 + line_offset_, 1};  // inside the byte order mark
  const int line = static_cast<int>(after - line_starts_.begin());
  const std::string_view content = own_line(line);
  const std::uint32_t start = line_starts_[line - 1];
  const std::uint32_t stop = std::min(byte, start + static_cast<std::uint32_t>(content.size()));
  const std::string_view text(text_);
  int column = 0;
  if (memo_.line != line) {
    column = 1 + count_code_points(content.substr(0, stop - start));
  } else if (stop >= memo_.byte) {
    // from the memo forwards or backwards: the bytes between, not the line up to `stop`
    column = memo_.column + count_code_points(text.substr(memo_.byte, stop - memo_.byte));
  } else {
    column = memo_.column - count_code_points(text.substr(stop, memo_.byte - stop));
  }
  memo_ = {stop, line, column};
  return {line + line_offset_, column};
}

std::string_view Source::line_text(int line) const { return own_line(line - line_offset_); }

std::string_view Source::own_line(int line) const {
  if (line < 1 || line > line_count()) return {};
  const std::size_t begin = line_starts_[line - 1];
  const std::size_t end = line < line_count() ? line_starts_[line] : text_.size();
  std::string_view content(text_.data() + begin, end - begin);
  if (content.ends_with('\n')) content.remove_suffix(1);
  if (content.ends_with('\r')) content.remove_suffix(1);
  return content;
}

std::size_t display_width(std::string_view text) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    auto c = static_cast<unsigned char>(text[i]);
    bool continuation = (c & 0xC0) == 0x80;
    bool combining = c == 0xCC || (c == 0xCD && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) < 0xB0);
    if (!continuation && !combining) ++w;
  }
  return w;
}

CodePoint decode(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t i) { return i < text.size() ? static_cast<unsigned char>(text[i]) : 0u; };
  const unsigned lead = byte(at);
  if (lead < 0x80) return {lead, 1};
  std::uint32_t length = 0;
  char32_t value = 0;
  unsigned low = 0x80;
  unsigned high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2, value = lead & 0x1F;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3, value = lead & 0x0F;
    if (lead == 0xE0) low = 0xA0;
    if (lead == 0xED) high = 0x9F;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4, value = lead & 0x07;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;
  } else {
    return {0, 0};
  }
  for (std::uint32_t i = 1; i < length; ++i) {
    const unsigned next = byte(at + i);
    if (next < low || next > high) return {0, 0};
    low = 0x80, high = 0xBF;
    value = (value << 6) | (next & 0x3F);
  }
  return {value, length};
}

}  // namespace qc::diag
