#pragma once
// Scenario files, `*.msts.json` (FORMATS.md "Scenario file"): parse and validate them into a
// resolved Scenario, apply command-line overrides (`--set KEY=VALUE`), and write a scenario back
// with every field filled in. Every message names the file (or the --set), the key path and the
// value got; all errors of a document are collected, not only the first.
#include "model/Scenario.h"

#include <QByteArray>
#include <QJsonObject>

#include <optional>
#include <string>
#include <vector>

namespace msts {

struct ScenarioError {
    // Complete and ready to print, e.g.
    //   "paper.msts.json:14: receivers[1].speed_mps: must be in (0, 1000] (got -3)"
    //   "paper.msts.json:12:5: expected ',' or '}' after the value of \"seed\""
    //   "--set receivers[1].speed_mps=-3: receivers[1].speed_mps: must be in (0, 1000] (got -3)"
    std::string message;
    std::string keyPath; // e.g. "receivers[1].speed_mps"; empty for syntax, file and --set format errors
    int line = 0;        // 1-based line in the file when known, else 0
};

// The heading policies `policy.name` may take, as messages list them: the caller's registry
// (policyNames() of policy/PolicyRegistry.h), so that the file format does not depend on them.
using PolicyNames = std::vector<std::string>;

struct ScenarioLoadResult {
    std::optional<Scenario> scenario; // set exactly when there are no errors
    std::vector<ScenarioError> errors;
    bool ok() const { return scenario.has_value() && errors.empty(); }
};

// Parses and validates a scenario document. sourceName starts every message (the file name as the
// user gave it). overrides are "key.path=VALUE" strings (--set), applied to the JSON before
// validation: KEY is like `policy.standoff_m`, `receivers[1].speed_mps` or `receivers.1.speed_mps`;
// VALUE is read as JSON when it is a JSON value, else as a plain string (`policy.name=mii`).
// A missing top-level `name` resolves to the file name without `.msts.json`.
ScenarioLoadResult parseScenario(const QByteArray &json, const std::string &sourceName, const PolicyNames &policies,
                                 const std::vector<std::string> &overrides = {});

// Reads the file and parses it; an unreadable file is an error naming it, and so is one of more
// than 64 MiB, counted as it is read (a pipe, a FIFO or a device such as /dev/zero reads until its
// end or just past the limit). Time and memory are linear in the file (msts bench --loader).
ScenarioLoadResult loadScenarioFile(const std::string &path, const PolicyNames &policies,
                                    const std::vector<std::string> &overrides = {});

// The errors parseScenario would report for this scenario once saved (empty when it is valid),
// checked on its values directly, without JSON or text (ScenarioValidator); for scenarios built
// in code or edited in the user interface.
// Messages start with "scenario: " and the key path, e.g.
//   "scenario: receivers[1].speed_mps: must be in (0, 1000] (got -3)"
std::vector<ScenarioError> validateScenario(const Scenario &scenario, const PolicyNames &policies);

// Every field, resolved (defaults filled in), keys exactly as FORMATS.md.
QJsonObject scenarioToJson(const Scenario &scenario);

// Indented JSON text of scenarioToJson, keys in the order of FORMATS.md, numbers in shortest
// round-trip form, ending with a newline. parseScenario(serializeScenario(s)) gives s back.
QByteArray serializeScenario(const Scenario &scenario);

// Writes atomically (QSaveFile). On failure returns false and, if error is given, sets a message
// naming the file.
bool saveScenarioFile(const Scenario &scenario, const std::string &path, std::string *error);

} // namespace msts
