// msts validate: checks scenario files, printing every error (FORMATS.md "Validation").
#include "CommandLine.h"
#include "CommandStart.h"
#include "Commands.h"
#include "policy/PolicyRegistry.h"

#include "scenario/ScenarioIo.h"

namespace msts::cli {
namespace {

const std::vector<OptionSpec> &validateOptions()
{
    static const std::vector<OptionSpec> options{
        {"set", "KEY=VALUE", "Apply an override to every file before checking it (repeatable).", true},
        {"version", "", "Show the version and exit.", false},
    };
    return options;
}

} // namespace

std::string validateHelp()
{
    return "Usage: msts validate SCENARIO... [OPTIONS]\n"
           "Checks each scenario file. Prints 'FILE: ok' for a valid file and every error of an\n"
           "invalid one (on stderr, each naming the file and the key).\n\n"
        + optionsHelp(validateOptions())
        + "\nExit codes: 0 when every file is valid, 2 otherwise (or on bad usage).\n";
}

int validateCommand(const std::vector<std::string> &arguments)
{
    const ParsedArguments args = parseArguments(arguments, validateOptions());
    if (const int done = answerStandardOptions(args, "validate", validateHelp()); done >= 0)
        return done;
    if (args.positional.empty()) {
        return usageError("validate", "expected at least one SCENARIO file (see msts validate --help)");
    }
    bool allValid = true;
    for (const std::string &path : args.positional) {
        const ScenarioLoadResult result = loadScenarioFile(path, policyNames(), args.all("set"));
        if (result.ok()) {
            printOut(path + ": ok\n");
            continue;
        }
        allValid = false;
        printScenarioErrors(path, result);
    }
    return allValid ? kExitOk : kExitUsage;
}

} // namespace msts::cli
