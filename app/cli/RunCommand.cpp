// msts run: one simulation of a scenario, written as a run folder (FORMATS.md "Run output").
#include "CommandLine.h"
#include "CommandStart.h"
#include "Commands.h"
#include "InterruptGuard.h"

#include "sim/RunSummary.h"
#include "output/RunToFolder.h"
#include "sim/Simulation.h"

#include <cmath>
#include <exception>

namespace msts::cli {
namespace {

const std::vector<OptionSpec> &runOptions()
{
    static const std::vector<OptionSpec> options{
        {"out", "DIR", "Write the run folder here (required). Replaces only an empty folder or an earlier run folder.", false},
        {"policy", "NAME", "Heading policy (same as --set policy.name=NAME).", false},
        {"seed", "N", "Random seed (same as --set seed=N).", false},
        {"duration-s", "S", "Simulated duration in seconds (same as --set time.duration_s=S).", false},
        {"set", "KEY=VALUE", "Override a scenario field, e.g. receivers[1].speed_mps=90 (repeatable).", true},
        {"version", "", "Show the version and exit.", false},
    };
    return options;
}

void printSummary(const RunOutcome &outcome, const Simulation &sim, const RunSummary &summary)
{
    const Scenario &s = sim.scenario();
    std::string text = "msts run: wrote " + outcome.targetPath
        + " (tracks.csv, platforms.csv, measurements.csv, decisions.csv, run.json)\n";
    text += format("scenario '%s', policy %s, seed %llu, %d steps of %g s\n", s.name.c_str(), sim.policyName().c_str(),
                   static_cast<unsigned long long>(s.seed), summary.steps(), s.time.stepS);
    text += format("%-20s %14s %12s %16s %14s  %s\n", "target", "final pos (m)", "RMS pos (m)", "final vel (m/s)",
                   "RMS vel (m/s)", "diverged");
    for (const TargetSummary &t : summary.targets())
        text += format("%-20s %14.2f %12.2f %16.3f %14.3f  %s\n", t.name.c_str(), t.finalPositionErrorM,
                       t.rmsPositionErrorM, t.finalVelocityErrorMps, t.rmsVelocityErrorMps,
                       t.diverged ? "yes" : "no");
    const RunCounters &c = sim.counters();
    text += format("policy compute time: %.1f us per step (mean)\n", summary.meanComputeUs());
    text += format("counters: excluded channels %lld, prior fallbacks %lld, rejected updates %lld, "
                   "invalid headings %lld, constraint fallbacks %lld\n",
                   static_cast<long long>(c.excludedChannels), static_cast<long long>(c.priorFallbacks),
                   static_cast<long long>(c.rejectedUpdates), static_cast<long long>(c.invalidHeadings),
                   static_cast<long long>(c.constraintFallbacks));
    if (s.airspace != Airspace{}) { // what the run.json fields say (MODEL.md 11)
        text += "airspace:";
        if (!s.airspace.noFly.empty() && std::isfinite(c.minZoneClearanceM))
            text += format(" least zone clearance %.2f m%s", c.minZoneClearanceM,
                           std::isfinite(c.minSeparationSeenM) ? "," : "");
        if (std::isfinite(c.minSeparationSeenM))
            text += format(" least separation %.1f m (required %g m)", c.minSeparationSeenM, s.airspace.minSeparationM);
        text += "\n";
    }
    text += nonFiniteWarning(outcome.nonFiniteByColumn);
    text += format("wall time: %.2f s\n", outcome.wallTimeS);
    printOut(text);
}

} // namespace

std::string runHelp()
{
    return "Usage: msts run SCENARIO --out DIR [OPTIONS]\n"
           "Runs one simulation of SCENARIO (a *.msts.json file) and writes its output folder DIR:\n"
           "tracks.csv, platforms.csv, measurements.csv, decisions.csv and run.json. The folder\n"
           "appears only when the run is complete. An existing DIR is replaced only when it is\n"
           "empty or an earlier run folder holding nothing but those files; anything else is\n"
           "refused before the run starts, and left untouched. Ctrl-C (or SIGTERM) stops within a\n"
           "second and leaves no output folder.\n\n"
        + optionsHelp(runOptions())
        + "\nExit codes: 0 success, 1 runtime failure, 2 bad usage, invalid scenario or a DIR in the\n"
          "way, 130 interrupted (Ctrl-C; 143 for SIGTERM).\n";
}

int runCommand(const std::vector<std::string> &arguments)
{
    const ParsedArguments args = parseArguments(arguments, runOptions());
    if (const int done = answerStandardOptions(args, "run", runHelp()); done >= 0)
        return done;
    if (const std::string error = scenarioAndOutError("run", args); !error.empty())
        return usageError("run", error);
    int exitCode = kExitOk;
    const std::optional<CommandScenario> started = loadCommandScenario("run", args, runOutputKinds(), exitCode);
    if (!started)
        return exitCode;
    const std::string &path = started->path;
    const std::string &out = started->out;

    InterruptGuard interrupts;
    try {
        Simulation sim(started->scenario);
        RunSummary summary(sim.scenario());
        const RunOutcome outcome =
            runToFolder(sim, out, &summary, -1, [] { return InterruptGuard::interrupted(); });
        if (!outcome.ok) {
            if (outcome.cancelled || InterruptGuard::interrupted()) {
                printErr("msts run: interrupted; no output written\n");
                return InterruptGuard::exitCode();
            }
            printErr("msts run: " + outcome.error + "\n");
            return kExitFailure;
        }
        printSummary(outcome, sim, summary);
        if (!outcome.warning.empty())
            printErr("msts run: warning: " + outcome.warning + "\n");
        if (InterruptGuard::interrupted()) { // too late to stop: the folder is complete
            printErr("msts run: interrupted after " + outcome.targetPath + " was written (it is complete)\n");
            return InterruptGuard::exitCode();
        }
    } catch (const std::exception &e) {
        printErr("msts run: " + path + ": " + e.what() + "\n");
        return kExitFailure;
    }
    return kExitOk;
}

} // namespace msts::cli
