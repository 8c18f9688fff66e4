#pragma once
// Random headings (MODEL.md 7.4): theta_i,k = theta_i,k-1 + U(-C_i, C_i), one stream per receiver.
#include "policy/HeadingPolicy.h"
#include "policy/PolicySetup.h"
#include "model/RandomStreams.h"

namespace msts {

class RandomPolicy final : public HeadingPolicy {
public:
    explicit RandomPolicy(const PolicySetup &setup);
    HeadingDecision decide(const PolicyContext &context) override;

private:
    std::vector<RandomStream> m_streams;
};

} // namespace msts
