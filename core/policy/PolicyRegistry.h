#pragma once
// Policies by name, as the scenario's policy.name selects them.
#include "policy/HeadingPolicy.h"
#include "policy/PolicySetup.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace msts {

// The registered names, in registration order: "ecm", "mii", "mia", "random", "fixed", ...
const std::vector<std::string> &policyNames();
bool isPolicyName(const std::string &name);
// A policy as a study names it (msts montecarlo and figures --policies): a registered name, or
// ecm or mii with a receding horizon, "ecm@h10" (policy.horizon_steps = 10, MODEL.md 7.7).
struct PolicyVariant {
    std::string name;     // registered
    int horizonSteps = 0; // 0: the scenario's
};
// nullopt for anything else (an unknown name, a horizon outside [1, 50] or for another policy).
std::optional<PolicyVariant> policyVariant(const std::string &label);

// nullptr for an unknown name.
std::unique_ptr<HeadingPolicy> makePolicy(const std::string &name, const PolicySetup &setup);

} // namespace msts
