#include "kneering/common/outcome.hpp"

#include "kneering/common/errors.hpp"

namespace kneering {

std::string_view to_string(SolveOutcome outcome) {
  switch (outcome) {
    case SolveOutcome::NotSolved:
      return "not solved";
    case SolveOutcome::Solved:
      return "ok";
    case SolveOutcome::NotConverged:
      return "not converged";
    case SolveOutcome::InvalidInput:
      return "invalid";
    case SolveOutcome::Cancelled:
      return "cancelled";
  }
  return "not solved";
}

std::string SolveStatus::text() const {
  std::string out(to_string(outcome));
  if (outcome != SolveOutcome::Solved && !message.empty()) out.append(": ").append(message);
  return out;
}

SolveStatus SolveStatus::from_text(std::string_view text) {
  for (SolveOutcome o : {SolveOutcome::Solved, SolveOutcome::NotConverged, SolveOutcome::InvalidInput,
                         SolveOutcome::Cancelled, SolveOutcome::NotSolved}) {
    const std::string_view name = to_string(o);
    if (text == name) return {o, {}};
    if (text.size() > name.size() + 2 && text.substr(0, name.size()) == name && text.substr(name.size(), 2) == ": ")
      return {o, std::string(text.substr(name.size() + 2))};
  }
  throw InvalidInput("status '" + std::string(text) + "' is none of ok, not converged, invalid, cancelled, not solved");
}

}  // namespace kneering
