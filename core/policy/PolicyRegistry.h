#pragma once
// Policies by name, as the scenario's policy.name selects them.
#include "policy/HeadingPolicy.h"
#include "model/Scenario.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace msts {

// What a policy may be built from: the resolved scenario (its policy section and the team) and
// the run index (the random policy's streams depend on it).
struct PolicySetup {
    const Scenario &scenario;
    std::uint64_t runIndex = 0;
};

// The registered names, in registration order: "ecm", "mii", "mia", "random", "fixed", ...
const std::vector<std::string> &policyNames();
bool isPolicyName(const std::string &name);
// nullptr for an unknown name.
std::unique_ptr<HeadingPolicy> makePolicy(const std::string &name, const PolicySetup &setup);

} // namespace msts
