#pragma once
// `--set KEY=VALUE` overrides (FORMATS.md "Overrides"): applied to a scenario document's JSON
// before it is read, each reported as the --set it came from.
#include "scenario/ScenarioIo.h"

#include <QJsonValue>

#include <string>
#include <vector>

namespace msts::scenariofile {

struct AppliedOverride {
    std::string text; // as given, e.g. "receivers.1.speed_mps=-3"
    std::string root; // key path its value (and anything it created) lives under
};

// Applies overrides to root in order (a later one wins). Each one that is malformed or cannot be
// applied adds an error and changes nothing; applied lists the others.
void applyOverrides(QJsonValue &root, const std::vector<std::string> &overrides, std::vector<AppliedOverride> &applied,
                    std::vector<ScenarioError> &errors);

} // namespace msts::scenariofile
