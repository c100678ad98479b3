// Statement execution: expression statements print, assignments and definitions bind, commands
// change settings; every failure becomes one diagnostic for its statement and the run goes on.
#include "lang/eval/interpreter.hpp"

#include <algorithm>
#include <exception>
#include <new>
#include <optional>

#include "lang/eval/builtins.hpp"
#include "lang/eval/commands.hpp"
#include "lang/eval/evaluator.hpp"
#include "lang/eval/symbols.hpp"
#include "lang/parser.hpp"

namespace qc::lang {

namespace {

constexpr const char* k_not_run = "not run: the entry was interrupted before this statement";

class Runner {
 public:
  Runner(Session& session, std::shared_ptr<const diag::Source> source, Output& out)
      : session_(session), source_(std::move(source)), out_(out) {}

  int errors = 0;

  void statement(Stmt& stmt) {
    // After an interrupt, each statement left of the entry is said not to have run, and counted;
    // one that Ctrl-C reached before it began (the user pressed it while it was handed over) is
    // the interrupted one.
    if (interrupted(session_)) {
      recording_ = false;
      report(*source_, diag::Severity::error, stmt.span, said_interrupted_ ? k_not_run : "interrupted");
      said_interrupted_ = true;
      return;
    }
    session_.trace = StatementTrace{};
    ++session_.index;
    session_.pictures.clear();
    ++session_.statement_number;
    record_input(stmt);
    try {
      std::visit([&](auto& node) { run(stmt, node); }, stmt.node);
    } catch (const EvalError& e) {
      if (e.interrupted) {
        // at the statement, wherever (in whichever function body) the evaluation stopped
        report(*source_, diag::Severity::error, stmt.span, "interrupted");
        said_interrupted_ = true;
      } else {
        report(e.source ? *e.source : *source_, diag::Severity::error, e.span, e.message);
        for (const EvalNote& n : e.notes)
          report(n.source ? *n.source : *source_, diag::Severity::note, n.span, n.message);
      }
    } catch (const std::bad_alloc&) {
      report(*source_, diag::Severity::error, stmt.span, "out of memory: the statement needs more than there is");
    } catch (const std::exception& e) {
      // Nothing escapes a statement: a failure that is no error of the input is a bug of quatcalc,
      // said as such at the statement, and the session and its variables go on.
      report(*source_, diag::Severity::error, stmt.span,
             std::string("internal error: ") + e.what() + "; please report it, with the statement");
    }
    report_warnings(stmt.span);
  }

 private:
  // The warnings and notes raised while the statement ran, each where it was raised (the
  // statement when no call was marked); an expression statement reports them before its value,
  // so that they come first in every format and on both streams.
  void report_warnings(diag::Span span) {
    for (diag::Event& e : session_.context.events.take()) {
      if (e.source == nullptr) e.diagnostic.span = span;
      show(e.source ? *e.source : *source_, e.diagnostic);
    }
  }

  // The statement's entry in the transcript (for :export), with the comments before it.
  void record_input(const Stmt& stmt) {
    recording_ = true;
    std::vector<std::string> prose = take_comments(session_, source_, stmt.span.begin);
    session_.transcript.start(source_->text().substr(stmt.span.begin, stmt.span.end - stmt.span.begin),
                              std::move(prose));
    session_.comments_from = std::max(session_.comments_from, std::size_t{stmt.span.end});
  }
  void record(TranscriptItem item) {
    if (recording_) session_.transcript.add(std::move(item));
  }

  void report(const diag::Source& source, diag::Severity severity, diag::Span span, std::string message) {
    show(source, diag::Diagnostic{severity, span, std::move(message)});
  }

  // Shows a diagnostic unless its line has had max_errors_per_line errors already.
  void show(const diag::Source& source, const diag::Diagnostic& d) {
    if (d.severity == diag::Severity::error) ++errors;
    if (d.severity == diag::Severity::error) {
      diag::Location at = source.locate(d.span.begin);
      record(TranscriptItem{TranscriptItem::Kind::error, std::nullopt,
                            source.name() + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                                ": error: " + d.message,
                            {}, session_.settings, {}});
    }
    if (std::optional<diag::Diagnostic> shown = per_line_.shown(source, d)) out_.diagnostic(source, *shown);
  }

  void run(Stmt& stmt, ExprStmt& s) {
    Value v = Evaluator(session_, source_).evaluate_statement(*s.expr);
    committing(stmt);
    session_.ans = v;
    report_warnings(stmt.span);
    record_trace();
    record(TranscriptItem{TranscriptItem::Kind::value, v, {}, {}, session_.settings, {}});
    out_.value(v);
  }

  // The last look at SIGINT before a statement's effects (a value shown and kept as ans, a binding,
  // a setting) happen: an interrupt during the statement's last operation fails it too.
  void committing(const Stmt& stmt) const {
    if (interrupted(session_)) throw EvalError{source_, stmt.span, "interrupted", true, true};
  }

  // The statement's worked steps and counts, if it has some, for the page.
  void record_trace() {
    if (!session_.trace.empty())
      record(TranscriptItem{TranscriptItem::Kind::trace, std::nullopt, {}, {}, session_.settings, session_.trace});
  }

  // A name the language owns cannot be rebound: constants and ans. A built-in function's name may
  // name a variable, a parameter or a symbol (the lecture's F = (1, 0, 0, T/2)(1, 0, 0, x)…): the
  // name alone is the variable, the name before '(' still calls the built-in, F(q̌, x). It cannot
  // name a function of the user's, which would hide the built-in.
  void check_bindable(const std::string& name, diag::Span span, const char* what, bool function = false) {
    if (find_constant(name) != nullptr || name == "ans")
      throw EvalError{source_, span, "cannot use the constant '" + name + "' as " + what};
    if (function && find_builtin(name) != nullptr)
      throw EvalError{source_, span,
                      "cannot define the built-in function '" + name + "' again; name the function otherwise (my" +
                          name + ")"};
  }

  void run(Stmt& stmt, Assign& s) {
    check_bindable(s.name, s.name_span, "a variable");
    Value v = Evaluator(session_, source_).evaluate_statement(*s.value);
    committing(stmt);
    session_.functions.erase(s.name);
    forget_symbol(session_, s.name);
    // the steps end with the assignment's own name: p = rot(…) ends "p = …", not "q = …"
    if (!session_.trace.steps.empty()) session_.trace.add(Step{0, formula_name(s.name), v});
    session_.variables.insert_or_assign(s.name, std::move(v));
    record_trace();
    if (!session_.trace.empty()) out_.assignment_trace(s.name);
  }

  void run(Stmt& stmt, FunctionDef& s) {
    check_bindable(s.name, s.name_span, "a function name", true);
    for (std::size_t i = 0; i < s.params.size(); ++i) {
      check_bindable(s.params[i], s.param_spans[i], "a parameter");
      for (std::size_t j = 0; j < i; ++j)
        if (s.params[j] == s.params[i])
          throw EvalError{source_, s.param_spans[i], "parameter '" + s.params[i] + "' appears twice"};
    }
    committing(stmt);
    session_.variables.erase(s.name);
    forget_symbol(session_, s.name);
    session_.functions.insert_or_assign(
        s.name, UserFunction{s.params, std::shared_ptr<const Expr>(std::move(s.body)), source_});
  }

  void run(Stmt& stmt, Command& s) {
    const CommandSpec* c = find_command(s.name);
    if (c == nullptr) {
      std::string known;
      for (const auto& spec : commands()) known += (known.empty() ? ":" : ", :") + std::string(spec.name);
      throw EvalError{source_, s.name_span, "unknown command ':" + s.name + "'; the commands are " + known};
    }
    // the declaration's arity and values, checked here once for every command
    const int n = static_cast<int>(s.args.size());
    if (n < c->min_args || n > c->max_args) {
      diag::Span at = n > c->max_args ? s.arg_spans[static_cast<std::size_t>(c->max_args)] : s.name_span;
      throw EvalError{source_, at, "usage: " + c->usage()};
    }
    if (!c->values.empty() && n > 0 && !c->takes_file() &&
        std::find(c->values.begin(), c->values.end(), s.args[0]) == c->values.end())
    {
      std::string choices;
      if (c->values_named())
        for (std::string_view v : c->values) choices.append(choices.empty() ? " (" : ", ").append(v);
      if (!choices.empty()) choices += ")";
      throw EvalError{source_, s.arg_spans[0],
                      "'" + s.args[0] + "' is not one of the choices" + choices + ": usage: " + c->usage()};
    }
    committing(stmt);
    try {
      c->run(session_, s.args, out_);
    } catch (const CommandError& e) {
      diag::Span span = e.arg >= 0 && static_cast<std::size_t>(e.arg) < s.arg_spans.size() ? s.arg_spans[e.arg]
                                                                                            : s.name_span;
      throw EvalError{source_, span, e.what()};
    }
  }

  void run(Stmt& stmt, SymDecl& s) {
    if (s.names.empty()) throw EvalError{source_, s.kind_span, "sym needs a name: sym a, sym v : vector"};
    for (std::size_t i = 0; i < s.names.size(); ++i) check_bindable(s.names[i], s.name_spans[i], "a symbol");
    committing(stmt);
    try {
      for (const std::string& name : s.names) declare_symbol(session_, name, s.kind);
    } catch (const TypeError& e) {
      throw EvalError{source_, s.kind_span, e.what()};
    }
  }

  void run(Stmt&, Invalid& s) { show(*source_, s.diagnostic); }

  Session& session_;
  std::shared_ptr<const diag::Source> source_;
  Output& out_;
  ErrorsPerLine per_line_;
  bool recording_ = false;  // the current statement has its transcript entry
  bool said_interrupted_ = false;  // this entry has said "interrupted" (at most once)
};

}  // namespace

void Transcript::start(std::string input, std::vector<std::string> prose) {
  entries_.push_back(TranscriptEntry{std::move(input), {}, std::move(prose), {}});
  bytes_ += size_of(entries_.back());
  trim();
}

void Transcript::add(TranscriptItem item) {
  if (entries_.empty()) return;
  bytes_ += size_of(item);
  entries_.back().items.push_back(std::move(item));
  trim();
}

void Transcript::set_remark(std::string remark) {
  if (entries_.empty()) return;
  bytes_ += remark.size();
  bytes_ -= entries_.back().remark.size();
  entries_.back().remark = std::move(remark);
  trim();
}

void Transcript::drop_last() {
  if (entries_.empty()) return;
  TranscriptEntry& e = entries_.back();
  bytes_ -= size_of(e);
  if (e.prose.empty()) {
    entries_.pop_back();
    return;
  }
  e = TranscriptEntry{{}, {}, std::move(e.prose), {}};
  bytes_ += size_of(e);
}

std::size_t Transcript::size_of(const TranscriptItem& item) {
  std::size_t n = item.text.size() + item.path.size() + (item.value ? k_value_bytes : 0) + item.trace.bytes;
  for (const Step& s : item.trace.steps) n += s.value ? k_value_bytes : 0;
  return n;
}

std::size_t Transcript::size_of(const TranscriptEntry& entry) {
  std::size_t n = entry.input.size() + entry.remark.size();
  for (const std::string& line : entry.prose) n += line.size();
  for (const TranscriptItem& i : entry.items) n += size_of(i);
  return n;
}

void Transcript::trim() {
  while (entries_.size() > max_entries || (bytes_ > max_bytes && entries_.size() > 1)) {
    bytes_ -= size_of(entries_.front());
    entries_.pop_front();
    ++dropped_entries_;
  }
  // one statement that alone holds more: its oldest items go
  while (bytes_ > max_bytes && !entries_.empty() && !entries_.front().items.empty()) {
    std::vector<TranscriptItem>& items = entries_.front().items;
    bytes_ -= size_of(items.front());
    items.erase(items.begin());
    ++dropped_items_;
  }
}

std::optional<diag::Diagnostic> ErrorsPerLine::shown(const diag::Source& source, const diag::Diagnostic& d) {
  const int line = source.locate(d.span.begin).line;
  if (&source != source_ || line != line_) {
    source_ = &source;
    line_ = line;
    errors_ = 0;
  }
  if (errors_ > max_errors_per_line) return std::nullopt;
  if (d.severity == diag::Severity::error && ++errors_ > max_errors_per_line)
    return diag::Diagnostic{diag::Severity::note, d.span,
                            "more than " + std::to_string(max_errors_per_line) +
                                " errors on this line; the rest are not shown"};
  return d;
}

std::vector<std::string> take_comments(Session& session, const std::shared_ptr<const diag::Source>& source,
                                       std::size_t upto) {
  if (session.comments_source != source) {
    session.comments_source = source;
    session.comments_from = 0;
  }
  std::string_view text = source->text();
  upto = std::min(upto, text.size());
  std::size_t from = std::min(session.comments_from, upto);
  session.comments_from = std::max(session.comments_from, upto);
  std::vector<std::string> prose;
  bool first_line = from > 0;  // the rest of the last statement's line: its remark
  while (from < upto) {
    std::size_t end = std::min(text.find('\n', from), upto);
    std::string_view line = text.substr(from, end - from);
    from = end + 1;
    const bool same_line = first_line;
    first_line = false;
    std::size_t hash = line.find('#');
    if (hash == std::string_view::npos) continue;
    std::string_view comment = line.substr(hash + 1);
    while (!comment.empty() && (comment.back() == '\r' || comment.back() == ' ' || comment.back() == '\t'))
      comment.remove_suffix(1);
    // the example runner's notes, which repeat what the statement prints
    std::string_view words = comment.substr(std::min(comment.find_first_not_of(' '), comment.size()));
    if (words.starts_with("expect") || words.starts_with("step:")) continue;
    if (same_line && !session.transcript.empty()) {
      session.transcript.set_remark(std::string(words));
      continue;
    }
    prose.emplace_back(comment);
  }
  return prose;
}

void record_trailing_comments(Session& session, const std::shared_ptr<const diag::Source>& source) {
  std::vector<std::string> prose = take_comments(session, source, source->text().size());
  if (!prose.empty()) session.transcript.start({}, std::move(prose));
}

namespace {

// Runs one statement; false when the run is to stop (:quit, output that cannot be written). After
// Ctrl-C the rest of the entry goes on only to be reported as not run (Runner::statement).
bool step(Session& session, Runner& runner, Stmt& stmt, const Output& out) {
  if (session.quit_requested || out.failed()) return false;
  runner.statement(stmt);
  return !out.failed();
}

}  // namespace

RunResult run(Session& session, std::shared_ptr<const diag::Source> source, Output& out) {
  Runner runner(session, source, out);
  parse_each(*source, [&](Stmt& stmt) { return step(session, runner, stmt, out); });
  record_trailing_comments(session, source);
  return RunResult{runner.errors};
}

RunResult run(Session& session, std::shared_ptr<const diag::Source> source, std::vector<Stmt>& statements,
              Output& out) {
  Runner runner(session, source, out);
  for (Stmt& stmt : statements)
    if (!step(session, runner, stmt, out)) break;
  return RunResult{runner.errors};
}

}  // namespace qc::lang
