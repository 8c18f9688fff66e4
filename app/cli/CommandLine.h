#pragma once
// The small argument parser the `msts` commands share, their exit codes and text helpers.
// Options are `--name VALUE` or `--name=VALUE`; `--` ends the options; `-h` is `--help`.
#include "output/CsvRow.h"

#include <map>
#include <string>
#include <vector>

namespace msts {
struct ScenarioLoadResult;
}

namespace msts::cli {

// Exit codes of every command.
enum ExitCode : int {
    kExitOk = 0,
    kExitFailure = 1, // runtime failure: a file that cannot be written, an exception
    kExitUsage = 2,   // bad usage, an invalid scenario, or an output folder in the way
};

struct OptionSpec {
    std::string name;      // without the dashes: "out"
    std::string valueName; // empty: a flag
    std::string help;
    bool repeatable = false;
};

struct ParsedArguments {
    std::map<std::string, std::vector<std::string>> values; // a flag holds one empty string
    std::vector<std::string> positional;
    std::string error; // empty: parsed

    bool isSet(const std::string &name) const { return values.count(name) > 0; }
    // The last value given, or fallback.
    std::string value(const std::string &name, const std::string &fallback = {}) const;
    std::vector<std::string> all(const std::string &name) const;
};

// --help is always accepted (and -h); --version too.
ParsedArguments parseArguments(const std::vector<std::string> &arguments, const std::vector<OptionSpec> &options);

// What every command does first with its parsed arguments: a parse error is reported as
// "msts COMMAND: ERROR (see msts COMMAND --help)" (kExitUsage); --help prints help and --version
// the version (kExitOk). Returns that exit code, or -1 when the command goes on.
int answerStandardOptions(const ParsedArguments &args, const std::string &command, const std::string &help);

// "  --out DIR      Write the run here." lines, aligned.
std::string optionsHelp(const std::vector<OptionSpec> &options);

// "msts 0.1.0"
std::string versionText();

// printf-style formatting into a std::string.
std::string format(const char *pattern, ...) __attribute__((format(printf, 1, 2)));

// Whole-string parses: false unless the text is exactly a number of that kind.
bool parseInteger(const std::string &text, long long &value);
bool parseNumber(const std::string &text, double &value);

// "--policies ecm,mia": registered names, none twice, in the order given. False with an error
// naming the option and the bad name.
bool parsePolicyList(const std::string &text, std::vector<std::string> &policies, std::string &error);
// "--threads K": 1 to 4096. False with an error naming the option.
bool parseThreadCount(const std::string &text, int &threads, std::string &error);

// The scenario overrides of a command: its --set KEY=VALUE options, then --seed N,
// --duration-s S and --policy NAME (when the command has them) as seed=N, time.duration_s=S and
// policy.name=NAME, each checked first with an error naming the option.
bool collectScenarioOverrides(const ParsedArguments &args, std::vector<std::string> &overrides, std::string &error);

// "ecm, mii, mia, random, fixed": the registered policies, as messages list them.
std::string joinedPolicyNames();

// A scenario that did not load: every error (each names the file and the key) on stderr.
void printScenarioErrors(const std::string &path, const ScenarioLoadResult &result);

// "warning: N non-finite values written as empty cells (decisions.cost N, ...)\n", or "" when
// nothing was emptied: the same line after a run, a study and a merge.
std::string nonFiniteWarning(const std::vector<NonFiniteColumn> &columns);

void printOut(const std::string &text);
void printErr(const std::string &text);

} // namespace msts::cli
