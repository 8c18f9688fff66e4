#include "SimulationWorker.h"

#include <algorithm>
#include <exception>
#include <optional>
#include <utility>

#if defined(__linux__)
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace msts::ui {
namespace {

// The worker yields to the GUI thread when they compete for a core (at "as fast as possible" it
// never sleeps): a few nice levels below it. Best effort, and only this thread.
void lowerThisThreadsPriority()
{
#if defined(__linux__)
    const auto tid = static_cast<id_t>(::syscall(SYS_gettid));
    const int current = ::getpriority(PRIO_PROCESS, tid);
    ::setpriority(PRIO_PROCESS, tid, std::min(current + SimulationWorker::kNiceIncrement, 19)); // best effort
#endif
}

} // namespace

SimulationWorker::SimulationWorker()
    : m_thread([this] { threadMain(); })
{
}

SimulationWorker::~SimulationWorker()
{
    stop();
}

void SimulationWorker::command()
{
    m_serial.fetch_add(1, std::memory_order_release);
}

void SimulationWorker::load(std::unique_ptr<Simulation> simulation, std::uint64_t generation)
{
    std::unique_ptr<Simulation> notAdopted; // an earlier load the worker has not picked up yet
    {
        std::lock_guard lock(m_mutex);
        notAdopted = std::move(m_next);
        m_next = std::move(simulation);
        m_loaded = true;
        m_generation = generation;
        m_hasRun = m_next != nullptr;
        m_running = false;
        m_stepsRequested = 0;
        m_reanchor = true;
        m_pendingCount = 0; // stale: kept as spares
        m_finished = false;
        m_failed = false;
        m_error.clear();
        command();
    }
    m_wake.notify_one();
    // `notAdopted` is freed here, outside the lock.
}

void SimulationWorker::setRunning(bool running)
{
    {
        std::lock_guard lock(m_mutex);
        if (m_running == running)
            return;
        m_running = running;
        m_reanchor = true;
        command();
    }
    m_wake.notify_one();
}

void SimulationWorker::requestStep()
{
    {
        std::lock_guard lock(m_mutex);
        if (!m_hasRun || m_finished || m_failed)
            return;
        ++m_stepsRequested;
        command();
    }
    m_wake.notify_one();
}

void SimulationWorker::setSpeed(int multiplier)
{
    {
        std::lock_guard lock(m_mutex);
        const int speed = multiplier > 0 ? multiplier : 0;
        if (m_speed == speed)
            return;
        m_speed = speed;
        m_reanchor = true;
        command();
    }
    m_wake.notify_one();
}

void SimulationWorker::stop()
{
    {
        std::lock_guard lock(m_mutex);
        m_quit = true;
        command();
    }
    m_wake.notify_one();
    if (m_thread.joinable())
        m_thread.join();
}

void SimulationWorker::take(WorkerBatch &batch)
{
    bool wasFull = false;
    {
        std::lock_guard lock(m_mutex);
        wasFull = m_pendingCount >= kMaxPendingRecords;
        batch.generation = m_generation;
        batch.records.swap(m_pending); // the batch's old records become the worker's spares
        batch.count = m_pendingCount;
        m_pendingCount = 0;
        batch.finished = m_finished;
        batch.failed = m_failed;
        batch.error = m_error;
        batch.busy = m_inFlight || m_stepsRequested > 0 || (m_running && m_hasRun && !m_finished && !m_failed);
    }
    if (wasFull)
        m_wake.notify_one();
}

// Worker-local: the run being computed and its pacing; only the worker thread touches it.
struct SimulationWorker::RunState {
    std::unique_ptr<Simulation> simulation;
    std::uint64_t generation = 0;
    std::vector<StepRecord> chunk; // [0, chunkCount) this chunk's records, the rest spare
    std::size_t chunkCount = 0;
    Clock::time_point anchor{}; // when step `anchorStep` was due
    int anchorStep = 0;
};

// What the worker decided under the lock for one chunk, which it then computes without the lock.
struct SimulationWorker::ChunkPlan {
    bool stepping = false;                              // a requested step: one step, never paced
    bool paced = false;                                 // 1x/10x/100x, not a requested step
    Clock::duration interval = Clock::duration::zero(); // between two paced steps
    std::size_t room = 0;                               // records the pending batch can still take
    std::uint64_t serial = 0;                           // of the commands when the chunk was planned
};

void SimulationWorker::threadMain()
{
    lowerThisThreadsPriority();
    const auto budget = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(kChunkBudgetMs));
    const auto maxLag = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double, std::milli>(kMaxLagMs));

    RunState run;

    std::unique_lock lock(m_mutex);
    while (!m_quit) {
        if (m_loaded) { // a new run (reset): adopt it, free the old one outside the lock
            std::unique_ptr<Simulation> old = adoptLoadedRun(run);
            lock.unlock();
            old.reset();
            lock.lock();
            continue;
        }
        const bool canStep = run.simulation && !m_failed && !run.simulation->finished();
        if (!canStep)
            m_stepsRequested = 0;
        ChunkPlan plan;
        plan.stepping = m_stepsRequested > 0;
        if (!canStep || (!m_running && !plan.stepping) || m_pendingCount >= kMaxPendingRecords) {
            m_wake.wait(lock); // a command, or take() making room
            continue;
        }

        // Pacing (1x, 10x, 100x): step k is due at anchor + (k - anchorStep) dt / multiplier on
        // the steady clock. A requested step is never paced.
        plan.paced = !plan.stepping && m_speed > 0;
        if (plan.paced) {
            plan.interval = std::chrono::duration_cast<Clock::duration>(
                std::chrono::duration<double>(run.simulation->scenario().time.stepS / m_speed));
            if (const std::optional<Clock::time_point> due = nextStepNotYetDue(run, plan.interval, maxLag)) {
                m_wake.wait_until(lock, *due); // or earlier, on a command
                continue;
            }
        }

        if (plan.stepping)
            --m_stepsRequested;
        plan.room = kMaxPendingRecords - m_pendingCount; // > 0, checked above
        plan.serial = m_serial.load(std::memory_order_acquire);
        m_inFlight = true;
        lock.unlock();

        std::string error;
        const bool failed = !computeChunk(run, plan, budget, error);

        lock.lock();
        m_inFlight = false;
        if (m_loaded || run.generation != m_generation)
            continue; // the run was replaced while this chunk ran: it is stale, drop it
        publishChunk(run, failed, error);
    }
}

std::unique_ptr<Simulation> SimulationWorker::adoptLoadedRun(RunState &run)
{
    std::unique_ptr<Simulation> old = std::move(run.simulation);
    run.simulation = std::move(m_next);
    run.generation = m_generation;
    m_loaded = false;
    m_finished = run.simulation && run.simulation->finished();
    return old;
}

std::optional<SimulationWorker::Clock::time_point>
SimulationWorker::nextStepNotYetDue(RunState &run, Clock::duration interval, Clock::duration maxLag)
{
    const int next = run.simulation->currentStep() + 1;
    const auto now = Clock::now();
    if (m_reanchor || now - (run.anchor + (next - run.anchorStep) * interval) > maxLag) {
        run.anchor = now; // the first step of a run is due at once
        run.anchorStep = next;
        m_reanchor = false;
    }
    const auto due = run.anchor + (next - run.anchorStep) * interval;
    if (now < due)
        return due;
    return std::nullopt;
}

bool SimulationWorker::computeChunk(RunState &run, const ChunkPlan &plan, Clock::duration budget, std::string &error)
{
    // One chunk: at most kChunkBudgetMs of work, cut short by any command.
    run.chunkCount = 0;
    const auto started = Clock::now();
    try {
        for (;;) {
            if (run.chunkCount == run.chunk.size())
                run.chunk.emplace_back();
            run.chunk[run.chunkCount++] = run.simulation->step(); // copy-assigned: reuses the spare's vectors
            if (plan.stepping || run.simulation->finished() || run.chunkCount >= plan.room)
                break;
            if (m_serial.load(std::memory_order_acquire) != plan.serial)
                break;
            const auto now = Clock::now();
            if (now - started >= budget)
                break;
            if (plan.paced && now < run.anchor + (run.simulation->currentStep() + 1 - run.anchorStep) * plan.interval)
                break;
        }
    } catch (const std::exception &e) {
        error = "step " + std::to_string(run.simulation->currentStep()) + ": " + e.what();
        return false;
    } catch (...) {
        error = "step " + std::to_string(run.simulation->currentStep()) + ": unknown error";
        return false;
    }
    return true;
}

void SimulationWorker::publishChunk(RunState &run, bool failed, const std::string &error)
{
    for (std::size_t i = 0; i < run.chunkCount; ++i) { // O(1) each: the spares go back to the chunk
        if (m_pendingCount == m_pending.size())
            m_pending.emplace_back();
        std::swap(m_pending[m_pendingCount++], run.chunk[i]);
    }
    if (failed) {
        m_failed = true;
        m_error = error;
    }
    m_finished = run.simulation->finished();
}

} // namespace msts::ui
