#pragma once
// The instruction sets the vector passes are compiled for, before Highway's foreach_target.h:
// SSSE3 lacks the 64-bit lane compares the passes use, so SSE4 is the narrowest; with AVX2 and
// AVX-512 (and the baseline, which runs the scalar passes).
#define HWY_DISABLED_TARGETS HWY_SSSE3
