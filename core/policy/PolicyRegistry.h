#pragma once
// Policies by name, as the scenario's policy.name selects them.
#include "policy/HeadingPolicy.h"
#include "policy/PolicySetup.h"

#include <memory>
#include <string>
#include <vector>

namespace msts {

// The registered names, in registration order: "ecm", "mii", "mia", "random", "fixed", ...
const std::vector<std::string> &policyNames();
bool isPolicyName(const std::string &name);
// nullptr for an unknown name.
std::unique_ptr<HeadingPolicy> makePolicy(const std::string &name, const PolicySetup &setup);

} // namespace msts
