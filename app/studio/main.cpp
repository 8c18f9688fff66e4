// msts-studio: the desktop app. `msts-studio [SCENARIO]` opens a scenario file at start.
#include "MainWindow.h"
#include "run/SimulationController.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QTimer>

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("msts-studio"));
    QApplication::setOrganizationName(QStringLiteral("MSTS"));
    QApplication::setApplicationVersion(QStringLiteral(MSTS_VERSION));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/msts-studio.svg")));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Multistatic Tracking Studio: plan UAV receiver headings for multistatic radar tracking."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption runOption(QStringLiteral("run"), QStringLiteral("Start the run as soon as the window is up."));
    parser.addOption(runOption);
    parser.addPositionalArgument(QStringLiteral("scenario"), QStringLiteral("A *.msts.json scenario file to open."));
    parser.process(app);

    msts::ui::MainWindow window;
    window.show();
    if (!parser.positionalArguments().isEmpty())
        window.openFile(parser.positionalArguments().front());
    if (parser.isSet(runOption))
        QTimer::singleShot(0, window.controller(), &msts::ui::SimulationController::run);
    return QApplication::exec();
}
