#pragma once
// What a policy is built from (the policies' constructors take it; PolicyRegistry.h builds them by
// name, so the registry depends on the policies and not the reverse).
#include "model/Scenario.h"

#include <cstdint>

namespace msts {

// The resolved scenario (its policy section and the team) and the run index (the random policy's
// streams depend on it). The scenario must outlive the policy.
struct PolicySetup {
    const Scenario &scenario;
    std::uint64_t runIndex = 0;
};

} // namespace msts
