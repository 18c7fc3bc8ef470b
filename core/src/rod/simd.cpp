// The choice of the lanes' instruction set (kneering/rod/simd.hpp).
#include "simd.hpp"

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>

namespace kneering {

namespace {
SimdPath processor_path() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();  // __builtin_cpu_supports also checks that the OS saves the registers
  if (__builtin_cpu_supports("avx512f")) return SimdPath::Avx512;
  if (__builtin_cpu_supports("avx2")) return SimdPath::Avx2;
#endif
  return SimdPath::Baseline;
}
SimdPath environment_cap() {
  const char* env = std::getenv("KNEERING_SIMD");
  if (env && std::strcmp(env, "baseline") == 0) return SimdPath::Baseline;
  if (env && std::strcmp(env, "avx2") == 0) return SimdPath::Avx2;
  return SimdPath::Avx512;
}
SimdPath native() {
  static const SimdPath p = std::min(processor_path(), environment_cap());
  return p;
}
std::atomic<SimdPath>& path() {
  static std::atomic<SimdPath> p{native()};
  return p;
}
}  // namespace

SimdPath simd_path() { return path().load(std::memory_order_relaxed); }

void cap_simd_path(SimdPath cap) { path().store(std::min(native(), cap), std::memory_order_relaxed); }

const char* simd_path_name(SimdPath p) {
  switch (p) {
    case SimdPath::Avx512:
      return "avx512";
    case SimdPath::Avx2:
      return "avx2";
    case SimdPath::Baseline:
      break;
  }
  return "baseline";
}

}  // namespace kneering
