// The one channel for warnings and notes: whoever finds something worth saying (the number layer,
// the algebra, a built-in) raises it here, and it is shown at the place the evaluator marked as the
// work in progress, the innermost call, with the source it belongs to. The interpreter takes what
// a statement raised and shows it before the statement's value. Errors are not events: they are
// thrown, and end the statement.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "diag/source.hpp"

namespace qc::diag {

struct Event {
  Diagnostic diagnostic;
  // The source the span points into; null when nothing was marked (then the statement's place).
  std::shared_ptr<const Source> source;
};

class Events {
 public:
  void warn(std::string message) { raise(Severity::warning, std::move(message)); }
  void note(std::string message) { raise(Severity::note, std::move(message)); }
  // An event once per statement: the same message raised again before take() is dropped (a
  // comparison decided numerically inside a loop says so once).
  void raise(Severity severity, std::string message);

  // Marks, for as long as it lives, the place that events raised meanwhile are shown at.
  class Place {
   public:
    // `source` must outlive the Place (the evaluator's own pointer to its source).
    Place(Events& events, const std::shared_ptr<const Source>& source, Span span);
    Place(const Place&) = delete;
    Place& operator=(const Place&) = delete;
    ~Place();

   private:
    Events& events_;
  };

  // What was raised since the last take, in order.
  std::vector<Event> take();
  const std::vector<Event>& pending() const { return pending_; }

 private:
  struct At {
    const std::shared_ptr<const Source>* source;
    Span span;
  };
  std::vector<At> places_;
  std::vector<Event> pending_;
};

}  // namespace qc::diag
