#pragma once
// explore --shard K/N and kneering-cli merge (docs/CLI.md "Past one
// machine"): the header line that names a slice's grid, the slice's
// designs.csv, and the merge of the slices into the designs.csv, Pareto front
// and maps of an unsharded run.
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "explore_maps.hpp"
#include "kneering/design/design_space.hpp"

namespace kneering::cli {

// The first line of a slice's designs.csv:
// "# kneering explore slice version=V grid=HASH shard=K/N designs=T safety_target=S [current=A:H]".
struct SliceHeader {
  std::string version;  // kneering's version
  std::string grid;     // fingerprint of every option that sets the grid and its designs
  ExploreSlice slice;
  size_t designs = 0;  // of the whole grid
  double safety_target = 1.5;
  std::optional<CurrentDesign> current;
};
std::string slice_header_line(const SliceHeader& h);
// Throws InvalidInput naming path unless line is a slice header.
SliceHeader parse_slice_header(const std::string& line, const std::string& path);

// "K/N" (0 <= K < N <= 100000) or "slurm" (SLURM_ARRAY_TASK_ID of
// SLURM_ARRAY_TASK_COUNT); throws InvalidInput naming --shard.
ExploreSlice parse_shard(const std::string& text);

// A 64-bit FNV-1a of the text, as 16 hex digits.
std::string fingerprint(const std::string& text);

// The slice's designs.csv: the header line, then the columns of an unsharded
// run's designs.csv after a first column grid_index (with a population's
// governing subjects, its last column governing_subject, as unsharded).
std::string slice_csv(const ExploreResult& r, const SliceHeader& h,
                      const std::vector<std::string>* governing = nullptr);

// The slices read back and merged in grid order, the Pareto front marked
// over all: what an unsharded run writes.
struct MergedExplore {
  std::string csv;       // designs.csv
  ExploreResult result;  // the columns the maps draw
  SliceHeader header;    // of the first slice
};
// Throws InvalidInput (exit 2) naming what is wrong: a missing or unreadable
// designs.csv, not a slice, slices of different grids, versions or counts, a
// slice missing or given twice, rows missing.
MergedExplore merge_slices(const std::vector<std::string>& dirs);

// The merge subcommand (cmd_merge.cpp), registered in main.cpp.
Command register_merge(CLI::App& app);

}  // namespace kneering::cli
