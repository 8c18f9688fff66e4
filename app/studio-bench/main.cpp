// msts-studio-bench: drives the real main window offscreen on the paper scenario at "as fast as
// possible" and measures what a user feels: redraws per second, event-loop stalls, where the GUI
// thread's time goes per frame, and the memory of a long run. A benchmark, not a test: it prints
// numbers and judges nothing except, with --check, the targets of the desktop-app issue.
//   QT_QPA_PLATFORM=offscreen msts-studio-bench [--steps 100000] [--repeat 5] [--heat-map] [--check]
//
// Redraws are repaints of the map's viewport while the run is live, counted from the end of a
// warm-up (the first frames fill the caches and the layout settles) to the end of the run. Stalls
// are the gaps of a 1 ms ticker in the same window: the longest one and the 99th percentile.
// Memory is the resident set at the start of the first run, at the end of the last and at its
// peak: with --repeat > 1 it shows that a long run's memory does not grow run after run.
#include "MainWindow.h"
#include "TextOnlyArguments.h"
#include "map/InformationOverlay.h"
#include "map/MapView.h"
#include "run/SimulationController.h"
#include "scenario/ScenarioIo.h"
#include "window/InformationActions.h"

#include <QAction>
#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEvent>
#include <QFile>
#include <QPixmap>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <functional>
#include <vector>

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

// GUI-thread time of one kind of event: count, total and longest, in ms.
// The CPU time is the GUI thread's own, which other processes on a busy machine do not inflate.
struct EventCost {
    int count = 0;
    double totalMs = 0.0;
    double maxMs = 0.0;
    double cpuMs = 0.0;
    void add(double ms, double cpu)
    {
        ++count;
        totalMs += ms;
        cpuMs += cpu;
        maxMs = std::max(maxMs, ms);
    }
    double meanMs() const { return count > 0 ? totalMs / count : 0.0; }
    double meanCpuMs() const { return count > 0 ? cpuMs / count : 0.0; }
};

double threadCpuMs()
{
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// Times the delivery of every event to the GUI thread, by kind: the frame timer (draining the
// worker's records and refreshing the map and charts), the repaint of the window (UpdateRequest)
// and, within it, the paint of the map's viewport and of every other widget (the charts).
class BenchApplication final : public QApplication {
public:
    using QApplication::QApplication;

    bool notify(QObject *receiver, QEvent *event) override
    {
        if (!measuring)
            return QApplication::notify(receiver, event);
        QElapsedTimer timer;
        timer.start();
        const double cpuStart = threadCpuMs();
        const bool result = QApplication::notify(receiver, event);
        const double ms = timer.nsecsElapsed() / 1e6;
        const double cpu = threadCpuMs() - cpuStart;
        switch (event->type()) {
        case QEvent::Timer:
            if (!ignoredTimers.contains(receiver))
                frameTimer.add(ms, cpu);
            break;
        case QEvent::UpdateRequest:
            repaint.add(ms, cpu);
            break;
        case QEvent::Paint:
            (receiver == mapViewport ? mapPaint : otherPaint).add(ms, cpu);
            break;
        default:
            break;
        }
        return result;
    }

    bool measuring = false;
    QObject *mapViewport = nullptr;
    QList<QObject *> ignoredTimers; // the benchmark's own
    EventCost frameTimer, repaint, mapPaint, otherPaint;
};

// Counts the map's repaints.
class PaintCounter final : public QObject {
public:
    using QObject::QObject;
    bool eventFilter(QObject *watched, QEvent *event) override
    {
        if (event->type() == QEvent::Paint && counting)
            ++paints;
        return QObject::eventFilter(watched, event);
    }
    bool counting = false;
    int paints = 0;
};

double percentile(std::vector<qint64> values, double p)
{
    if (values.empty())
        return 0.0;
    const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(p * static_cast<double>(values.size())));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return static_cast<double>(values[k]);
}

// The benchmark's options, added to `parser`.
void addBenchOptions(QCommandLineParser &parser)
{
    parser.setApplicationDescription(QStringLiteral("Redraw rate, event-loop stalls and memory of msts-studio on a long run."));
    parser.addHelpOption();
    parser.addOption({QStringLiteral("steps"), QStringLiteral("Steps of the run (default 100000)."), QStringLiteral("N"),
                      QStringLiteral("100000")});
    parser.addOption({QStringLiteral("repeat"), QStringLiteral("Runs, one after another (default 5)."),
                      QStringLiteral("N"), QStringLiteral("5")});
    parser.addOption({QStringLiteral("warmup-ms"),
                      QStringLiteral("Time at the start of each run left out of the rates (default 200)."),
                      QStringLiteral("MS"), QStringLiteral("200")});
    parser.addOption({QStringLiteral("screenshot"), QStringLiteral("Saves the window at the end of the last run."),
                      QStringLiteral("PNG")});
    parser.addOption(
        {QStringLiteral("heat-map"),
         QStringLiteral("With View > Information Heat Map on (it computes on a worker, at most 4 a second).")});
    parser.addOption({QStringLiteral("check"), QStringLiteral("Exit 1 unless the targets hold.")});
}

// Shows the window, non-interactive, on the paper scenario lengthened to `steps`, at "as fast as
// possible"; returns its controller.
msts::ui::SimulationController *prepareWindow(msts::ui::MainWindow &window, int steps)
{
    window.setInteractive(false);
    window.resize(1600, 1000);
    window.show();
    msts::Scenario scenario = window.document()->scenario();
    scenario.time.durationS = steps * scenario.time.stepS;
    window.document()->reset(scenario);
    auto *controller = window.controller();
    controller->setSpeed(0);
    return controller;
}

// What the timers and the controller's signals record over the runs, read by the report.
struct BenchState {
    QElapsedTimer clock;
    qint64 lastTick = 0;
    double lastTickCpuMs = 0.0;
    std::vector<qint64> gapsMs;
    qint64 worstStallMs = 0;
    double worstStallCpuMs = 0.0; // how much of it the GUI thread was working (the rest: waiting for a core)
    double peakMiB = 0.0;
    int run = 0;
    int framesMeasured = 0;
    int stepsDone = 0;
    qint64 runStartMs = 0;
    qint64 measuredMs = 0;
    double startMiB = 0.0;
};

// A 1 ms ticker measures the event loop's responsiveness: its gaps are the stalls.
void measureStalls(QTimer &ticker, BenchState &bench, const PaintCounter &paints)
{
    ticker.setInterval(1);
    ticker.setTimerType(Qt::PreciseTimer);
    QObject::connect(&ticker, &QTimer::timeout, [&bench, &paints] {
        const qint64 now = bench.clock.elapsed();
        const double cpu = threadCpuMs();
        if (paints.counting) {
            bench.gapsMs.push_back(now - bench.lastTick);
            if (now - bench.lastTick > bench.worstStallMs) {
                bench.worstStallMs = now - bench.lastTick;
                bench.worstStallCpuMs = cpu - bench.lastTickCpuMs;
            }
        }
        bench.lastTick = now;
        bench.lastTickCpuMs = cpu;
    });
}

// The peak resident set, sampled every 100 ms.
void samplePeakMemory(QTimer &memory, BenchState &bench)
{
    memory.setInterval(100);
    QObject::connect(&memory, &QTimer::timeout, [&bench] { bench.peakMiB = std::max(bench.peakMiB, residentMiB()); });
}

// Measuring starts when the warm-up ends and stops when a run finishes; then, after its last frame
// has painted, the next run starts (`startRun`) or, after `repeat` runs, the application quits.
void connectRunCycle(BenchApplication &app, msts::ui::SimulationController *controller, PaintCounter &paints,
                     QTimer &warmup, BenchState &bench, int repeat, const std::function<void()> &startRun)
{
    QObject::connect(&warmup, &QTimer::timeout, [&app, &paints, &bench] {
        paints.counting = true;
        app.measuring = true;
        bench.runStartMs = bench.clock.elapsed();
        bench.lastTick = bench.runStartMs;
        bench.lastTickCpuMs = threadCpuMs();
    });
    QObject::connect(controller, &msts::ui::SimulationController::progressed, [&paints, &bench] {
        if (paints.counting)
            ++bench.framesMeasured;
    });
    const auto onStateChanged = [&app, controller, &paints, &warmup, &bench, repeat, startRun](auto state) {
        if (state != msts::ui::SimulationController::State::Finished)
            return;
        if (paints.counting)
            bench.measuredMs += bench.clock.elapsed() - bench.runStartMs;
        paints.counting = false;
        app.measuring = false;
        warmup.stop();
        bench.stepsDone = controller->currentStep();
        // Let the last frame paint, then go on.
        QTimer::singleShot(100, &app, [&bench, repeat, startRun] {
            if (++bench.run < repeat)
                startRun();
            else
                QApplication::quit();
        });
    };
    QObject::connect(controller, &msts::ui::SimulationController::stateChanged, &app, onStateChanged);
}

// The numbers, as printed; the targets are judged by the caller.
void printReport(const BenchState &bench, const BenchApplication &app, int steps, qint64 warmupMs, int paints,
                 double seconds, double redrawRate, double endMiB)
{
    const double p99StallMs = percentile(bench.gapsMs, 0.99);
    std::printf("msts-studio-bench: %d run(s) of %d steps, %s\n", bench.run, steps,
                bench.stepsDone == steps ? "all steps done" : "INCOMPLETE");
    std::printf("measured %.2f s (each run after a %lld ms warm-up): %d map redraws (%.1f per second), %d frames\n",
                seconds, static_cast<long long>(warmupMs), paints, redrawRate, bench.framesMeasured);
    std::printf("event-loop stalls: longest %lld ms (the GUI thread computing %.0f ms of it), 99th percentile %.0f ms\n",
                static_cast<long long>(bench.worstStallMs), bench.worstStallCpuMs, p99StallMs);
    auto cost = [](const char *name, const EventCost &c) {
        std::printf("  %-34s %5d x %6.2f ms mean (CPU %5.2f ms), %6.2f ms max\n", name, c.count, c.meanMs(),
                    c.meanCpuMs(), c.maxMs);
    };
    std::printf("GUI thread per event:\n");
    cost("frame timer (drain, map, charts)", app.frameTimer);
    cost("window repaint (all widgets)", app.repaint);
    cost("  map viewport paint", app.mapPaint);
    cost("  other widget paints", app.otherPaint);
    std::printf("resident memory: %.1f MiB at the start, %.1f MiB at the end, %.1f MiB peak\n", bench.startMiB, endMiB,
                bench.peakMiB);
}

// --check: the targets of the desktop-app issue (every step done, >= 30 redraws/s, no stall over
// 50 ms), judged and printed.
bool targetsMet(const BenchState &bench, int steps, double redrawRate)
{
    const bool ok = bench.stepsDone == steps && redrawRate >= 30.0 && bench.worstStallMs <= 50;
    std::printf("targets (all steps, >= 30 redraws/s, stalls <= 50 ms): %s\n", ok ? "met" : "NOT met");
    return ok;
}

} // namespace

int main(int argc, char **argv)
{
    if (msts::ui::asksOnlyForText(argc, argv)) {
        QCoreApplication core(argc, argv);
        QCoreApplication::setApplicationName(QStringLiteral("msts-studio-bench"));
        QCommandLineParser parser;
        addBenchOptions(parser);
        parser.process(core); // prints the text and exits
        return 0;
    }
    BenchApplication app(argc, argv);
    QApplication::setApplicationName(QStringLiteral("msts-studio-bench"));
    QCommandLineParser parser;
    addBenchOptions(parser);
    parser.process(app);
    const int steps = parser.value(QStringLiteral("steps")).toInt();
    const int repeat = std::max(1, parser.value(QStringLiteral("repeat")).toInt());
    const qint64 warmupMs = std::max(0, parser.value(QStringLiteral("warmup-ms")).toInt());
    if (steps < 1) {
        std::fprintf(stderr, "msts-studio-bench: --steps must be at least 1\n");
        return 2;
    }

    msts::ui::MainWindow window;
    auto *controller = prepareWindow(window, steps);
    const bool heatMap = parser.isSet(QStringLiteral("heat-map"));
    window.informationActions()->heatMapAction()->setChecked(heatMap);

    PaintCounter paints;
    window.mapView()->viewport()->installEventFilter(&paints);
    app.mapViewport = window.mapView()->viewport();

    BenchState bench;
    bench.clock.start();
    QTimer ticker;
    measureStalls(ticker, bench, paints);
    QTimer memory;
    samplePeakMemory(memory, bench);
    app.ignoredTimers = {&ticker, &memory};

    // Each run: start, let the warm-up pass, measure until Finished, then the next run (a reset).
    QTimer warmup;
    warmup.setSingleShot(true);
    app.ignoredTimers.push_back(&warmup);
    const std::function<void()> startRun = [&] {
        controller->reset();
        if (bench.run == 0)
            bench.startMiB = residentMiB();
        controller->run();
        warmup.start(static_cast<int>(warmupMs));
    };
    connectRunCycle(app, controller, paints, warmup, bench, repeat, startRun);
    ticker.start();
    memory.start();
    QTimer::singleShot(200, &app, startRun); // after the initial fit and layout
    QTimer::singleShot(600000, &app, &QApplication::quit); // a hung run must not hang the benchmark
    app.exec();
    const double endMiB = residentMiB();
    bench.peakMiB = std::max({bench.peakMiB, endMiB, bench.startMiB});
    if (parser.isSet(QStringLiteral("screenshot")))
        window.grab().save(parser.value(QStringLiteral("screenshot")));

    const double seconds = bench.measuredMs / 1000.0;
    const double redrawRate = seconds > 0.0 ? paints.paints / seconds : 0.0;
    printReport(bench, app, steps, warmupMs, paints.paints, seconds, redrawRate, endMiB);
    if (heatMap)
        std::printf("information heat map on: %d maps computed (%.1f per second of the whole benchmark)\n",
                    window.informationActions()->overlay()->heatMapsComputed(),
                    window.informationActions()->overlay()->heatMapsComputed() / (bench.clock.elapsed() / 1000.0));
    if (parser.isSet(QStringLiteral("check")))
        return targetsMet(bench, steps, redrawRate) ? 0 : 1;
    return 0;
}
