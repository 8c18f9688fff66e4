#pragma once
// Fixed sensors (MODEL.md 7.5): no receiver moves; each keeps reporting its initial heading.
#include "policy/HeadingPolicy.h"
#include "policy/PolicySetup.h"

namespace msts {

class FixedPolicy final : public HeadingPolicy {
public:
    explicit FixedPolicy(const PolicySetup &) {}
    HeadingDecision decide(const PolicyContext &context) override
    {
        HeadingDecision decision;
        decision.headingsRad = context.previousHeadings();
        return decision;
    }
    bool movesReceivers() const override { return false; }
};

} // namespace msts
