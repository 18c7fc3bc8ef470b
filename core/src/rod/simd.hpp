#pragma once
// KNEERING_AVX2 marks the AVX2 copy of a lanes' pass (shooter.hpp): the same
// source compiled with target("avx2") and everything it calls inlined into
// it (flatten), so no function is shared between the two instruction sets.
// No FMA: each lane rounds as the double code does.
#include "kneering/rod/simd.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define KNEERING_AVX2 [[gnu::target("avx2"), gnu::flatten]]
#else
#define KNEERING_AVX2
#endif
