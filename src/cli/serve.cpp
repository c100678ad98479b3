// The --serve loop. Each reply is the line print::StreamOutput writes in --format json, with the
// request's id put in front and the fields a front end needs that a script does not added at the
// end ("latex", "rendered"): one printer, whatever fields it grows (a picture's "svg", a value's
// "steps"), and the serve protocol only decorates its lines.
#include "cli/serve.hpp"

#include <signal.h>
#include <sys/types.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "lang/eval/commands.hpp"
#include "lang/eval/interpreter.hpp"
#include "print/stream_output.hpp"
#include "print/value.hpp"
#include "repl/completion.hpp"

namespace qc::cli {

namespace {

// ---- the requests: one JSON object a line ---------------------------------------------------

struct Field {
  std::string raw;                    // the value as written (a number, a string with its quotes)
  std::optional<std::string> string;  // the value, if a string
};

// A JSON object's members, read by recursive descent; nested values are kept raw, unread. Throws
// a message on anything that is not one JSON object.
class RequestReader {
 public:
  explicit RequestReader(std::string_view text) : s_(text) {}

  // The members read so far (the id of a request that turns out malformed after it).
  const std::map<std::string, Field>& members() const { return members_; }

  std::map<std::string, Field> object() {
    std::map<std::string, Field>& members = members_;
    blank();
    expect('{');
    blank();
    if (peek() == '}') {
      ++i_;
    } else {
      for (;;) {
        blank();
        std::string key = string();
        blank();
        expect(':');
        blank();
        std::size_t from = i_;
        std::optional<std::string> text;
        if (peek() == '"')
          text = string();
        else
          value();
        members[key] = Field{std::string(s_.substr(from, i_ - from)), text};
        blank();
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect('}');
        break;
      }
    }
    blank();
    if (i_ != s_.size()) fail("text after the object");
    return members;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::string("the request is not one JSON object: " + what + " at byte " + std::to_string(i_ + 1));
  }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  void expect(char c) {
    if (peek() != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  void blank() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\r' || s_[i_] == '\n')) ++i_;
  }
  void literal(std::string_view word) {
    if (s_.substr(i_, word.size()) != word) fail("unexpected character");
    i_ += word.size();
  }

  // Any JSON value, skipped; depth-limited so that a line of brackets cannot exhaust the stack.
  void value(int depth = 0) {
    if (depth > 64) fail("nested too deeply");
    char c = peek();
    if (c == '"') {
      string();
    } else if (c == '{' || c == '[') {
      char close = c == '{' ? '}' : ']';
      ++i_;
      blank();
      if (peek() == close) {
        ++i_;
        return;
      }
      for (;;) {
        blank();
        if (c == '{') {
          string();
          blank();
          expect(':');
          blank();
        }
        value(depth + 1);
        blank();
        if (peek() == ',') {
          ++i_;
          continue;
        }
        expect(close);
        return;
      }
    } else if (c == 't') {
      literal("true");
    } else if (c == 'f') {
      literal("false");
    } else if (c == 'n') {
      literal("null");
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      number();
    } else {
      fail("unexpected character");
    }
  }

  // -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?, so that an id echoed as written is JSON
  void number() {
    auto digits = [&] {
      std::size_t from = i_;
      while (peek() >= '0' && peek() <= '9') ++i_;
      if (i_ == from) fail("a malformed number");
    };
    if (peek() == '-') ++i_;
    if (peek() == '0')
      ++i_;
    else
      digits();
    if (peek() == '.') {
      ++i_;
      digits();
    }
    if (peek() == 'e' || peek() == 'E') {
      ++i_;
      if (peek() == '+' || peek() == '-') ++i_;
      digits();
    }
  }

  static void utf8(std::string& out, unsigned long cp) {
    if (cp < 0x80) {
      out += static_cast<char>(cp);
    } else if (cp < 0x800) {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  unsigned long hex4() {
    if (i_ + 4 > s_.size()) fail("a short \\u escape");
    unsigned long v = 0;
    for (int k = 0; k < 4; ++k) {
      char c = s_[i_++];
      int d = c >= '0' && c <= '9'   ? c - '0'
              : c >= 'a' && c <= 'f' ? c - 'a' + 10
              : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                     : -1;
      if (d < 0) fail("a bad \\u escape");
      v = v * 16 + static_cast<unsigned long>(d);
    }
    return v;
  }

  std::string string() {
    expect('"');
    std::string out;
    for (;;) {
      if (i_ >= s_.size()) fail("an unterminated string");
      char c = s_[i_++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("a control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (i_ >= s_.size()) fail("an unterminated string");
      char e = s_[i_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned long cp = hex4();
          if (cp >= 0xD800 && cp < 0xDC00 && s_.substr(i_, 2) == "\\u") {
            i_ += 2;
            unsigned long low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("a lone surrogate");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          } else if (cp >= 0xD800 && cp < 0xE000) {
            fail("a lone surrogate");
          }
          utf8(out, cp);
          break;
        }
        default: fail("a bad escape");
      }
    }
  }

  std::string_view s_;
  std::size_t i_ = 0;
  std::map<std::string, Field> members_;
};

// ---- the replies ----------------------------------------------------------------------------

std::atomic<bool> g_interrupt{false};

extern "C" void on_interrupt(int) { g_interrupt.store(true); }

// Code points in text[0, bytes): UTF-8 lead bytes counted.
std::size_t code_points(std::string_view text, std::size_t bytes) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < bytes && i < text.size(); ++i)
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++n;
  return n;
}

// The byte offset of code point `n` of `text` (its size if the text is shorter).
std::size_t byte_offset(std::string_view text, std::size_t n) {
  std::size_t seen = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      if (seen == n) return i;
      ++seen;
    }
  }
  return text.size();
}

class Server {
 public:
  Server(lang::Session& session, std::FILE* out) : session_(session), out_(out) {}

  bool failed() const { return failed_; }

  void request(const std::string& line) {
    std::string id = "null";
    int errors = 0;
    RequestReader reader(line);
    try {
      std::map<std::string, Field> req;
      try {
        req = reader.object();
      } catch (const std::string&) {
        if (auto it = reader.members().find("id"); it != reader.members().end()) id = it->second.raw;
        throw;
      }
      if (auto it = req.find("id"); it != req.end()) id = it->second.raw;
      if (const std::string* code = text_of(req, "code")) {
        errors = run(id, *code);
      } else if (const std::string* text = text_of(req, "complete")) {
        std::size_t cursor = text->size();
        if (auto it = req.find("cursor"); it != req.end()) cursor = byte_offset(*text, cursor_value(it->second.raw));
        complete(id, *text, cursor);
      } else if (const std::string* name = text_of(req, "inspect")) {
        inspect(id, *name);
      } else {
        throw std::string("the request has none of \"code\", \"complete\" and \"inspect\" as a string");
      }
    } catch (const std::string& why) {
      reply(id, "\"error\": " + print::json_string(why));
      errors = 1;
    }
    reply(id, "\"done\": true, \"errors\": " + std::to_string(errors));
  }

 private:
  // Jupyter's front ends ask for a request's replies as they come: each line is flushed.
  void emit(const std::string& line) {
    if (failed_) return;
    if (std::fwrite(line.data(), 1, line.size(), out_) != line.size() || std::fflush(out_) != 0) {
      failed_ = true;
      std::fprintf(stderr, "quatcalc: cannot write to standard output: %s\n", std::strerror(errno));
    }
  }
  void reply(const std::string& id, const std::string& members) { emit("{\"id\": " + id + ", " + members + "}\n"); }

  static const std::string* text_of(const std::map<std::string, Field>& req, const char* key) {
    auto it = req.find(key);
    if (it == req.end()) return nullptr;
    if (!it->second.string) throw std::string("\"") + key + "\" must be a string";
    return &*it->second.string;
  }

  static std::size_t cursor_value(const std::string& raw) {
    char* end = nullptr;
    long n = std::strtol(raw.c_str(), &end, 10);
    if (raw.empty() || *end != '\0' || n < 0) throw std::string("\"cursor\" must be a count of code points");
    return static_cast<std::size_t>(n);
  }

  // An Output that hands each --format json line to the Server, decorated.
  class Decorator : public lang::Output {
   public:
    Decorator(Server& server, const std::string& id) : server_(server), id_(id) {}
    void value(const lang::Value& v) override {
      std::string latex = print::format_value(v, latex_style());
      forward([&](print::StreamOutput& o) { o.value(v); }, ", \"latex\": " + print::json_string(latex));
    }
    void named_value(const std::string& name, const lang::Value& v) override {
      forward([&](print::StreamOutput& o) { o.named_value(name, v); }, "");
    }
    // an assignment's steps and cost (under :steps on, :cost on): {"name", "steps", "cost"}
    void assignment_trace(const std::string& name) override {
      forward([&](print::StreamOutput& o) { o.assignment_trace(name); }, "");
    }
    void text(std::string_view text) override {
      forward([&](print::StreamOutput& o) { o.text(text); }, "");
    }
    void diagnostic(const diag::Source& source, const diag::Diagnostic& d) override {
      std::string rendered = diag::render(source, d, false);
      forward([&](print::StreamOutput& o) { o.diagnostic(source, d); },
              ", \"rendered\": " + print::json_string(rendered));
    }
    bool failed() const override { return server_.failed(); }

   private:
    print::Style latex_style() const {
      lang::Settings latex = server_.session_.settings;
      latex.format = lang::OutputFormat::latex;
      return print::style_for(latex);
    }

    // Runs `write` on a StreamOutput in --format json into memory, then sends each line it
    // wrote with the id in front and `extra` members at the end.
    template <class Write>
    void forward(Write write, const std::string& extra) {
      std::string lines;
      {
        char* buffer = nullptr;
        std::size_t size = 0;
        std::FILE* memory = open_memstream(&buffer, &size);
        if (memory == nullptr) throw std::bad_alloc();
        // closed and freed however `write` ends; what it wrote is kept
        struct Memory {
          std::FILE* file;
          char*& buffer;
          std::size_t& size;
          std::string& into;
          ~Memory() {
            std::fclose(file);
            if (buffer != nullptr) into.assign(buffer, size);
            std::free(buffer);
          }
        } guard{memory, buffer, size, lines};
        // whatever :format said, the protocol is JSON; the user's format is back afterwards
        struct JsonFor {
          lang::Settings& settings;
          lang::OutputFormat saved;
          explicit JsonFor(lang::Settings& s) : settings(s), saved(s.format) {
            settings.format = lang::OutputFormat::json;
          }
          ~JsonFor() { settings.format = saved; }
        } json(server_.session_.settings);
        print::StreamOutput out(server_.session_, memory, memory, false);
        out.set_index(false);
        write(out);
      }
      std::size_t from = 0;
      while (from < lines.size()) {
        std::size_t nl = lines.find('\n', from);
        if (nl == std::string::npos) nl = lines.size();
        std::string object = lines.substr(from, nl - from);
        from = nl + 1;
        if (object.size() < 2 || object.front() != '{' || object.back() != '}') continue;
        object.pop_back();
        server_.emit("{\"id\": " + id_ + ", " + object.substr(1) + extra + "}\n");
      }
    }

    Server& server_;
    const std::string& id_;
  };

  int run(const std::string& id, const std::string& code) {
    ++cells_;
    g_interrupt.store(false);
    std::string name = std::to_string(cells_);
    name.insert(name.begin(), '[');
    name.push_back(']');
    auto source = std::make_shared<const diag::Source>(std::move(name), code);
    Decorator out(*this, id);
    return lang::run(session_, source, out).errors;
  }

  void complete(const std::string& id, const std::string& text, std::size_t cursor) {
    // the line the cursor is on, and the word before it as the REPL's Tab delimits it
    std::size_t line_start = text.rfind('\n', cursor == 0 ? 0 : cursor - 1);
    line_start = line_start == std::string::npos || cursor == 0 ? 0 : line_start + 1;
    std::string_view line = std::string_view(text).substr(line_start);
    line = line.substr(0, line.find('\n'));
    std::size_t end = cursor - line_start;
    std::size_t start = repl::word_start(line, end);
    repl::Completion c = repl::complete(session_, line, start, end);
    std::string matches;
    for (std::string& m : c.matches) {
      if (c.matches.size() == 1 && c.append != '\0') m += c.append;
      matches += (matches.empty() ? "" : ", ") + print::json_string(m);
    }
    reply(id, "\"matches\": [" + matches + "], \"cursor_start\": " +
                  std::to_string(code_points(text, line_start + start)) +
                  ", \"cursor_end\": " + std::to_string(code_points(text, line_start + end)));
  }

  void inspect(const std::string& id, const std::string& name) {
    std::string help = lang::help_text(name);
    reply(id,
          std::string("\"found\": ") + (help.empty() ? "false" : "true") + ", \"help\": " + print::json_string(help));
  }

  lang::Session& session_;
  std::FILE* out_;
  int cells_ = 0;
  bool failed_ = false;
};

// A request line as read: without its line end; a blank one is none.
bool request_of(std::string& line) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line.find_first_not_of(" \t") != std::string::npos;
}

}  // namespace

int serve(lang::Session& session) {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  action.sa_flags = SA_RESTART;
  sigemptyset(&action.sa_mask);
  struct sigaction saved {};
  sigaction(SIGINT, &action, &saved);
  session.interrupt = &g_interrupt;

  Server server(session, stdout);
  char* line = nullptr;
  std::size_t capacity = 0;
  ssize_t n;
  while (!server.failed() && !session.quit_requested && (n = ::getline(&line, &capacity, stdin)) >= 0) {
    std::string request(line, static_cast<std::size_t>(n));
    if (request_of(request)) server.request(request);
  }
  std::free(line);
  session.interrupt = nullptr;
  sigaction(SIGINT, &saved, nullptr);
  return server.failed() ? 2 : 0;
}

void serve_text(lang::Session& session, std::string_view input, std::FILE* out) {
  Server server(session, out);
  while (!input.empty() && !server.failed() && !session.quit_requested) {
    std::size_t end = input.find('\n');
    std::string request(input.substr(0, end));
    input.remove_prefix(end == std::string_view::npos ? input.size() : end + 1);
    if (request_of(request)) server.request(request);
  }
}

}  // namespace qc::cli
