#pragma once
// The invariant both fuzz targets check on every input the parser accepts: a scenario that parsed
// is valid by validateScenario, and saving it and parsing the saved text gives the same scenario
// back (compared as the saved text, byte for byte: Scenario has no operator==). A breach aborts,
// so that libFuzzer (and the replay test) report it with the input.
#include "scenario/ScenarioIo.h"

#include <cstdio>
#include <cstdlib>

namespace msts::fuzz {

[[noreturn]] inline void fail(const char *what, const QByteArray &detail)
{
    std::fprintf(stderr, "fuzz invariant broken: %s\n%s\n", what, detail.constData());
    std::abort();
}

inline void checkRoundTrip(const ScenarioLoadResult &loaded)
{
    if (loaded.scenario.has_value() != loaded.errors.empty())
        fail("a scenario is set exactly when there are no errors", QByteArray());
    if (!loaded.ok())
        return;
    if (const std::vector<ScenarioError> errors = validateScenario(*loaded.scenario); !errors.empty())
        fail("validateScenario rejects a parsed scenario", QByteArray::fromStdString(errors.front().message));

    const QByteArray saved = serializeScenario(*loaded.scenario);
    const ScenarioLoadResult reloaded = parseScenario(saved, "saved.msts.json");
    if (!reloaded.ok())
        fail("the saved scenario does not parse",
             QByteArray::fromStdString(reloaded.errors.empty() ? std::string() : reloaded.errors.front().message) +
                 "\n" + saved);
    const QByteArray savedAgain = serializeScenario(*reloaded.scenario);
    if (savedAgain != saved)
        fail("load-save-load changed the scenario", saved + "\n--- saved again ---\n" + savedAgain);
}

} // namespace msts::fuzz
