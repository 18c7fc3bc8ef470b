#pragma once
// Which instructions the shooting's lanes run on (docs/SOLVER.md
// "Integrations in lanes"): the x86-64 baseline (SSE2, two lanes a pass)
// everywhere, AVX2 (four lanes) or AVX-512 (eight) where the processor and
// the OS have them. All give the same numbers bit for bit.

namespace kneering {

enum class SimdPath { Baseline, Avx2, Avx512 };

// The path the passes take: the best the processor supports, at most the
// cap of KNEERING_SIMD (baseline | avx2 | avx512, read once) and of
// cap_simd_path.
SimdPath simd_path();
// For tests and benchmarks: take at most `cap` from now on (SimdPath::Avx512
// gives the processor's choice back).
void cap_simd_path(SimdPath cap);
// "baseline", "avx2" or "avx512".
const char* simd_path_name(SimdPath path);

}  // namespace kneering
