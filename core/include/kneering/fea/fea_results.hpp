#pragma once
// Readers of CalculiX's own result files (docs/FEA.md): the .dat file of
// *NODE PRINT requests and the ASCII .frd file of *NODE FILE / *EL FILE.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

namespace kneering::fea {

// One *NODE PRINT block of a .dat file, e.g.
//  " displacements (vx,vy,vz) for set REF and time  0.1000000E+01" then "  742 -9.8E-04 0 0".
struct DatRecord {
  std::string quantity;  // "displacements" | "forces" | ...
  std::string set;       // upper case as CalculiX prints it
  double time = 0;       // total time: step k ends at k (each *STATIC step lasts 1)
  int node = 0;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
};
// Every block of every node; throws std::runtime_error naming the line of a malformed one.
std::vector<DatRecord> parse_dat(const std::string& text);

// The value of quantity for set at the given time (within 1e-6), or throws
// std::runtime_error saying what is missing.
Eigen::Vector3d dat_value(const std::vector<DatRecord>& records, const std::string& quantity, const std::string& set,
                          double time);

// One output time of an .frd file: the node fields CalculiX wrote.
struct FrdStep {
  double time = 0;
  std::vector<Eigen::Vector3d> displacement;  // by node id - 1 (DISP)
  std::vector<std::array<double, 6>> stress;  // by node id - 1 (STRESS: xx, yy, zz, xy, yz, zx), Pa
};
// Node blocks " -1" (I10 node id, E12.5 values); nodes beyond node_count are
// ignored. Throws std::runtime_error naming the line of a malformed record.
std::vector<FrdStep> parse_frd(const std::string& text, int node_count);

// sqrt(((sxx-syy)^2 + (syy-szz)^2 + (szz-sxx)^2)/2 + 3(sxy^2 + syz^2 + szx^2)).
double von_mises(const std::array<double, 6>& s);

}  // namespace kneering::fea
