#include "CommandStart.h"

#include "OutputCheck.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"

#include <algorithm>
#include <thread>

namespace msts::cli {

int usageError(const std::string &command, const std::string &message)
{
    printErr("msts " + command + ": " + message + "\n");
    return kExitUsage;
}

std::string outError(const std::string &command, const ParsedArguments &args)
{
    if (!args.isSet("out") || args.value("out").empty())
        return "--out DIR is required (see msts " + command + " --help)";
    return {};
}

std::string scenarioAndOutError(const std::string &command, const ParsedArguments &args)
{
    if (args.positional.size() != 1)
        return format("expected one SCENARIO file, got %zu (see msts %s --help)", args.positional.size(),
                      command.c_str());
    return outError(command, args);
}

bool readPoliciesAndThreads(const ParsedArguments &args, std::vector<std::string> &policies, int &threads,
                            std::string &error)
{
    if (args.isSet("policies")) {
        if (!parsePolicyList(args.value("policies"), policies, error))
            return false;
    } else {
        policies = policyNames();
    }
    if (args.isSet("threads"))
        return parseThreadCount(args.value("threads"), threads, error);
    threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    return true;
}

std::optional<CommandScenario> loadCommandScenario(const std::string &command, const ParsedArguments &args,
                                                   const std::vector<const OutputKind *> &kinds, int &exitCode)
{
    std::vector<std::string> overrides;
    std::string error;
    if (!collectScenarioOverrides(args, overrides, error)) {
        exitCode = usageError(command, error);
        return std::nullopt;
    }
    CommandScenario started;
    started.path = args.positional.front();
    ScenarioLoadResult loaded = loadScenarioFile(started.path, policyNames(), overrides);
    if (!loaded.ok()) {
        printScenarioErrors(started.path, loaded);
        exitCode = kExitUsage;
        return std::nullopt;
    }
    started.scenario = std::move(*loaded.scenario);
    started.out = args.value("out");
    if (const int refused = checkOutputFolder(command, started.out, kinds); refused >= 0) {
        exitCode = refused; // before the work, not after it
        return std::nullopt;
    }
    return started;
}

} // namespace msts::cli
