#pragma once
// Session files on disk (the DesignState JSON of design_state_json.hpp).
#include <QString>
#include <optional>

#include "kneering/state/design_state.hpp"

namespace kneering::widgets {

// The state in path, or nullopt with *error saying why ("cannot open ...", or
// the key and value that were refused).
std::optional<state::DesignState> read_session(const QString& path, QString* error);
// Writes atomically (QSaveFile); false with *error on failure.
bool write_session(const QString& path, const state::DesignState& s, QString* error);

}  // namespace kneering::widgets
