#include "SimulationController.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <numeric>

namespace msts::ui {
namespace {

constexpr qint64 kRateWindowMs = 1000;

} // namespace

SimulationController::SimulationController(QObject *parent)
    : QObject(parent)
{
    m_frameTimer.setInterval(kDefaultFrameIntervalMs);
    m_frameTimer.setTimerType(Qt::PreciseTimer); // a steady frame rate, not a coarse one
    connect(&m_frameTimer, &QTimer::timeout, this, &SimulationController::drain);
    m_clock.start();
    m_worker.setSpeed(m_speed);
    reset();
}

SimulationController::~SimulationController()
{
    m_frameTimer.stop();
    m_worker.stop();
}

void SimulationController::setScenario(const Scenario &scenario)
{
    m_scenario = scenario;
    reset();
}

int SimulationController::currentStep() const
{
    return m_history.isEmpty() ? 0 : m_history.lastStep();
}

double SimulationController::simTimeS() const
{
    return m_history.isEmpty() ? 0.0 : m_history.lastTimeS();
}

double SimulationController::meanComputeUs() const
{
    if (m_computeUs.empty())
        return 0.0;
    return std::accumulate(m_computeUs.begin(), m_computeUs.end(), 0.0) / static_cast<double>(m_computeUs.size());
}

void SimulationController::setSpeed(int multiplier)
{
    m_speed = std::max(0, multiplier);
    m_worker.setSpeed(m_speed);
    m_rateSamples.clear();
}

void SimulationController::setFrameIntervalMs(int ms)
{
    m_frameTimer.setInterval(std::clamp(ms, 1, 1000));
}

void SimulationController::run()
{
    if (!m_canRun || m_state == State::Finished) {
        if (!m_error.isEmpty())
            emit runFailed(m_error);
        return;
    }
    if (m_state == State::Running)
        return;
    m_history.setReplayPoint(std::nullopt); // a run that goes on shows its latest step
    m_rateSamples.clear();
    m_worker.setRunning(true);
    setState(State::Running);
    startFrames();
}

void SimulationController::pause()
{
    if (m_state != State::Running)
        return;
    m_worker.setRunning(false);
    setState(State::Paused);
    // The frame timer runs on until the worker's last chunk has been drained.
}

void SimulationController::step()
{
    if (!m_canRun || m_state == State::Finished) {
        if (!m_error.isEmpty())
            emit runFailed(m_error);
        return;
    }
    m_history.setReplayPoint(std::nullopt);
    if (m_state == State::Running) {
        pause();
        return;
    }
    m_worker.requestStep();
    setState(State::Paused);
    startFrames();
}

void SimulationController::reset()
{
    ++m_generation;
    m_history.reset(m_scenario);
    m_error.clear();
    m_failureReported = false;
    m_canRun = false;
    std::unique_ptr<Simulation> simulation;
    try {
        simulation = std::make_unique<Simulation>(m_scenario);
        m_history.append(simulation->initialRecord());
        m_canRun = true;
    } catch (const std::exception &e) {
        m_error = QString::fromStdString(e.what());
    }
    m_worker.load(std::move(simulation), m_generation);
    m_batch.count = 0; // what was left of the old run's last batch
    m_batchNext = 0;
    m_rateSamples.clear();
    m_stepsPerSecond = 0.0;
    m_computeUs.clear();
    m_computeNext = 0;
    m_constraintFallbacks = 0;
    m_lastFallbackStep = 0;
    m_dirty = true; // the views show step 0 at the next frame
    setState(State::Idle);
    startFrames();
}

void SimulationController::setState(State state)
{
    if (m_state == state)
        return;
    m_state = state;
    emit stateChanged(state);
}

void SimulationController::startFrames()
{
    if (!m_frameTimer.isActive())
        m_frameTimer.start(); // never restarted while active: frames stay >= one interval apart
}

void SimulationController::drain()
{
    QElapsedTimer drainClock;
    drainClock.start();
    if (m_batchNext >= m_batch.count) {
        m_worker.take(m_batch);
        m_batchNext = 0;
        if (m_batch.generation != m_generation)
            m_batch.count = 0; // a batch of a run replaced since: never shown
    }
    const std::size_t first = m_batchNext;
    const qint64 budgetNs = static_cast<qint64>(kDrainBudgetMs * 1e6);
    while (m_batchNext < m_batch.count) {
        const StepRecord &record = m_batch.records[m_batchNext++];
        // A batch of a replaced run was dropped above; the history refuses any other record whose
        // shape is not the current scenario's, and then it is not counted either.
        if (m_history.append(record) && record.step > 0) {
            if (record.constraintFallbacks > 0) {
                m_constraintFallbacks += record.constraintFallbacks;
                m_lastFallbackStep = record.step;
            }
            if (m_computeUs.size() < static_cast<std::size_t>(kComputeWindow)) {
                m_computeUs.push_back(record.computeUs);
            } else {
                m_computeUs[m_computeNext] = record.computeUs;
                m_computeNext = (m_computeNext + 1) % m_computeUs.size();
            }
        }
        if (m_batchNext % 128 == 0 && drainClock.nsecsElapsed() > budgetNs)
            break;
    }
    const int appended = static_cast<int>(m_batchNext - first);
    const bool drained = m_batchNext >= m_batch.count;
    const double drainMs = drainClock.nsecsElapsed() / 1e6;

    if (appended > 0) {
        m_dirty = true;
        m_stats.recordsDrained += appended;
        m_stats.lastBatch = appended;
        m_stats.maxBatch = std::max(m_stats.maxBatch, appended);
        m_stats.lastDrainMs = drainMs;
        m_stats.maxDrainMs = std::max(m_stats.maxDrainMs, drainMs);
    }
    if (m_state == State::Running)
        measureRate();

    // The flags describe the worker at the time of the take: valid once its records are all in.
    if (drained && m_batch.generation == m_generation) {
        if (m_batch.failed && !m_failureReported) {
            m_failureReported = true;
            m_canRun = false;
            m_error = QString::fromStdString(m_batch.error);
            setState(State::Finished);
            emit runFailed(m_error);
        } else if (m_batch.finished && m_state != State::Idle) {
            setState(State::Finished);
        }
    }

    if (m_dirty) {
        m_dirty = false;
        ++m_stats.frames;
        emit progressed();
    }
    if (drained && !m_batch.busy && m_state != State::Running)
        m_frameTimer.stop(); // nothing outstanding: no idle wake-ups
}

void SimulationController::measureRate()
{
    const qint64 now = m_clock.elapsed();
    m_rateSamples.emplace_back(now, currentStep());
    while (m_rateSamples.size() > 2 && now - m_rateSamples[1].first >= kRateWindowMs)
        m_rateSamples.pop_front();
    const auto &[t0, s0] = m_rateSamples.front();
    if (now - t0 >= 100)
        m_stepsPerSecond = (currentStep() - s0) * 1000.0 / static_cast<double>(now - t0);
}

} // namespace msts::ui
