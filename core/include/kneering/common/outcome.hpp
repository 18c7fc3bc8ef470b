#pragma once
// The outcome of a computation that can fail, as a type (docs/ARCHITECTURE.md
// "Outcomes"): code branches on SolveOutcome, never on the message text.
#include <string>
#include <string_view>

namespace kneering {

enum class SolveOutcome {
  NotSolved,     // not attempted (e.g. a design of the grid left out)
  Solved,        // converged; the result holds
  NotConverged,  // a solve did not converge (the message names where and the residual)
  InvalidInput,  // the input was rejected (the message names the value and its range)
  Cancelled,     // a progress callback said stop
};

// "not solved" | "ok" | "not converged" | "invalid" | "cancelled".
std::string_view to_string(SolveOutcome outcome);

// An outcome and a one-line message with its numbers (empty when solved).
struct SolveStatus {
  SolveOutcome outcome = SolveOutcome::NotSolved;
  std::string message;

  bool ok() const { return outcome == SolveOutcome::Solved; }
  // "ok", "cancelled", or "<to_string(outcome)>: <message>" (the CSV and log form).
  std::string text() const;
  // Parses text() back (for files written by text(); unknown text: InvalidInput).
  static SolveStatus from_text(std::string_view text);
};

inline SolveStatus solved_status() { return {SolveOutcome::Solved, {}}; }

}  // namespace kneering
