#include "diag/events.hpp"

#include <algorithm>
#include <utility>

namespace qc::diag {

void Events::raise(Severity severity, std::string message) {
  const bool seen = std::any_of(pending_.begin(), pending_.end(), [&](const Event& e) {
    return e.diagnostic.severity == severity && e.diagnostic.message == message;
  });
  if (seen) return;
  Event event{{severity, Span{}, std::move(message)}, nullptr};
  if (!places_.empty()) {
    event.source = *places_.back().source;
    event.diagnostic.span = places_.back().span;
  }
  pending_.push_back(std::move(event));
}

Events::Place::Place(Events& events, const std::shared_ptr<const Source>& source, Span span) : events_(events) {
  events_.places_.push_back(At{&source, span});
}

Events::Place::~Place() { events_.places_.pop_back(); }

std::vector<Event> Events::take() { return std::exchange(pending_, {}); }

}  // namespace qc::diag
