#pragma once
// 3D-check results kept per design (docs/FEA.md): one JSON file per design
// and mesh under $XDG_CACHE_HOME/kneering/fea/ (else ~/.cache/kneering/fea/),
// so that assess can show them without running ccx again.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kneering/fea/ring_fea.hpp"

namespace kneering::fea {

// A hash (16 hex digits, FNV-1a 64) of every field of the design that the 3D
// check depends on (material, R, b, h, knee, offsets, knee geometry).
std::string design_key(const RingDesign& design);
std::filesystem::path fea_cache_dir();

struct CachedFea {
  RingFeaResult fea;
  std::vector<RodCheck> rod;  // same angles
  std::filesystem::path file;
};

// Writes <dir>/<design_key>-<mesh>.json (atomically); returns the path.
std::filesystem::path store_fea(const RingDesign& design, const RingFeaResult& fea, const std::vector<RodCheck>& rod);
// The cached result of the design with the finest mesh, or nullopt. A file that
// cannot be read is ignored.
std::optional<CachedFea> find_cached_fea(const RingDesign& design);

}  // namespace kneering::fea
