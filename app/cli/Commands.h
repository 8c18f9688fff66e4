#pragma once
// The `msts` commands. Each takes the arguments after its name and returns an exit code
// (CommandLine.h); each has a help text for `msts help COMMAND` and `msts COMMAND --help`.
#include <string>
#include <vector>

namespace msts {
struct MonteCarloSummary;
}

namespace msts::cli {

int runCommand(const std::vector<std::string> &arguments);
std::string runHelp();

int validateCommand(const std::vector<std::string> &arguments);
std::string validateHelp();

int benchCommand(const std::vector<std::string> &arguments);
std::string benchHelp();

int monteCarloCommand(const std::vector<std::string> &arguments);
std::string monteCarloHelp();

int mergeCommand(const std::vector<std::string> &arguments);
std::string mergeHelp();

// Renders the paper's figures offscreen; the only command that makes a (GUI) application of its
// own, so every other command stays headless.
int figuresCommand(const std::vector<std::string> &arguments);
std::string figuresHelp();

// The table of summary.csv that montecarlo and merge print.
std::string monteCarloSummaryTable(const MonteCarloSummary &summary);

} // namespace msts::cli
