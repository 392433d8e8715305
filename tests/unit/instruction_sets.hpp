#pragma once
// The vector instruction sets a test can force with hwy::SetSupportedTargetsForTest: those this
// CPU runs and this build compiled the vector passes for (fluid/vector_instruction_sets.hpp).
#include <hwy/targets.h>

#include <cstdint>
#include <vector>

#include "impulse/fluid/vector_instruction_sets.hpp"

namespace impulse::testing {

inline std::vector<std::int64_t> runnable_instruction_sets() {
  std::vector<std::int64_t> out;
  for (std::int64_t target : {HWY_AVX3, HWY_AVX2, HWY_SSE4})
    if (hwy::SupportedTargets() & fluid::vector::compiled_instruction_sets() & target) out.push_back(target);
  return out;
}

}  // namespace impulse::testing
