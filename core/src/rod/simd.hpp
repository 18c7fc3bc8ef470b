#pragma once
// KNEERING_AVX2 and KNEERING_AVX512 mark the AVX2 and AVX-512 copies of a
// lanes' pass (shooter.hpp): the same source compiled with target("avx2") or
// target("avx512f") and everything it calls inlined into it (flatten), so no
// function is shared between instruction sets. No FMA (AVX-512F has its own:
// the build turns contraction off, CMakeLists.txt): each lane rounds as the
// double code does.
#include "kneering/rod/simd.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define KNEERING_AVX2 [[gnu::target("avx2"), gnu::flatten]]
#define KNEERING_AVX512 [[gnu::target("avx512f"), gnu::flatten]]
#else
#define KNEERING_AVX2
#define KNEERING_AVX512
#endif
