#pragma once
// Reads a scenario document's JSON into a Scenario, checking every key, type and range of
// FORMATS.md and the rules between fields; each issue names its key path.
#include "model/Scenario.h"
#include "scenario/JsonFieldReader.h"

#include <QJsonObject>

#include <cstddef>
#include <string>
#include <vector>

namespace msts::scenariofile {

struct ReadScenario {
    Scenario scenario;         // meaningful only when there are no issues
    std::vector<Issue> issues; // the first kMaxListedErrors
    std::size_t unlisted = 0;  // issues beyond those, only counted
};

// defaultName: the name when the document gives none (the file's stem); policies: the names
// policy.name may take.
ReadScenario readScenario(const QJsonObject &root, const std::string &defaultName,
                          const std::vector<std::string> &policies);

} // namespace msts::scenariofile
