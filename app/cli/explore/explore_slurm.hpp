#pragma once
// explore --slurm N: the slices as an N-task Slurm job array (sbatch
// --array), the merge as a job that depends on it (afterok).
#include <string>
#include <vector>

namespace kneering::cli {

struct SlurmSubmission {
  int tasks = 1;                               // [1, 10000]
  bool wait = false;                           // wait for the merge and return its exit status
  std::string sbatch_args;                     // extra sbatch options, split at spaces
  std::string out;                             // the merged run's directory; slices in out/slices/slice-K
  std::vector<std::string> explore_arguments;  // explore's arguments without --slurm, --wait, --slurm-args, --out
};

// Submits both jobs and prints "array_job=ID merge_job=ID out=DIR". Returns
// 0, or with wait the merge job's exit status (sbatch --wait); throws
// InvalidInput if sbatch is missing or refuses the job (its message).
int submit_explore_to_slurm(const SlurmSubmission& s);

// The arguments main() remembered (draw_routing.hpp), after the program name;
// defined in draw_routing.cpp beside remember_arguments.
std::vector<std::string> remembered_arguments();

// arguments without the options given (each "--name value" or "--name=value";
// flags: "--name"). For the arguments of the array's tasks.
std::vector<std::string> without_options(const std::vector<std::string>& arguments,
                                         const std::vector<std::string>& with_value,
                                         const std::vector<std::string>& flags);

}  // namespace kneering::cli
