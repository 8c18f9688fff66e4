// msts bench: per-step compute time of every policy and solver on the same predictions, the EKF
// update and whole-run speed, for a scenario and its variant with one more UAV.
#include "CommandLine.h"
#include "Commands.h"
#include "LoaderBench.h"
#include "PolicyBench.h"
#include "policy/PolicyRegistry.h"

#include "scenario/ScenarioIo.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

#include <cmath>
#include <exception>
#include <filesystem>

namespace msts::cli {
namespace {

const char *const kDefaultScenario = "scenarios/paper-2010.msts.json";

const std::vector<OptionSpec> &benchOptions()
{
    static const std::vector<OptionSpec> options{
        {"steps", "N", "Steps of the recorded trajectory (default 200, at most the scenario's).", false},
        {"repeat", "N", "Timings of each decide() per step, of which the median counts (default 5).", false},
        {"budget-s", "S", "Time budget per policy and scenario, at least 3 steps are timed (default 5).", false},
        {"set", "KEY=VALUE", "Override a scenario field before benchmarking (repeatable).", true},
        {"loader", "", "Instead, time the scenario loader on large generated inputs (see above).", false},
        {"version", "", "Show the version and exit.", false},
    };
    return options;
}

// scenarios/paper-2010.msts.json of the source tree: from where this file was compiled, else the
// first one found in the executable's folder or its parents, else in the current folder.
std::string findDefaultScenario()
{
    std::vector<QString> candidates;
    const std::filesystem::path source(__FILE__);
    if (source.is_absolute())
        candidates.push_back(QString::fromStdString((source.parent_path().parent_path().parent_path() / kDefaultScenario).string()));
    QDir dir(QCoreApplication::applicationDirPath());
    for (int up = 0; up < 6; ++up) {
        candidates.push_back(dir.filePath(QLatin1String(kDefaultScenario)));
        if (!dir.cdUp())
            break;
    }
    candidates.push_back(QDir::current().filePath(QLatin1String(kDefaultScenario)));
    for (const QString &c : candidates)
        if (QFileInfo(c).isFile())
            return QDir::cleanPath(c).toStdString();
    return {};
}

bool readPositive(const ParsedArguments &args, const std::string &name, int &value, std::string &error)
{
    if (!args.isSet(name))
        return true;
    long long n = 0;
    if (!parseInteger(args.value(name), n) || n < 1 || n > 100000000) {
        error = "--" + name + ": must be a positive integer (got '" + args.value(name) + "')";
        return false;
    }
    value = static_cast<int>(n);
    return true;
}

std::string ratioText(const std::optional<double> &r)
{
    return r ? format("%.1fx", *r) : std::string("n/a (a time was zero or not measured)");
}

std::string reportText(const BenchReport &report, const BenchSettings &settings)
{
    std::string text = format("== %s: %d transmitter(s), %d receiver(s), %d target(s); %d recorded steps, "
                              "%d repeats, budget %g s per policy\n",
                              report.label.c_str(), report.transmitters, report.receivers, report.targets,
                              report.recordedSteps, settings.repeat, settings.budgetS);
    text += format("%-8s %-26s %6s %13s %13s\n", "policy", "solver", "steps", "median us", "p95 us");
    for (const PolicyBenchRow &row : report.rows) {
        if (!row.note.empty())
            text += format("%-8s %-26s %s\n", row.policy.c_str(), row.solver.c_str(), row.note.c_str());
        else
            text += format("%-8s %-26s %6d %13.2f %13.2f\n", row.policy.c_str(), row.solver.c_str(), row.timing.steps,
                           row.timing.medianUs, row.timing.p95Us);
    }
    text += format("%-8s %-26s %6d %13.3f %13.3f   (Ekf::update, %d channels)\n", "ekf", "update",
                   report.ekfUpdate.steps, report.ekfUpdate.medianUs, report.ekfUpdate.p95Us, report.ekfChannels);
    text += format("whole run (Simulation::step with mia): %.0f steps/s\n", report.wholeRunStepsPerS);
    text += "ratio MII grid / MIA: " + ratioText(report.miiGridOverMia) + "\n";
    text += "ratio ECM grid / ECM quasi-Newton: " + ratioText(report.ecmGridOverQuasiNewton) + "\n";
    text += "ratio horizon 10 / horizon 5: ECM " + ratioText(report.ecmHorizon10Over5) + ", MII " +
            ratioText(report.miiHorizon10Over5) + "\n";
    if (report.miaAirspaceOverNone || report.miiGridAirspaceOverNone) {
        text += "ratio MIA with / without airspace: " + ratioText(report.miaAirspaceOverNone) + "\n";
        text += "ratio MII grid with / without airspace: " + ratioText(report.miiGridAirspaceOverNone) + "\n";
    }
    if (report.ecmCompared > 0)
        text += format("ECM quasi-Newton cost within 1%% of the grid's: %d of %d steps (%.1f%%)\n", report.ecmWithin,
                       report.ecmCompared, 100.0 * report.ecmWithin / report.ecmCompared);
    else
        text += "ECM quasi-Newton cost within 1% of the grid's: n/a (no step timed with both)\n";
    return text + "\n";
}

} // namespace

std::string benchHelp()
{
    return "Usage: msts bench [SCENARIO] [OPTIONS]\n"
           "Times every policy and solver (ecm grid and quasi-newton, mii grid and quasi-newton, mia,\n"
           "random, fixed) on the same predicted states, recorded from one MIA run of SCENARIO, then\n"
           "the EKF update and a whole run; then the same with one more UAV at (10000, 0) m.\n"
           "Per step the median of the repeats counts; the table gives the median and the 95th\n"
           "percentile over steps. Default SCENARIO: "
        + std::string(kDefaultScenario) + " of the source tree.\n"
          "With --loader (and no SCENARIO): loads a 16 MB unknown key, a 60 MB array, a 63 MB valid\n"
          "document, 60 MB of unknown keys, 60 MB of million-element arrays and /dev/zero, each in a\n"
          "child process, and prints each one's wall time, CPU time, peak resident memory and outcome.\n\n"
        + optionsHelp(benchOptions())
        + "\nExit codes: 0 success, 1 runtime failure, 2 bad usage or invalid scenario.\n";
}

int benchCommand(const std::vector<std::string> &arguments)
{
    const ParsedArguments args = parseArguments(arguments, benchOptions());
    if (const int done = answerStandardOptions(args, "bench", benchHelp()); done >= 0)
        return done;
    if (args.isSet("loader"))
        return args.positional.empty() ? runLoaderBench()
                                       : (printErr("msts bench: --loader takes no SCENARIO\n"), kExitUsage);
    if (args.positional.size() > 1) {
        printErr("msts bench: expected at most one SCENARIO file (see msts bench --help)\n");
        return kExitUsage;
    }
    BenchSettings settings;
    std::string error;
    if (!readPositive(args, "steps", settings.steps, error) || !readPositive(args, "repeat", settings.repeat, error)) {
        printErr("msts bench: " + error + "\n");
        return kExitUsage;
    }
    if (args.isSet("budget-s")
        && (!parseNumber(args.value("budget-s"), settings.budgetS) || !(settings.budgetS >= 0.0)
            || !std::isfinite(settings.budgetS))) {
        printErr("msts bench: --budget-s: must be a number of seconds >= 0 (got '" + args.value("budget-s") + "')\n");
        return kExitUsage;
    }
    std::string path = args.positional.empty() ? findDefaultScenario() : args.positional.front();
    if (path.empty()) {
        printErr(std::string("msts bench: no SCENARIO given and ") + kDefaultScenario
                 + " not found near the executable or in the current folder; pass its path\n");
        return kExitUsage;
    }
    const ScenarioLoadResult loaded = loadScenarioFile(path, policyNames(), args.all("set"));
    if (!loaded.ok()) {
        printScenarioErrors(path, loaded);
        return kExitUsage;
    }
    try {
        printOut(versionText() + " bench of " + path + "\n\n");
        const BenchReport base = benchScenario(*loaded.scenario, loaded.scenario->name, settings);
        printOut(reportText(base, settings));
        const Scenario extended = withExtraUav(*loaded.scenario);
        const BenchReport more = benchScenario(
            extended, loaded.scenario->name + " + " + extended.receivers.back().name + " at (10000, 0) m", settings);
        printOut(reportText(more, settings));
    } catch (const std::exception &e) {
        printErr("msts bench: " + path + ": " + e.what() + "\n");
        return kExitFailure;
    }
    return kExitOk;
}

} // namespace msts::cli
