#pragma once
// The GUI's population (MODEL.md §9, docs/GUI.md "Population"): every subject
// of a population file reviewed with the current design (and its tolerance
// box), one row per subject, and the subject that governs. Qt-free.
#include <string>
#include <vector>

#include "kneering/design/sign_off.hpp"
#include "kneering/state/review.hpp"

namespace kneering::state {

struct PopulationRow {
  std::string subject;
  double height_m = 0, body_mass_kg = 0, knee_scale = 0;
  bool over_motion = false;        // strength, fatigue, burden over its recording
  Band band = Band::Info;          // its verdict (worst over the corners)
  double yield_safety_factor = 0;  // worst over the corners
  double fatigue_safety_factor = 0;
  double max_d_tau_a = 0;    // N m
  std::string worst_corner;  // of its verdict ("nominal" without tolerances)
};

struct PopulationData {
  std::vector<PopulationRow> rows;  // in the file's order
  int governing = -1;               // row with the worst verdict (ties: smallest min(n_y, n_f))
  std::string yield_subject;        // where n_y is smallest
  Band overall = Band::Info;        // the population's verdict: the worst row's
  std::string message;              // why there is no result (a solve failed, cancelled)
  bool cancelled = false;
  double wall_time_s = 0;
};

// Reads a population file (kneering::read_population, label "population").
std::vector<SignOffSubject> load_population(const std::string& path);

// Reviews every subject with s's design, review settings and tolerances (s's
// own subject is replaced by each row's). Throws InvalidInput for a bad state.
PopulationData compute_population(const DesignState& s, const std::vector<SignOffSubject>& subjects,
                                  const ReviewProgress& progress = {});

// s showing one subject of the population.
DesignState with_subject(DesignState s, const Subject& who);

}  // namespace kneering::state
