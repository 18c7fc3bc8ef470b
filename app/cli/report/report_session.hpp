#pragma once
// The GUI session (docs/GUI.md, kneering::state) of a report's design, so
// that the GUI reproduces it: kneering-gui --session FILE.
#include <string>

#include "assess_table.hpp"

namespace kneering::cli {

struct ReportSession {
  std::string json;  // empty when the design cannot be a session (note says why)
  std::string note;  // what the session does not hold, or why there is none
};
ReportSession report_session(const RingCliOptions& ring, const AssessCliOptions& assess);

}  // namespace kneering::cli
