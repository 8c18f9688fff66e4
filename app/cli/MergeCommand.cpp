// msts merge: the shard folders of one Monte Carlo study (msts montecarlo --shard I/N) combined
// into the study's summary.csv, per_step.csv and run.json, equal to an unsharded run's.
#include "CommandLine.h"
#include "CommandStart.h"
#include "Commands.h"
#include "OutputCheck.h"

#include "sim/MonteCarlo.h"
#include "output/MonteCarloMerge.h"
#include "output/MonteCarloWriter.h"

#include <chrono>
#include <exception>

namespace msts::cli {
namespace {

const std::vector<OptionSpec> &mergeOptions()
{
    static const std::vector<OptionSpec> options{
        {"out", "DIR", "Write the study folder here (required). Replaces only an empty folder or an earlier study or shard folder.", false},
        {"version", "", "Show the version and exit.", false},
    };
    return options;
}

} // namespace

std::string mergeHelp()
{
    return "Usage: msts merge SHARD_DIR... --out DIR\n"
           "Combines the shard folders of one Monte Carlo study (msts montecarlo --shard I/N, one\n"
           "folder for each I in 0..N-1) into DIR: summary.csv, per_step.csv and run.json, the same\n"
           "bytes an unsharded run writes (apart from the timings, mean_compute_us and run.json).\n"
           "The shards must come from the same scenario, seed, runs, policies and program version;\n"
           "an error names the folder that does not fit.\n\n"
        + optionsHelp(mergeOptions())
        + "\nExit codes: 0 success, 1 a shard folder that is unreadable, incomplete or does not fit,\n"
          "or an output that cannot be written, 2 bad usage, a DIR in the way (only an empty folder or\n"
          "an earlier study or shard folder holding nothing but its files is replaced), or a shard file\n"
          "no shard can hold (a count in run.json out of range, a malformed or impossible number in\n"
          "blocks.csv or runs.csv).\n";
}

int mergeCommand(const std::vector<std::string> &arguments)
{
    const ParsedArguments args = parseArguments(arguments, mergeOptions());
    if (const int done = answerStandardOptions(args, "merge", mergeHelp()); done >= 0)
        return done;
    if (args.positional.empty()) {
        return usageError("merge", "expected one or more SHARD_DIR folders (see msts merge --help)");
    }
    if (const std::string error = outError("merge", args); !error.empty())
        return usageError("merge", error);
    const std::string out = args.value("out");
    std::string error;
    if (const int refused = checkOutputFolder("merge", out, monteCarloOutputKinds()); refused >= 0)
        return refused;

    try {
        const auto started = std::chrono::steady_clock::now();
        MonteCarloMerger merger;
        for (const std::string &dir : args.positional)
            if (!merger.add(dir)) {
                printErr("msts merge: " + merger.errorString() + "\n");
                return merger.invalidInput() ? kExitUsage : kExitFailure;
            }
        if (!merger.finish()) {
            printErr("msts merge: " + merger.errorString() + "\n");
            return merger.invalidInput() ? kExitUsage : kExitFailure;
        }
        const MonteCarloSummary summary = summarizeMonteCarlo(merger.data());
        MonteCarloProvenance provenance = merger.provenance();
        provenance.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        std::string target;
        std::string warning;
        std::vector<NonFiniteColumn> nonFinite;
        if (!writeMonteCarloStudy(out, merger.data(), summary, provenance, error, &target, nullptr, &warning, &nonFinite)) {
            printErr("msts merge: " + error + "\n");
            return kExitFailure;
        }
        if (!warning.empty())
            printErr("msts merge: warning: " + warning + "\n");
        const Scenario &s = provenance.scenario;
        printOut("msts merge: wrote " + target + " (summary.csv, per_step.csv, paired.csv, run.json)\n"
                 + format("scenario '%s', seed %llu, %lld paired runs of %zu policies, %d steps of %g s, from %zu shards\n",
                          s.name.c_str(), static_cast<unsigned long long>(s.seed),
                          static_cast<long long>(provenance.runs), provenance.policies.size(), s.time.steps(),
                          s.time.stepS, provenance.mergedFrom.size())
                 + monteCarloSummaryTable(summary) + nonFiniteWarning(nonFinite));
    } catch (const std::exception &e) {
        printErr(std::string("msts merge: ") + e.what() + "\n");
        return kExitFailure;
    }
    return kExitOk;
}

} // namespace msts::cli
