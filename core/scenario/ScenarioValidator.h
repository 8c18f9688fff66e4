#pragma once
// The checks of a scenario built in code or edited in the app, on its values directly (no JSON,
// no text): every bound field's range from the schema, the rules between fields (ScenarioRules),
// the list sizes and the policy's name, in the order the reader reports a file's, with the same
// messages (tst_scenariovalidator holds the two to each other).
#include "model/Scenario.h"
#include "scenario/JsonFieldReader.h"

#include <cstddef>
#include <string>
#include <vector>

namespace msts::scenariofile {

struct ScenarioIssues {
    std::vector<Issue> issues; // the first kMaxListedErrors
    std::size_t unlisted = 0;  // issues beyond those, only counted
};

// policies: the names policy.name may take.
ScenarioIssues checkScenario(const Scenario &scenario, const std::vector<std::string> &policies);

} // namespace msts::scenariofile
