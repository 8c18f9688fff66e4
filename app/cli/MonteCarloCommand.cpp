// msts montecarlo: N paired runs per policy of a scenario, spread over threads, reduced in
// FORMATS.md's fixed order and written as summary.csv, per_step.csv and run.json (or, with
// --shard I/N, the shard's block sums for msts merge).
#include "CommandLine.h"
#include "CommandStart.h"
#include "Commands.h"
#include "InterruptGuard.h"
#include "ProgressReporter.h"

#include "sim/MonteCarlo.h"
#include "output/MonteCarloWriter.h"

#include <exception>

namespace msts::cli {
namespace {

const std::vector<OptionSpec> &monteCarloOptions()
{
    static const std::vector<OptionSpec> options{
        {"runs", "N", "Paired runs per policy (required, 1 to 1000000).", false},
        {"out", "DIR",
         "Write the study folder here (required). Replaces only an empty folder or an earlier study or shard folder.",
         false},
        {"policies", "LIST",
         "Comma-separated policies (default: all registered, ecm,mii,mia,random,fixed); ecm@hN and mii@hN plan N steps "
         "ahead (receding horizon, N in 1..50), e.g. ecm,ecm@h5,ecm@h10.",
         false},
        {"seed", "N", "Random seed (same as --set seed=N).", false},
        {"threads", "K", "Worker threads (default: all cores).", false},
        {"duration-s", "S", "Simulated duration in seconds (same as --set time.duration_s=S).", false},
        {"set", "KEY=VALUE", "Override a scenario field, e.g. receivers[1].speed_mps=90 (repeatable).", true},
        {"shard", "I/N",
         "Run only the blocks of shard I of N (block b belongs to shard b mod N); merge them with msts merge.", false},
        {"version", "", "Show the version and exit.", false},
    };
    return options;
}

bool parseShard(const std::string &text, MonteCarloShard &shard, std::string &error)
{
    const std::size_t slash = text.find('/');
    long long index = 0, count = 0;
    if (slash == std::string::npos || !parseInteger(text.substr(0, slash), index)
        || !parseInteger(text.substr(slash + 1), count) || count < 1 || count > kMonteCarloMaxShards || index < 0 || index >= count) {
        error = "--shard: must be I/N with 0 <= I < N, e.g. 0/4 (got '" + text + "')";
        return false;
    }
    shard.index = static_cast<int>(index);
    shard.count = static_cast<int>(count);
    return true;
}

std::string summaryHeaderText(const Scenario &s, std::int64_t runs, std::size_t policies, int threads, double wallTimeS)
{
    return format("scenario '%s', seed %llu, %lld paired runs of %zu %s, %d steps of %g s, %d threads, "
                  "wall time %.2f s\n",
                  s.name.c_str(), static_cast<unsigned long long>(s.seed), static_cast<long long>(runs), policies,
                  policies == 1 ? "policy" : "policies", s.time.steps(), s.time.stepS, threads, wallTimeS);
}

// The runs of each policy that the shard computes.
std::int64_t runsInShard(long long runs, const MonteCarloShard &shard)
{
    std::int64_t count = 0;
    for (int b : monteCarloShardBlocks(runs, shard))
        count += monteCarloBlockEnd(b, runs) - monteCarloBlockBegin(b);
    return count;
}

// Writes the study (a shard folder when sharded) to `out` and says what it wrote; the exit code.
int writeStudy(const Scenario &scenario, const MonteCarloOptions &options, bool sharded,
               const MonteCarloOutcome &outcome, const std::string &out)
{
    const long long runs = options.runs;
    MonteCarloProvenance provenance;
    provenance.scenario = scenario;
    provenance.policies = options.policies;
    provenance.runs = runs;
    provenance.threads = outcome.threads;
    provenance.wallTimeS = outcome.wallTimeS;
    provenance.shard = options.shard;
    std::string error;
    std::string target;
    std::string warning;
    std::vector<NonFiniteColumn> nonFinite;
    bool written = false;
    MonteCarloSummary summary;
    if (sharded) {
        written = writeMonteCarloShard(out, outcome.data, provenance, error, &target, InterruptGuard::flag(), &warning);
    } else {
        summary = summarizeMonteCarlo(outcome.data);
        written = writeMonteCarloStudy(out, outcome.data, summary, provenance, error, &target, InterruptGuard::flag(),
                                       &warning, &nonFinite);
    }
    if (!written) {
        if (InterruptGuard::interrupted()) {
            printErr("msts montecarlo: interrupted; no output written\n");
            return InterruptGuard::exitCode();
        }
        printErr("msts montecarlo: " + error + "\n");
        return kExitFailure;
    }

    if (sharded) {
        const std::vector<int> blocks = monteCarloShardBlocks(runs, options.shard);
        const std::int64_t shardRuns = runsInShard(runs, options.shard);
        printOut(format("msts montecarlo: wrote shard %d/%d to %s (blocks.csv, runs.csv, run.json): %zu of %d blocks, "
                        "%lld of %lld runs per policy\n",
                        options.shard.index, options.shard.count, target.c_str(), blocks.size(),
                        monteCarloBlockCount(runs), static_cast<long long>(shardRuns), runs) +
                 summaryHeaderText(scenario, runs, options.policies.size(), outcome.threads, outcome.wallTimeS) +
                 "combine the shard folders with: msts merge SHARD_DIR... --out DIR\n");
    } else {
        printOut("msts montecarlo: wrote " + target + " (summary.csv, per_step.csv, paired.csv, run.json)\n" +
                 summaryHeaderText(scenario, runs, options.policies.size(), outcome.threads, outcome.wallTimeS) +
                 monteCarloSummaryTable(summary) + nonFiniteWarning(nonFinite));
    }
    if (!warning.empty())
        printErr("msts montecarlo: warning: " + warning + "\n");
    if (InterruptGuard::interrupted()) { // too late to stop: the folder is complete
        printErr("msts montecarlo: interrupted after " + target + " was written (it is complete)\n");
        return InterruptGuard::exitCode();
    }
    return kExitOk;
}

} // namespace

std::string monteCarloSummaryTable(const MonteCarloSummary &summary)
{
    std::string text = format("%-8s %-16s %6s %11s %23s %12s %10s %10s %8s %9s %17s %13s %11s\n", "policy", "target",
                              "runs", "RMSE (m)", "95% CI (m)", "RMSE (m/s)", "median (m)", "p95 (m)", "diverged",
                              "mean NEES", "95% band", "steps in band", "compute us");
    for (const MonteCarloSummaryRow &r : summary.rows) {
        const std::string ci = r.hasInterval ? format("[%.2f, %.2f]", r.positionRmseLowM, r.positionRmseHighM) : "-";
        const std::string band = format("[%.3f, %.3f]", r.neesBandLow, r.neesBandHigh);
        text += format("%-8s %-16s %6lld %11.2f %23s %12.3f %10.2f %10.2f %8lld %9.3f %17s %12.1f%% %11.1f\n",
                       r.policy.c_str(), r.target.c_str(), static_cast<long long>(r.runs), r.positionRmseM, ci.c_str(),
                       r.velocityRmseMps, r.positionMedianM, r.positionP95M, static_cast<long long>(r.diverged),
                       r.meanNees, band.c_str(), 100.0 * r.neesStepsInBand, r.meanComputeUs);
    }
    if (!summary.paired.empty()) {
        text += format("\npaired against %s, run by run (paired.csv):\n", summary.paired.front().reference.c_str());
        text += format("%-8s %-16s %12s %16s %23s %12s\n", "policy", "target", "RMSE ratio", "RMSE diff (m)",
                       "95% CI of diff (m)", "runs better");
        for (const MonteCarloPairedRow &r : summary.paired) {
            const MeanInterval &d = r.positionRmseDifferenceM;
            const std::string ci = d.hasInterval ? format("[%.2f, %.2f]", d.low, d.high) : "-";
            text += format("%-8s %-16s %12.3f %16.2f %23s %12lld\n", r.policy.c_str(), r.target.c_str(),
                           r.positionRmseRatio, d.mean, ci.c_str(), static_cast<long long>(r.runsBetter));
        }
    }
    return text;
}

std::string monteCarloHelp()
{
    return "Usage: msts montecarlo SCENARIO --runs N --out DIR [OPTIONS]\n"
           "Runs N paired simulations of SCENARIO per policy: run r of every policy sees the same\n"
           "truth and the same measurement noise. The runs are spread over --threads workers; sums\n"
           "are taken in fixed blocks of 64 runs, so the same seed gives byte-identical files\n"
           "whatever the thread count (FORMATS.md \"Monte Carlo output\"). DIR receives\n"
           "summary.csv (per policy and target: RMSEs with 95% intervals, median and 95th\n"
           "percentile of the per-run RMSE, diverged runs, mean NEES with its 95% chi-square band,\n"
           "policy compute time, the fraction of steps whose mean NEES is in its band),\n"
           "per_step.csv (per step: RMSEs, mean NEES and its band, PCRLB), paired.csv (every\n"
           "policy against the first, run by run: the RMSE ratio and the mean per-run RMSE\n"
           "difference with its 95% interval) and run.json.\n\n"
           "With --shard I/N only the blocks of shard I run (block b belongs to shard b mod N) and\n"
           "DIR receives the shard's sums (blocks.csv, runs.csv, run.json); 'msts merge' combines\n"
           "the N shard folders into the same files an unsharded run gives.\n\n"
           "Progress goes to stderr (a bar on a terminal, else a line at every 10%). Ctrl-C stops\n"
           "within a second and leaves no output folder. The folder appears only when complete.\n"
           "An existing DIR is replaced only when it is empty or an earlier study or shard folder\n"
           "holding nothing but its files; anything else is refused (exit 2) before the runs start.\n\n" +
           optionsHelp(monteCarloOptions()) +
           "\nExit codes: 0 success, 1 runtime failure, 2 bad usage, invalid scenario or a DIR in the\n"
           "way, 130 interrupted (Ctrl-C; 143 for SIGTERM).\n";
}

int monteCarloCommand(const std::vector<std::string> &arguments)
{
    const ParsedArguments args = parseArguments(arguments, monteCarloOptions());
    const auto usage = [](const std::string &message) { return usageError("montecarlo", message); };
    if (const int done = answerStandardOptions(args, "montecarlo", monteCarloHelp()); done >= 0)
        return done;
    if (const std::string error = scenarioAndOutError("montecarlo", args); !error.empty())
        return usage(error);
    if (!args.isSet("runs"))
        return usage("--runs N is required (see msts montecarlo --help)");
    long long runs = 0;
    if (!parseInteger(args.value("runs"), runs) || runs < 1 || runs > kMonteCarloMaxRuns)
        return usage("--runs: must be an integer from 1 to 1000000 (got '" + args.value("runs") + "')");

    MonteCarloOptions options;
    options.runs = runs;
    std::string error;
    if (!readPoliciesAndThreads(args, options.policies, options.threads, error))
        return usage(error);
    const bool sharded = args.isSet("shard");
    if (sharded && !parseShard(args.value("shard"), options.shard, error))
        return usage(error);
    options.keepBlockSums = sharded; // a shard folder holds its block sums

    int exitCode = kExitOk;
    const std::optional<CommandScenario> started =
        loadCommandScenario("montecarlo", args, monteCarloOutputKinds(), exitCode);
    if (!started)
        return exitCode;
    const std::string &path = started->path;
    const Scenario &scenario = started->scenario;
    const std::string &out = started->out;

    InterruptGuard interrupts;
    {
        const std::string shardText =
            sharded ? format(" (shard %d/%d: %lld of them)", options.shard.index, options.shard.count,
                             static_cast<long long>(runsInShard(runs, options.shard)))
                    : std::string();
        printErr(format("msts montecarlo: %lld runs x %zu %s%s, %d steps each, on %d threads; Ctrl-C stops\n", runs,
                        options.policies.size(), options.policies.size() == 1 ? "policy" : "policies",
                        shardText.c_str(), scenario.time.steps(), options.threads));
    }
    ProgressReporter progress("msts montecarlo");
    options.cancel = InterruptGuard::flag();
    options.progress = [&progress](std::int64_t done, std::int64_t total) { progress.update(done, total); };
    MonteCarloOutcome outcome;
    try {
        outcome = runMonteCarlo(scenario, options);
    } catch (const std::exception &e) {
        progress.finish();
        printErr("msts montecarlo: " + path + ": " + e.what() + "\n");
        return kExitFailure;
    }
    progress.finish();
    if (outcome.cancelled || InterruptGuard::interrupted()) {
        printErr("msts montecarlo: interrupted; no output written\n");
        return InterruptGuard::exitCode();
    }
    if (!outcome.ok) {
        printErr("msts montecarlo: " + path + ": " + outcome.error + "\n");
        return kExitFailure;
    }

    return writeStudy(scenario, options, sharded, outcome, out);
}

} // namespace msts::cli
