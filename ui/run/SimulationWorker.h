#pragma once
// The thread that runs the simulation for the SimulationController (MODEL.md sec. 6, one
// Simulation::step after another). Plain C++ threading: no Qt object lives in or is touched by the
// worker thread, so the only shared state is below, guarded by one mutex.
//
// Protocol. The GUI thread sends commands (load, setRunning, requestStep, setSpeed, stop); each
// bumps an atomic serial number that the worker reads between two steps, so a command is noticed
// within one step. The worker runs steps in chunks of at most kChunkBudgetMs of work, then appends
// the chunk's records to the pending batch, which the GUI thread takes at its frame rate. A chunk
// computed for a run that has been replaced in the meantime (load) is dropped, so no record from
// before a reset can reach the GUI. The pending batch holds at most kMaxPendingRecords: when the
// GUI does not keep up, the worker waits (back-pressure) instead of growing memory.
#include "sim/Simulation.h"
#include "sim/StepRecord.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace msts::ui {

// What the worker produced since the last take(). The records are recycled: take() hands the
// previous batch's records back to the worker, which copies new steps into them (their vectors
// keep their capacity), so that a run allocates and frees nothing per step in either thread.
struct WorkerBatch {
    std::uint64_t generation = 0;    // of the run the records belong to (the last load())
    std::vector<StepRecord> records; // [0, count): in step order, none skipped; the rest are spare
    std::size_t count = 0;
    bool finished = false;           // the run has reached its last step; no record is left behind
    bool failed = false;             // Simulation::step threw: `error` says why; the run stops
    std::string error;
    bool busy = false;               // work is outstanding: a chunk in flight, steps requested or running
};

class SimulationWorker {
public:
    static constexpr double kChunkBudgetMs = 4.0;
    static constexpr std::size_t kMaxPendingRecords = 8192;
    // At 1x/10x/100x a worker that fell this far behind the wall clock starts afresh from now
    // instead of catching up in a burst.
    static constexpr double kMaxLagMs = 250.0;
    // The worker thread runs this many nice levels below the thread that created it (Linux), so
    // that the GUI thread wins a contended core and stays responsive at any speed.
    static constexpr int kNiceIncrement = 5;

    SimulationWorker();
    ~SimulationWorker(); // stop()
    SimulationWorker(const SimulationWorker &) = delete;
    SimulationWorker &operator=(const SimulationWorker &) = delete;

    // --- Commands, from the GUI thread; none blocks for longer than a lock. ---
    // Replaces the run (nullptr: no run). The worker stops, drops the old Simulation and anything
    // not yet taken, and starts idle (not running, no step requested).
    void load(std::unique_ptr<Simulation> simulation, std::uint64_t generation);
    void setRunning(bool running);
    void requestStep(); // one more step (counted: n calls, n steps)
    // Steps per second = multiplier / dt (1x: real time); 0 = as fast as possible.
    void setSpeed(int multiplier);
    // Ends the thread: returns once the worker has finished its current step (if any) and exited.
    void stop();

    // Moves the pending records into `batch`; its previous records go back to the worker as spares.
    void take(WorkerBatch &batch);

private:
    using Clock = std::chrono::steady_clock;
    struct RunState;  // the worker thread's own: the run, its chunk of records, its pacing
    struct ChunkPlan; // one chunk as decided under the lock
    void threadMain();
    // The parts of threadMain(). With the lock held: takes the loaded run (m_next) and returns the
    // old one, for the caller to free outside the lock.
    std::unique_ptr<Simulation> adoptLoadedRun(RunState &run);
    // With the lock held: re-anchors the pacing if needed and returns when the next paced step is
    // due, or nothing when it is due now.
    std::optional<Clock::time_point> nextStepNotYetDue(RunState &run, Clock::duration interval, Clock::duration maxLag);
    // Without the lock: steps the run into run.chunk as the plan allows; false with `error` when a
    // step throws.
    bool computeChunk(RunState &run, const ChunkPlan &plan, Clock::duration budget, std::string &error);
    // With the lock held: appends the chunk's records to the pending batch and records whether the
    // run failed or finished.
    void publishChunk(RunState &run, bool failed, const std::string &error);
    void command(); // after a change of the commands: bump the serial, wake the worker

    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::atomic<std::uint64_t> m_serial{0}; // read by the worker between steps without the lock

    // Commands (GUI -> worker), guarded by m_mutex.
    bool m_quit = false;
    bool m_loaded = false;                // m_next waits to be adopted
    std::unique_ptr<Simulation> m_next;
    std::uint64_t m_generation = 0;
    bool m_running = false;
    int m_stepsRequested = 0;
    int m_speed = 0;
    bool m_reanchor = true;               // pacing starts afresh (run started, speed changed)

    // Results (worker -> GUI), guarded by m_mutex.
    std::vector<StepRecord> m_pending;    // [0, m_pendingCount) pending, the rest spare
    std::size_t m_pendingCount = 0;
    bool m_inFlight = false;              // the worker is computing a chunk
    bool m_hasRun = false;                // a simulation is loaded
    bool m_finished = false;
    bool m_failed = false;
    std::string m_error;

    std::thread m_thread; // last: starts after everything above is constructed
};

} // namespace msts::ui
