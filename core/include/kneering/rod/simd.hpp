#pragma once
// Which instructions the shooting's lanes run on (docs/SOLVER.md
// "Integrations in lanes"): the x86-64 baseline (SSE2, two lanes a pass)
// everywhere, AVX2 (four lanes) where the processor and the OS have it.
// Both give the same numbers bit for bit.

namespace kneering {

// True when the AVX2 passes run: the processor supports them and neither
// KNEERING_SIMD=baseline (read once) nor force_simd_baseline(true) says otherwise.
bool simd_avx2();
// For tests and benchmarks: force the baseline passes (true), or go back to
// the processor's choice (false).
void force_simd_baseline(bool baseline);

}  // namespace kneering
