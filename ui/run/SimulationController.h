#pragma once
// Runs the scenario being edited, for the main window: the simulation on a worker thread
// (SimulationWorker), its records batched and drained into a RunHistory by a GUI-thread timer at
// the frame interval, so that the views redraw at most at the display rate and the GUI event
// queue is never flooded, however fast the simulation runs.
//
// Every command (run, pause, step, reset, setScenario, destruction) takes effect within one
// simulation step (the worker checks between steps; a step of the paper scenario takes ~10 us,
// the slowest policy settings a few ms), well inside 100 ms. A reset builds the new Simulation in
// the GUI thread (cheap), appends its step 0 to the history at once (the map shows the initial
// state) and hands it to the worker; records of the old run still in flight are discarded.
#include "RunHistory.h"
#include "model/Scenario.h"
#include "run/SimulationWorker.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace msts::ui {

class SimulationController : public QObject {
    Q_OBJECT

public:
    // Idle: nothing run since the last reset. Paused: stopped mid-run (also after a single step).
    // Finished: the last step was reached, or the run failed (runFailed was emitted).
    enum class State { Idle, Running, Paused, Finished };
    Q_ENUM(State)

    static constexpr int kDefaultFrameIntervalMs = 25; // 40 Hz: >= 30 redraws/s with margin
    // GUI time a frame may spend appending records to the history; the rest waits for the next
    // frame (and the worker, its pending batch full, waits too): the GUI stays responsive however
    // fast the simulation runs.
    static constexpr double kDrainBudgetMs = 8.0;
    // Speed multipliers the UI offers; 0 = as fast as possible.
    static constexpr int kSpeeds[] = {1, 10, 100, 0};

    // For measurements (the GUI benchmark) and the status bar's diagnostics.
    struct FrameStats {
        qint64 frames = 0;          // progressed() emissions since construction
        qint64 recordsDrained = 0;  // records appended to the history since construction
        int lastBatch = 0;          // records appended at the last frame
        int maxBatch = 0;           // the most records appended at one frame
        double lastDrainMs = 0.0;   // GUI time spent appending at the last frame
        double maxDrainMs = 0.0;
    };

    explicit SimulationController(QObject *parent = nullptr);
    ~SimulationController() override; // stops and joins the worker (within one step)

    // Replaces the scenario and resets the run (called on every document change).
    void setScenario(const Scenario &scenario);
    const Scenario &scenario() const { return m_scenario; }

    State state() const { return m_state; }
    int currentStep() const; // the last step in history() (0 after a reset)
    int stepCount() const { return m_scenario.time.steps(); }
    double simTimeS() const; // the time of currentStep()
    // Why the scenario cannot run (the Simulation could not be built) or why the run failed; empty
    // otherwise. run() and step() emit runFailed with it instead of starting.
    const QString &errorString() const { return m_error; }

    // GUI-thread data, appended from the worker's batches at each frame.
    const RunHistory &history() const { return m_history; }
    // The step a replay shows (RunHistory::setReplayPoint); any new step returns to the latest.
    void setReplayPoint(std::optional<int> point) { m_history.setReplayPoint(point); }

    // Steps per second over the last second of running (kept when paused or finished, 0 after a
    // reset) and the policy's mean compute time per step over the last kComputeWindow steps.
    double stepsPerSecond() const { return m_stepsPerSecond; }
    double meanComputeUs() const;
    static constexpr int kComputeWindow = 256;
    // Receiver-steps of this run so far whose step had no feasible heading (MODEL.md 11.2), and
    // the last step with one (0: none).
    std::int64_t constraintFallbacks() const { return m_constraintFallbacks; }
    int lastFallbackStep() const { return m_lastFallbackStep; }

    // Multiplier of real time: at 1x one step of dt seconds takes dt seconds of wall time; 0 = as
    // fast as possible. Negative values count as 0.
    void setSpeed(int multiplier);
    int speed() const { return m_speed; }

    // How often progressed() may fire (clamped to 1..1000 ms).
    void setFrameIntervalMs(int ms);
    int frameIntervalMs() const { return m_frameTimer.interval(); }

    const FrameStats &frameStats() const { return m_stats; }

public slots:
    void run();   // Idle/Paused -> Running
    void pause(); // Running -> Paused
    void step();  // Idle/Paused: exactly one more step (-> Paused, or Finished at the end); Running: pause
    void reset(); // any state -> Idle, history = step 0 of the current scenario

signals:
    void stateChanged(msts::ui::SimulationController::State state);
    void progressed(); // new data in history(); emitted at most once per frame interval
    void runFailed(const QString &message);

private:
    void drain(); // the frame timer: batch -> history, state, progressed()
    void setState(State state);
    void startFrames();
    void measureRate();

    Scenario m_scenario;
    RunHistory m_history;
    SimulationWorker m_worker;
    WorkerBatch m_batch;       // the last batch taken, reused between frames
    std::size_t m_batchNext = 0; // its first record not yet appended (the rest of a budget-limited frame)
    QTimer m_frameTimer;
    std::uint64_t m_generation = 0;
    State m_state = State::Idle;
    int m_speed = 0;
    QString m_error;
    bool m_canRun = false;    // the Simulation of the current scenario could be built
    bool m_failureReported = false;
    bool m_dirty = false;     // history changed since the last progressed()
    FrameStats m_stats;

    // Rate measurement: (ms since m_clock started, last step) at recent frames while running.
    QElapsedTimer m_clock;
    std::deque<std::pair<qint64, int>> m_rateSamples;
    double m_stepsPerSecond = 0.0;
    std::vector<double> m_computeUs; // ring buffer of the last kComputeWindow steps
    std::int64_t m_constraintFallbacks = 0;
    int m_lastFallbackStep = 0;
    std::size_t m_computeNext = 0;
};

} // namespace msts::ui
