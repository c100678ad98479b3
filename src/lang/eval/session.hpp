// The state of one quatcalc session: the number context, the settings the :commands change,
// the variables and user functions. Passed by reference; nothing of it is global.
#pragma once

#include <atomic>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diag/source.hpp"
#include "lang/ast.hpp"
#include "lang/eval/choices.hpp"
#include "lang/eval/trace.hpp"
#include "lang/eval/picture.hpp"
#include "lang/eval/value.hpp"

namespace qc::lang {

struct Settings {
  bool approximate = false;  // :mode approx — literals and results as doubles
  int digits = 15;           // significant digits of a decimal
  Notation notation = Notation::pair;
  OutputFormat format = OutputFormat::unicode;
  bool rationalize = false;  // √2/2 rather than the document's 1/√2
  bool degrees = false;      // :angles deg — euler, angle, rotvec, screw print their angles in degrees
  bool steps = false;        // :steps on — each statement shows its worked steps
  bool cost = false;         // :cost on — each value shows the operations its formulas used
  Order order = Order::wxyz; // :order xyzw — quaternions scalar-last in tuples, CSV and JSON
  bool wrap = true;          // a long value over several lines (--no-wrap, and stdout not a terminal: one)
};

// The transcript keeps what a session did, statement by statement (its input, its values, its
// pictures, its errors, its worked steps and counts) and the comments around it, for :export.
// An item is one kind of thing shown; a later kind is one more enumerator and the page writer's
// case for it.
struct TranscriptItem {
  enum class Kind { value, picture, error, trace };
  Kind kind = Kind::value;
  std::optional<Value> value;  // a value
  std::string text;            // a picture's SVG, an error's "L:C: error: message"
  std::string path;            // a picture's file
  Settings settings;           // a value's: the settings it was printed with (:notation may change later)
  StatementTrace trace;        // a trace's worked steps and counts, shown before the value
};

// The comment lines before a statement, as the page shows them: a line `## words` is a heading,
// the others prose; the notes of the example runner (`# expect…`, `# step:`) are left out.
struct TranscriptEntry {
  std::string input;                // the statement as typed; empty for comments alone (at the end)
  std::vector<TranscriptItem> items;
  std::vector<std::string> prose;   // the comments before it, each without its first '#'
  std::string remark;               // a comment on the statement's own line, after it
};

// The session's statements for :export, the newest kept: at most max_entries entries and
// max_bytes of what they hold (inputs, comments, pictures' SVG, error texts, steps' formulas; a
// value counts k_value_bytes). Past either, the oldest entries go (and, of one statement that alone
// holds more, its oldest items); the page says how many went.
class Transcript {
 public:
  static constexpr std::size_t max_entries = 10000;
  static constexpr std::size_t max_bytes = std::size_t{32} << 20;
  static constexpr std::size_t k_value_bytes = 64;

  // a statement's entry, its input as typed (empty: the comments alone, after the last statement)
  void start(std::string input, std::vector<std::string> prose = {});
  void add(TranscriptItem item);        // to the statement's entry
  void set_remark(std::string remark);  // the last entry's comment on its own line
  void drop_last();                     // the last entry's statement (:export's own); its comments stay
  const std::deque<TranscriptEntry>& entries() const { return entries_; }
  std::deque<TranscriptEntry>::const_iterator begin() const { return entries_.begin(); }
  std::deque<TranscriptEntry>::const_iterator end() const { return entries_.end(); }
  std::size_t size() const { return entries_.size(); }
  bool empty() const { return entries_.empty(); }
  const TranscriptEntry& operator[](std::size_t i) const { return entries_[i]; }
  const TranscriptEntry& front() const { return entries_.front(); }
  const TranscriptEntry& back() const { return entries_.back(); }
  std::size_t dropped_entries() const { return dropped_entries_; }
  std::size_t dropped_items() const { return dropped_items_; }
  std::size_t bytes() const { return bytes_; }

 private:
  static std::size_t size_of(const TranscriptItem& item);
  static std::size_t size_of(const TranscriptEntry& entry);  // with its items
  void trim();
  std::deque<TranscriptEntry> entries_;
  std::size_t bytes_ = 0, dropped_entries_ = 0, dropped_items_ = 0;
};

// The pictures of one statement, for --format json's "svg": at most this many bytes of SVG; past
// them the oldest go, with a note (each is still written to its file).
inline constexpr std::size_t max_statement_picture_bytes = std::size_t{32} << 20;

// What one statement may spend, across the bodies of the user functions it calls: nodes nested
// (each costs stack; a tree the parser allowed, run in a call the call limit allowed, could
// still exhaust it) and nodes evaluated (f1(x) = f0(x) + f0(x), …, f30(1) doubles its work with
// every function). The depth is also cut short when half the stack's size (getrlimit) is used,
// whichever comes first: a sanitizer build or a small `ulimit -s` holds fewer levels.
inline constexpr int max_eval_depth = 2000;
inline constexpr long max_eval_steps = 10'000'000;

struct EvalLimits {
  int max_depth = max_eval_depth;
  long max_steps = max_eval_steps;  // the fuzz target lowers it, to keep each input quick
};

struct UserFunction {
  std::vector<std::string> params;
  std::shared_ptr<const Expr> body;
  std::shared_ptr<const diag::Source> source;  // the text the body's spans point into
};

class Session {
 public:
  number::Context context;
  Settings settings;
  EvalLimits limits;
  std::map<std::string, Value> variables;
  std::map<std::string, UserFunction> functions;
  // The names `sym` declared, in order, with their kind ("" for a scalar, "vector", …); their
  // values are in `variables`. Assigning to a name ends its symbol.
  std::vector<std::pair<std::string, std::string>> symbols;
  // The relations :assume added, as :vars lists them: "q₀² + q₁² + q₂² + q₃² = 1".
  std::vector<std::string> assumptions;
  std::optional<Value> ans;
  // The number of the statement that ran last, counted over the session from 1 (under --rows,
  // the row's number instead): JSON's "index".
  long index = 0;
  // Set from a SIGINT handler to stop an evaluation; the evaluator checks it before and after
  // every node, the interpreter before a statement's effects are kept (interrupted()).
  std::atomic<bool>* interrupt = nullptr;
  bool quit_requested = false;
  // Warnings and notes raised while a statement runs are on context.events (diag/events.hpp).
  // The worked steps and counts of the statement that ran last (trace.hpp); steps are recorded
  // while recording_steps > 0 (:steps on, or inside steps(expr)).
  StatementTrace trace;
  int recording_steps = 0;
  // Called between the statements of a lesson (:lesson, --lesson): waits for a line on a terminal
  // and returns it (empty: Enter alone, go on; other text is run as a statement before the lesson
  // goes on); nullopt ends the lesson (q, end of input, Ctrl-C). Unset: a lesson runs straight
  // through.
  std::function<std::optional<std::string>()> lesson_pause;
  // How deep :load and :lesson FILE are in each other (a file that loads itself stops at the limit).
  int loading = 0;
  // What makes pictures and the :export page (set by the CLI; without one, draw is an error).
  const Painter* painter = nullptr;
  // The pictures drawn in the current statement (cleared at its start), for --format json.
  std::vector<Picture> pictures;
  // The number of the statement running, counted from 1 over the session: a picture drawn without
  // a file name goes to draw-N.svg.
  long statement_number = 0;
  // The file of the last picture drawn, for :show.
  std::string last_picture;
  // Hands a file to the desktop's viewer (the CLI's: xdg-open, where it is on PATH); false when
  // there is none. Unset: none. With open_pictures (--open), every picture drawn goes to it.
  std::function<bool(const std::string&)> open_file;
  bool open_pictures = false;
  // The session so far, a statement an entry, for :export; the comments of `comments_source` up to
  // `comments_from` are in it.
  Transcript transcript;
  std::shared_ptr<const diag::Source> comments_source;
  std::size_t comments_from = 0;
};

// Whether SIGINT has come since the entry (the request, the cell) started.
inline bool interrupted(const Session& session) { return session.interrupt != nullptr && session.interrupt->load(); }

}  // namespace qc::lang
