// msts figures: the paper's figures of a scenario for every policy (trajectories, headings, error
// norms of run 0) and the comparison of their RMSEs over N runs, drawn offscreen by the app's
// own map and chart code (ui/figures/PaperFigures.h).
#include "CommandLine.h"
#include "CommandStart.h"
#include "Commands.h"
#include "InterruptGuard.h"
#include "ProgressReporter.h"

#include "figures/PaperFigures.h"

#include <QApplication>

#include <exception>
#include <functional>

namespace msts::cli {
namespace {

const std::vector<OptionSpec> &figuresOptions()
{
    static const std::vector<OptionSpec> options{
        {"out", "DIR", "Write the figures here (required). Replaces only an empty folder or an earlier figures folder.", false},
        {"policies", "LIST", "Comma-separated policies (default: all registered, ecm,mii,mia,random,fixed).", false},
        {"runs", "N", "Paired runs per policy for the RMSE comparison (default 100, 1 to 1000000).", false},
        {"format", "png|svg", "Image format (default png).", false},
        {"size", "WxH", "Figure size in pixels (default 1200x900, each side 200 to 8000).", false},
        {"log-errors", "", "Logarithmic value axes on the single-run error figures.", false},
        {"linear-rmse", "", "A linear value axis on the RMSE comparison (default logarithmic).", false},
        {"seed", "N", "Random seed (same as --set seed=N).", false},
        {"threads", "K", "Worker threads of the study (default: all cores).", false},
        {"duration-s", "S", "Simulated duration in seconds (same as --set time.duration_s=S).", false},
        {"set", "KEY=VALUE", "Override a scenario field, e.g. receivers[1].speed_mps=90 (repeatable).", true},
        {"version", "", "Show the version and exit.", false},
    };
    return options;
}

constexpr int kMinSide = 200;
constexpr int kMaxSide = 8000;

bool parseSize(const std::string &text, QSize &size, std::string &error)
{
    const std::size_t x = text.find('x');
    long long w = 0, h = 0;
    if (x == std::string::npos || !parseInteger(text.substr(0, x), w) || !parseInteger(text.substr(x + 1), h)
        || w < kMinSide || h < kMinSide || w > kMaxSide || h > kMaxSide) {
        error = format("--size: must be WxH pixels, each from %d to %d, e.g. 1200x900 (got '%s')", kMinSide, kMaxSide,
                       text.c_str());
        return false;
    }
    size = QSize(static_cast<int>(w), static_cast<int>(h));
    return true;
}

bool parseFormat(const std::string &text, ui::FigureFormat &format, std::string &error)
{
    if (text == "png" || text == "svg") {
        format = text == "svg" ? ui::FigureFormat::Svg : ui::FigureFormat::Png;
        return true;
    }
    error = "--format: must be png or svg (got '" + text + "')";
    return false;
}

// The widgets need a QApplication; with no display (a batch node, CI) the offscreen platform
// draws just the same. QT_QPA_PLATFORM set by the user wins.
int renderWithApplication(const std::function<int()> &render)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    static char name[] = "msts";
    static char *argv[] = {name, nullptr};
    int argc = 1;
    QApplication app(argc, argv);
    return render();
}

} // namespace

std::string figuresHelp()
{
    return "Usage: msts figures SCENARIO --out DIR [OPTIONS]\n"
           "Renders the paper's figures of SCENARIO for every policy, with the app's own map and\n"
           "chart code, offscreen (no display needed). For each policy, from run 0:\n"
           "  POLICY-trajectories.EXT  UAV and target tracks, a dot every 300 s, crosses at the\n"
           "                           starts (the paper's Figs. 3, 6, 9)\n"
           "  POLICY-headings.EXT      UAV headings against time (Figs. 4, 7, 10)\n"
           "  POLICY-error.EXT         position error norm with the PCRLB, and velocity error norm\n"
           "                           (Figs. 5, 8, 11, 13, 14)\n"
           "and over N paired runs of every policy (as msts montecarlo runs them):\n"
           "  comparison-rmse.EXT      every policy's position RMSE per step with the PCRLB\n"
           "  run.json                 the scenario as resolved, seed, runs, policies, size, files\n\n"
           "Text and line widths are laid out for a figure about 640 pixels wide (a report column)\n"
           "and scaled to --size, so they stay readable on the page. Progress goes to stderr.\n"
           "Ctrl-C stops within a second and leaves no output folder. The folder appears only\n"
           "when complete. An existing DIR is replaced only when it is empty or an earlier figures\n"
           "folder holding nothing but its files; anything else is refused (exit 2) before the\n"
           "study starts.\n\n"
        + optionsHelp(figuresOptions())
        + "\nExit codes: 0 success, 1 runtime failure, 2 bad usage, invalid scenario or a DIR in the\n"
          "way, 130 interrupted (Ctrl-C; 143 for SIGTERM).\n";
}

int figuresCommand(const std::vector<std::string> &arguments)
{
    const ParsedArguments args = parseArguments(arguments, figuresOptions());
    const auto usage = [](const std::string &message) { return usageError("figures", message); };
    if (const int done = answerStandardOptions(args, "figures", figuresHelp()); done >= 0)
        return done;
    if (const std::string error = scenarioAndOutError("figures", args); !error.empty())
        return usage(error);

    ui::PaperFiguresOptions options;
    std::string error;
    if (args.isSet("runs")) {
        long long runs = 0;
        if (!parseInteger(args.value("runs"), runs) || runs < 1 || runs > 1000000)
            return usage("--runs: must be an integer from 1 to 1000000 (got '" + args.value("runs") + "')");
        options.runs = runs;
    }
    if (!readPoliciesAndThreads(args, options.policies, options.threads, error))
        return usage(error);
    if (args.isSet("format") && !parseFormat(args.value("format"), options.format, error))
        return usage(error);
    if (args.isSet("size") && !parseSize(args.value("size"), options.size, error))
        return usage(error);
    options.logErrors = args.isSet("log-errors");
    options.logRmse = !args.isSet("linear-rmse");

    int exitCode = kExitOk;
    const std::optional<CommandScenario> started = loadCommandScenario("figures", args, figuresOutputKinds(), exitCode);
    if (!started)
        return exitCode;
    const std::string &path = started->path;
    const Scenario &scenario = started->scenario;
    const std::string &out = started->out;

    return renderWithApplication([&]() -> int {
        InterruptGuard interrupts;
        printErr(format("msts figures: %lld runs x %zu %s, %d steps each, on %d threads; Ctrl-C stops\n",
                        static_cast<long long>(options.runs), options.policies.size(),
                        options.policies.size() == 1 ? "policy" : "policies", scenario.time.steps(), options.threads));
        ProgressReporter progress("msts figures");
        options.cancel = InterruptGuard::flag();
        options.progress = [&progress](std::int64_t done, std::int64_t total) { progress.update(done, total); };
        ui::PaperFiguresOutcome outcome;
        try {
            outcome = ui::writePaperFigures(scenario, options, out);
        } catch (const std::exception &e) {
            progress.finish();
            printErr("msts figures: " + path + ": " + e.what() + "\n");
            return kExitFailure;
        }
        progress.finish();
        if (!outcome.ok && (outcome.cancelled || InterruptGuard::interrupted())) {
            printErr("msts figures: interrupted; no output written\n");
            return InterruptGuard::exitCode();
        }
        if (!outcome.ok) {
            printErr("msts figures: " + path + ": " + outcome.error + "\n");
            return kExitFailure;
        }
        std::string text = "msts figures: wrote " + outcome.targetPath + "\n";
        for (const std::string &file : outcome.files)
            text += "  " + file + "\n";
        text += format("scenario '%s', seed %llu, %lld paired runs of %zu %s, %d steps of %g s, %dx%d %s, "
                       "%d threads, wall time %.2f s (study %.2f s)\n",
                       scenario.name.c_str(), static_cast<unsigned long long>(scenario.seed),
                       static_cast<long long>(options.runs), options.policies.size(),
                       options.policies.size() == 1 ? "policy" : "policies", scenario.time.steps(),
                       scenario.time.stepS, options.size.width(), options.size.height(),
                       ui::figureSuffix(options.format), outcome.threads, outcome.wallTimeS, outcome.studyWallTimeS);
        printOut(text);
        if (!outcome.warning.empty())
            printErr("msts figures: warning: " + outcome.warning + "\n");
        if (InterruptGuard::interrupted()) { // too late to stop: the folder is complete
            printErr("msts figures: interrupted after " + outcome.targetPath + " was written (it is complete)\n");
            return InterruptGuard::exitCode();
        }
        return kExitOk;
    });
}

} // namespace msts::cli
