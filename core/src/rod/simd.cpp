// The choice of the lanes' instruction set (kneering/rod/simd.hpp).
#include "simd.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace kneering {

namespace {
bool processor_has_avx2() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2");  // also checks that the OS saves the AVX state
#else
  return false;
#endif
}
bool chosen() {
  const char* env = std::getenv("KNEERING_SIMD");
  if (env && std::strcmp(env, "baseline") == 0) return false;
  return processor_has_avx2();
}
std::atomic<bool>& flag() {
  static std::atomic<bool> avx2{chosen()};
  return avx2;
}
}  // namespace

bool simd_avx2() { return flag().load(std::memory_order_relaxed); }

void force_simd_baseline(bool baseline) { flag().store(!baseline && chosen(), std::memory_order_relaxed); }

}  // namespace kneering
