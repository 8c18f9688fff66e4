// msts-studio: the desktop app. `msts-studio [SCENARIO]` opens a scenario file at start.
#include "MainWindow.h"
#include "TextOnlyArguments.h"
#include "run/SimulationController.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

namespace {

void describeApplication()
{
    QCoreApplication::setApplicationName(QStringLiteral("msts-studio"));
    QCoreApplication::setOrganizationName(QStringLiteral("MSTS"));
    QCoreApplication::setApplicationVersion(QStringLiteral(MSTS_VERSION));
}

// The options, added to `parser`; the --run option is returned.
QCommandLineOption addOptions(QCommandLineParser &parser)
{
    parser.setApplicationDescription(
        QStringLiteral("Multistatic Tracking Studio: plan UAV receiver headings for multistatic radar tracking."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption runOption(QStringLiteral("run"), QStringLiteral("Start the run as soon as the window is up."));
    parser.addOption(runOption);
    parser.addPositionalArgument(QStringLiteral("scenario"), QStringLiteral("A *.msts.json scenario file to open."));
    return runOption;
}

} // namespace

int main(int argc, char **argv)
{
    if (msts::ui::asksOnlyForText(argc, argv)) {
        QCoreApplication core(argc, argv);
        describeApplication();
        QCommandLineParser parser;
        addOptions(parser);
        parser.process(core); // prints the text and exits
        return 0;
    }
    QApplication app(argc, argv);
    describeApplication();
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/msts-studio.svg")));

    QCommandLineParser parser;
    const QCommandLineOption runOption = addOptions(parser);
    parser.process(app);

    msts::ui::MainWindow window;
    window.show();
    if (!parser.positionalArguments().isEmpty())
        window.openFile(parser.positionalArguments().front());
    if (parser.isSet(runOption))
        QTimer::singleShot(0, window.controller(), &msts::ui::SimulationController::run);
    return QApplication::exec();
}
