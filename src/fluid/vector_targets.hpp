#pragma once
// The instruction sets the vector passes are compiled for, before Highway's foreach_target.h:
// SSE4 and AVX2 (and the baseline, which runs the scalar passes). SSSE3 lacks the 64-bit lane
// compares the passes use. AVX-512 is left out: on the AVX-512 CPU it was measured on, its
// eight-lane passes ran slower than AVX2's four, in double and in single precision
// (docs/performance.md, "AVX-512"); it also costs minutes of compile time per translation unit.
// A sanitizer build (IMPULSE_SANITIZE) compiles AVX2 alone beside the baseline: instrumented, each
// instruction set of a pass costs minutes of compile time, and AVX2 is the set the program picks
// on the x86-64 machines it is tested on.
#if defined(IMPULSE_VECTOR_AVX2_ONLY)
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_SSE4 | HWY_AVX3 | HWY_AVX3_DL)
#else
#define HWY_DISABLED_TARGETS (HWY_SSSE3 | HWY_AVX3 | HWY_AVX3_DL)
#endif
