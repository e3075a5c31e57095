// Running a check once for each Highway target this build has and the machine runs: the kernels'
// tests compare every target with a reference, since the machine of record picks one only.
#pragma once

#include <gtest/gtest.h>
#include <hwy/targets.h>

#include <cstdint>
#include <vector>

namespace reebdex {

// check(target) with Highway's dispatch limited to that target, for each one; the limit is lifted
// after the last.
template <class Check>
void on_every_highway_target(const Check& check) {
  const std::vector<int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    check(target);
  }
  hwy::SetSupportedTargetsForTest(0);
}

}  // namespace reebdex
