#include "RunDataExport.h"

#include "output/RunToFolder.h"
#include "sim/Simulation.h"

#include <QtConcurrent/QtConcurrentRun>

#include <algorithm>
#include <exception>

namespace msts::ui {

RunDataExport::RunDataExport(QObject *parent)
    : QObject(parent)
{
    m_progressTimer.setInterval(kProgressIntervalMs);
    connect(&m_progressTimer, &QTimer::timeout, this, [this] { emit progressed(stepsWritten(), m_lastStep); });
    connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, &RunDataExport::onFinished);
}

RunDataExport::~RunDataExport()
{
    m_cancel.store(true);
    m_watcher.waitForFinished();
}

bool RunDataExport::start(const Scenario &scenario, int lastStep, const QString &folder)
{
    if (m_running)
        return false;
    m_running = true;
    m_folder = folder;
    m_lastStep = lastStep >= 0 ? std::min(lastStep, scenario.time.steps()) : scenario.time.steps();
    m_cancel.store(false);
    m_stepsWritten.store(0);
    const int last = m_lastStep;
    m_watcher.setFuture(QtConcurrent::run([this, scenario, last, dir = folder.toStdString()]() -> Outcome {
        try {
            Simulation simulation(scenario);
            // Read before every step: the step just written is the progress.
            auto cancelled = [this, &simulation] {
                m_stepsWritten.store(simulation.currentStep(), std::memory_order_relaxed);
                return m_cancel.load(std::memory_order_relaxed);
            };
            const RunOutcome outcome = runToFolder(simulation, dir, nullptr, last, cancelled);
            m_stepsWritten.store(simulation.currentStep(), std::memory_order_relaxed);
            return {outcome.ok, QString::fromStdString(outcome.error)};
        } catch (const std::exception &e) {
            return {false, QString::fromUtf8(e.what())};
        }
    }));
    m_progressTimer.start();
    return true;
}

void RunDataExport::cancel() { m_cancel.store(true); }

void RunDataExport::onFinished()
{
    m_progressTimer.stop();
    m_running = false;
    const Outcome outcome = m_watcher.result();
    emit progressed(stepsWritten(), m_lastStep);
    emit finished(outcome.ok, m_folder, outcome.error);
}

} // namespace msts::ui
