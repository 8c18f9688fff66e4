// msts: the command line of Multistatic Tracking Studio. Dispatches to one command per file.
#include "CommandLine.h"
#include "Commands.h"

#include <QCoreApplication>

#include <functional>
#include <optional>

namespace {

using namespace msts::cli;

struct Command {
    const char *name;
    const char *summary;
    std::function<int(const std::vector<std::string> &)> run;
    std::function<std::string()> help;
    // The command creates its own application object (a QApplication for rendering); the others
    // run under a QCoreApplication, so they need no display.
    bool ownsApplication = false;
};

const std::vector<Command> &commands()
{
    static const std::vector<Command> table{
        {"run", "Run one simulation of a scenario and write its output folder.", runCommand, runHelp},
        {"validate", "Check scenario files and report every error.", validateCommand, validateHelp},
        {"bench", "Time every policy and solver, the filter update and a whole run.", benchCommand, benchHelp},
        {"montecarlo", "Run paired Monte Carlo studies of policies (threads, shards) and their statistics.",
         monteCarloCommand, monteCarloHelp},
        {"merge", "Combine the shard folders of a Monte Carlo study into its summary.", mergeCommand, mergeHelp},
        {"figures", "Render the paper's figures (trajectories, headings, errors, RMSE of every policy).",
         figuresCommand, figuresHelp, true},
    };
    return table;
}

std::string topHelp()
{
    std::string text = "Usage: msts COMMAND [OPTIONS]\n"
                       "Multistatic Tracking Studio: multistatic-radar tracking with heading-controlled UAV receivers.\n\n"
                       "Commands:\n";
    for (const Command &c : commands())
        text += format("  %-11s %s\n", c.name, c.summary);
    text += "  help        Show this help, or a command's (msts help COMMAND).\n\n"
            "Options:\n"
            "  --help     Show this help and exit.\n"
            "  --version  Show the version and exit.\n\n"
            "Exit codes: 0 success, 1 runtime failure, 2 bad usage or invalid scenario,\n"
            "130 interrupted (Ctrl-C).\n"
            "Run 'msts COMMAND --help' for a command's options.\n";
    return text;
}

const Command *findCommand(const std::string &name)
{
    for (const Command &c : commands())
        if (name == c.name)
            return &c;
    return nullptr;
}

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication::setApplicationName(QStringLiteral("msts"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MSTS_VERSION));

    // Decoded as QCoreApplication::arguments() does, before any application object exists: the
    // command decides which one it needs.
    std::vector<std::string> arguments;
    for (int a = 1; a < argc; ++a)
        arguments.push_back(QString::fromLocal8Bit(argv[a]).toStdString());
    const Command *command = arguments.empty() ? nullptr : findCommand(arguments.front());
    std::optional<QCoreApplication> app;
    if (!command || !command->ownsApplication)
        app.emplace(argc, argv);

    if (arguments.empty()) {
        printErr(topHelp());
        return kExitUsage;
    }
    const std::string &first = arguments.front();
    const std::vector<std::string> rest(arguments.begin() + 1, arguments.end());
    if (first == "--help" || first == "-h" || first == "help") {
        if (first == "help" && !rest.empty()) {
            const Command *c = findCommand(rest.front());
            if (!c) {
                printErr("msts help: unknown command '" + rest.front() + "' (see msts --help)\n");
                return kExitUsage;
            }
            printOut(c->help());
            return kExitOk;
        }
        printOut(topHelp());
        return kExitOk;
    }
    if (first == "--version" || first == "version") {
        printOut(versionText() + "\n");
        return kExitOk;
    }
    if (!command) {
        if (first.rfind("-", 0) == 0)
            printErr("msts: unknown option '" + first + "' (see msts --help)\n");
        else
            printErr("msts: unknown command '" + first + "' (see msts --help)\n");
        return kExitUsage;
    }
    return command->run(rest);
}
