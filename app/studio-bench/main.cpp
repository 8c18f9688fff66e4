// msts-studio-bench: drives the real main window offscreen on the paper scenario at "as fast as
// possible" and measures what a user feels: redraws per second, the longest event-loop stall,
// and the memory of a long run. A benchmark, not a test: it prints numbers and judges nothing
// except, with --check, the targets of the desktop-app issue.
//   QT_QPA_PLATFORM=offscreen msts-studio-bench [--steps 100000] [--check]
#include "MainWindow.h"
#include "ScenarioIo.h"
#include "run/SimulationController.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QFile>
#include <QTimer>

#include <algorithm>
#include <cstdio>

namespace {

double residentMiB()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return 0.0;
    for (const QByteArray &line : status.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').front().toDouble() / 1024.0;
    return 0.0;
}

} // namespace

int main(int argc, char **argv)
{
    QApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("msts-studio-bench"));
    QCommandLineParser parser;
    parser.addHelpOption();
    parser.addOption({QStringLiteral("steps"), QStringLiteral("Steps of the run."), QStringLiteral("N"), QStringLiteral("100000")});
    parser.addOption({QStringLiteral("check"), QStringLiteral("Exit 1 unless the targets hold.")});
    parser.process(app);
    const int steps = parser.value(QStringLiteral("steps")).toInt();

    msts::ui::MainWindow window;
    window.setInteractive(false);
    window.resize(1600, 1000);
    window.show();
    msts::Scenario scenario = window.document()->scenario();
    scenario.time.durationS = steps * scenario.time.stepS;
    window.document()->reset(scenario);

    auto *controller = window.controller();
    int redraws = 0;
    QObject::connect(controller, &msts::ui::SimulationController::progressed, [&] { ++redraws; });

    // A 1 ms ticker measures the event loop's responsiveness: its longest gap is the worst stall.
    QElapsedTimer clock;
    qint64 lastTick = 0;
    qint64 worstStallMs = 0;
    double peakMiB = 0.0;
    double startMiB = residentMiB();
    QTimer ticker;
    ticker.setInterval(1);
    QObject::connect(&ticker, &QTimer::timeout, [&] {
        const qint64 now = clock.elapsed();
        worstStallMs = std::max(worstStallMs, now - lastTick);
        lastTick = now;
    });
    QTimer memory;
    memory.setInterval(250);
    QObject::connect(&memory, &QTimer::timeout, [&] { peakMiB = std::max(peakMiB, residentMiB()); });

    QObject::connect(controller, &msts::ui::SimulationController::stateChanged, &app, [&](auto state) {
        if (state == msts::ui::SimulationController::State::Finished)
            QTimer::singleShot(100, &app, &QApplication::quit);
    });
    controller->setSpeed(0);
    clock.start();
    ticker.start();
    memory.start();
    QTimer::singleShot(0, controller, &msts::ui::SimulationController::run);
    QTimer::singleShot(600000, &app, &QApplication::quit); // a hung run must not hang the benchmark
    app.exec();
    const double seconds = clock.elapsed() / 1000.0;
    peakMiB = std::max(peakMiB, residentMiB());

    const double redrawRate = redraws / seconds;
    std::printf("msts-studio-bench: %d steps in %.2f s (%.0f steps/s), %d redraws (%.1f per second)\n",
                controller->currentStep(), seconds, controller->currentStep() / seconds, redraws, redrawRate);
    std::printf("longest event-loop stall: %lld ms\n", static_cast<long long>(worstStallMs));
    std::printf("resident memory: %.1f MiB at start, %.1f MiB peak\n", startMiB, peakMiB);
    if (parser.isSet(QStringLiteral("check"))) {
        const bool ok = controller->currentStep() == steps && redrawRate >= 30.0 && worstStallMs <= 50;
        std::printf("targets (all steps, >= 30 redraws/s, stalls <= 50 ms): %s\n", ok ? "met" : "NOT met");
        return ok ? 0 : 1;
    }
    return 0;
}
