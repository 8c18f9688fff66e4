#pragma once
// The invariants both fuzz targets check on every input: every error names the file or the
// --set; a scenario that parsed is valid by validateScenario, and saving it and parsing the saved
// text gives the same scenario back (compared as the saved text, byte for byte: Scenario has no
// operator==). A breach aborts, so that libFuzzer (and the replay test) report it with the input.
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"

#include <cstdio>
#include <cstdlib>

namespace msts::fuzz {

[[noreturn]] inline void fail(const char *what, const QByteArray &detail)
{
    std::fprintf(stderr, "fuzz invariant broken: %s\n%s\n", what, detail.constData());
    std::abort();
}

// sourceName: the name the input was parsed under, which every message must start with (or
// "--set " for an override's message), so that a user can tell which file or flag is wrong.
inline void checkRoundTrip(const ScenarioLoadResult &loaded, const std::string &sourceName)
{
    if (loaded.scenario.has_value() != loaded.errors.empty())
        fail("a scenario is set exactly when there are no errors", QByteArray());
    for (const ScenarioError &e : loaded.errors)
        if (e.message.rfind(sourceName + ":", 0) != 0 && e.message.rfind("--set ", 0) != 0)
            fail("an error message names neither the file nor the --set", QByteArray::fromStdString(e.message));
    if (!loaded.ok())
        return;
    if (const std::vector<ScenarioError> errors = validateScenario(*loaded.scenario, policyNames()); !errors.empty())
        fail("validateScenario rejects a parsed scenario", QByteArray::fromStdString(errors.front().message));

    const QByteArray saved = serializeScenario(*loaded.scenario);
    const ScenarioLoadResult reloaded = parseScenario(saved, "saved.msts.json", policyNames());
    if (!reloaded.ok())
        fail("the saved scenario does not parse",
             QByteArray::fromStdString(reloaded.errors.empty() ? std::string() : reloaded.errors.front().message) +
                 "\n" + saved);
    const QByteArray savedAgain = serializeScenario(*reloaded.scenario);
    if (savedAgain != saved)
        fail("load-save-load changed the scenario", saved + "\n--- saved again ---\n" + savedAgain);
}

} // namespace msts::fuzz
