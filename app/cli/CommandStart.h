#pragma once
// The start that run, montecarlo, figures and merge share, in the order they check it: the
// positional arguments, --out DIR, the command's own options, then the scenario with its
// overrides, then --out against what may be replaced, all before any work.
#include "CommandLine.h"
#include "model/Scenario.h"
#include "output/OutputKinds.h"

#include <optional>
#include <string>
#include <vector>

namespace msts::cli {

// Prints "msts COMMAND: MESSAGE" and returns kExitUsage.
int usageError(const std::string &command, const std::string &message);

// The usage error of a command that takes one SCENARIO file and --out DIR ("" when both are
// given), e.g. "expected one SCENARIO file, got 2 (see msts run --help)".
std::string scenarioAndOutError(const std::string &command, const ParsedArguments &args);

// "--out DIR is required (see msts COMMAND --help)" when --out is missing or empty, else "".
std::string outError(const std::string &command, const ParsedArguments &args);

// --policies (default: every registered policy) and --threads (default: the hardware's).
bool readPoliciesAndThreads(const ParsedArguments &args, std::vector<std::string> &policies, int &threads,
                            std::string &error);

struct CommandScenario {
    std::string path; // the SCENARIO argument
    Scenario scenario;
    std::string out; // --out
};

// The SCENARIO loaded with the command's overrides (collectScenarioOverrides), and --out checked
// for `kinds` (checkOutputFolder). On failure the errors are printed and `exitCode` is set.
std::optional<CommandScenario> loadCommandScenario(const std::string &command, const ParsedArguments &args,
                                                   const std::vector<const OutputKind *> &kinds, int &exitCode);

} // namespace msts::cli
