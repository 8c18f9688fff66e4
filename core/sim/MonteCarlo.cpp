#include "sim/MonteCarlo.h"

#include "sim/Simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace msts {

std::int64_t monteCarloBlockBegin(int block)
{
    return static_cast<std::int64_t>(block) * kMonteCarloBlockRuns;
}

std::int64_t monteCarloBlockEnd(int block, std::int64_t runs)
{
    return std::min(runs, monteCarloBlockBegin(block) + kMonteCarloBlockRuns);
}

std::vector<int> monteCarloShardBlocks(std::int64_t runs, const MonteCarloShard &shard)
{
    std::vector<int> blocks;
    if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
        return blocks;
    const int count = monteCarloBlockCount(runs);
    for (int b = shard.index; b < count; b += shard.count)
        blocks.push_back(b);
    return blocks;
}

void MonteCarloData::reset(std::int64_t runCount, int stepCount, std::vector<std::string> policyNames,
                           std::vector<std::string> targetNames)
{
    runs = runCount;
    steps = stepCount;
    policies = std::move(policyNames);
    targets = std::move(targetNames);
    blocks.clear();
    totals.assign(blockSize(), MonteCarloStepSums{});
    blocksAdded = 0;
    blockSums.clear();
    runValues.assign(static_cast<std::size_t>(runs) * policies.size() * targets.size(), MonteCarloRunValues{});
    runComputeUs.assign(static_cast<std::size_t>(runs) * policies.size(), 0.0);
}

bool MonteCarloData::addBlock(int block, const std::vector<MonteCarloStepSums> &sums)
{
    if (block != blocksAdded || sums.size() != totals.size())
        return false;
    for (std::size_t i = 0; i < totals.size(); ++i) {
        totals[i].positionSquared += sums[i].positionSquared;
        totals[i].velocitySquared += sums[i].velocitySquared;
        totals[i].nees += sums[i].nees;
        totals[i].pcrlbSquared += sums[i].pcrlbSquared;
    }
    ++blocksAdded;
    return true;
}

namespace {

// The runs of one policy in one block. Each run stores its per-step values; the run that
// completes the group sums them in run order into the block's sums and frees them.
struct RunGroup {
    int block = 0;
    int policy = 0;
    std::int64_t begin = 0;
    std::int64_t end = 0;
    std::vector<std::vector<MonteCarloStepSums>> runSteps; // per run of the group, indexed t * K + k - 1
    std::atomic<std::int64_t> remaining{0};
};

class Study {
public:
    Study(const Scenario &scenario, const MonteCarloOptions &options, MonteCarloData &data)
        : m_scenario(scenario), m_options(options), m_data(data)
        , m_fold(options.shard.count == 1 && !options.keepBlockSums)
    {
    }

    void addGroup(int block, int policy)
    {
        auto group = std::make_unique<RunGroup>();
        group->block = block;
        group->policy = policy;
        group->begin = monteCarloBlockBegin(block);
        group->end = monteCarloBlockEnd(block, m_data.runs);
        group->runSteps.resize(static_cast<std::size_t>(group->end - group->begin));
        group->remaining = group->end - group->begin;
        m_totalRuns += group->end - group->begin;
        m_groups.push_back(std::move(group));
    }

    std::int64_t totalRuns() const { return m_totalRuns; }
    std::int64_t runsDone() const { return m_done.load(std::memory_order_relaxed); }
    bool stopped() const
    {
        return m_failed.load(std::memory_order_relaxed)
            || (m_options.cancel && m_options.cancel->load(std::memory_order_relaxed));
    }
    bool failed() const { return m_failed.load(); }
    const std::string &error() const { return m_error; }

    // A worker: takes the next run until none is left or the study stops.
    void work()
    {
        try {
            RunGroup *group = nullptr;
            std::int64_t run = 0;
            while (!stopped() && next(group, run)) {
                if (!simulate(*group, run))
                    break; // stopped between steps
                if (group->remaining.fetch_sub(1, std::memory_order_acq_rel) == 1)
                    sumGroup(*group);
                m_done.fetch_add(1, std::memory_order_relaxed);
            }
        } catch (const std::exception &e) {
            fail(e.what());
        } catch (...) {
            fail("unknown exception in a Monte Carlo worker");
        }
        {
            const std::lock_guard<std::mutex> lock(m_mutex);
            ++m_finishedWorkers;
        }
        m_finished.notify_all();
    }

    // Waits for `workers` workers, reporting progress about ten times a second.
    void wait(int workers)
    {
        std::unique_lock<std::mutex> lock(m_mutex);
        while (m_finishedWorkers < workers) {
            m_finished.wait_for(lock, std::chrono::milliseconds(100), [&] { return m_finishedWorkers >= workers; });
            if (m_options.progress && m_finishedWorkers < workers) {
                lock.unlock();
                m_options.progress(runsDone(), m_totalRuns);
                lock.lock();
            }
        }
    }

private:
    bool next(RunGroup *&group, std::int64_t &run)
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        while (m_nextGroup < m_groups.size()) {
            RunGroup &g = *m_groups[m_nextGroup];
            if (g.begin + m_nextOffset < g.end) {
                group = &g;
                run = g.begin + m_nextOffset++;
                return true;
            }
            ++m_nextGroup;
            m_nextOffset = 0;
        }
        return false;
    }

    void fail(const std::string &message)
    {
        const std::lock_guard<std::mutex> lock(m_mutex);
        if (!m_failed.exchange(true))
            m_error = message;
    }

    // Run `run` of the group's policy: Simulation(scenario, run, policy), steps 1..K.
    bool simulate(RunGroup &group, std::int64_t run)
    {
        const int T = m_data.targetCount();
        const int K = m_data.steps;
        const std::string &policyName = m_data.policies[group.policy];
        Simulation simulation(m_scenario, static_cast<std::uint64_t>(run), policyName);
        std::vector<MonteCarloStepSums> steps(static_cast<std::size_t>(T) * K);
        std::vector<MonteCarloStepSums> runSums(T); // sums over the steps, in step order
        double computeUs = 0.0;
        for (int k = 1; k <= K; ++k) {
            if (stopped())
                return false;
            const StepRecord &record = simulation.step();
            if (m_options.onStep)
                m_options.onStep(group.policy, run, record);
            computeUs += record.computeUs;
            for (int t = 0; t < T; ++t) {
                const TrackRecord &track = record.tracks[t];
                const Vec4 e = track.estimate - track.truth;
                MonteCarloStepSums &v = steps[static_cast<std::size_t>(t) * K + (k - 1)];
                v.positionSquared = e.head<2>().squaredNorm();
                v.velocitySquared = e.tail<2>().squaredNorm();
                v.nees = track.nees;
                v.pcrlbSquared = track.pcrlbPositionM * track.pcrlbPositionM;
                MonteCarloStepSums &s = runSums[t];
                s.positionSquared += v.positionSquared;
                s.velocitySquared += v.velocitySquared;
                s.nees += v.nees;
            }
        }
        const RunCounters &counters = simulation.counters();
        for (int t = 0; t < T; ++t) {
            MonteCarloRunValues &values = m_data.runValues[m_data.runIndex(group.policy, t, run)];
            values.positionMeanSquare = runSums[t].positionSquared / K;
            values.velocityMeanSquare = runSums[t].velocitySquared / K;
            values.meanNees = runSums[t].nees / K;
            values.diverged = t < static_cast<int>(counters.diverged.size()) && counters.diverged[t] != 0;
        }
        m_data.runComputeUs[static_cast<std::size_t>(group.policy) * m_data.runs + run] = computeUs;
        group.runSteps[static_cast<std::size_t>(run - group.begin)] = std::move(steps);
        return true;
    }

    // The block's sums for the group's policy: per target and step, over the runs in run order.
    // The group that completes a block hands it on; blocks are handed on in ascending order.
    void sumGroup(RunGroup &group)
    {
        const std::size_t perPolicy = static_cast<std::size_t>(m_data.targetCount()) * m_data.steps;
        std::vector<MonteCarloStepSums> part(perPolicy);
        for (std::size_t i = 0; i < perPolicy; ++i) {
            MonteCarloStepSums &s = part[i];
            for (const std::vector<MonteCarloStepSums> &run : group.runSteps) {
                s.positionSquared += run[i].positionSquared;
                s.velocitySquared += run[i].velocitySquared;
                s.nees += run[i].nees;
                s.pcrlbSquared += run[i].pcrlbSquared;
            }
        }
        std::vector<std::vector<MonteCarloStepSums>>().swap(group.runSteps);

        const std::lock_guard<std::mutex> lock(m_blockMutex);
        PendingBlock &pending = m_pending[group.block];
        if (pending.sums.empty()) {
            pending.sums.resize(m_data.blockSize());
            pending.remainingPolicies = m_data.policyCount();
        }
        std::copy(part.begin(), part.end(), pending.sums.begin() + static_cast<std::ptrdiff_t>(group.policy * perPolicy));
        --pending.remainingPolicies;
        while (m_nextBlock < m_data.blocks.size()) {
            const auto ready = m_pending.find(m_data.blocks[m_nextBlock]);
            if (ready == m_pending.end() || ready->second.remainingPolicies > 0)
                break;
            if (m_fold)
                m_data.addBlock(ready->first, ready->second.sums);
            else
                m_data.blockSums[ready->first] = std::move(ready->second.sums);
            m_pending.erase(ready);
            ++m_nextBlock;
        }
    }

    struct PendingBlock {
        std::vector<MonteCarloStepSums> sums;
        int remainingPolicies = 0;
    };

    const Scenario &m_scenario;
    const MonteCarloOptions &m_options;
    MonteCarloData &m_data;
    std::vector<std::unique_ptr<RunGroup>> m_groups; // block-major, then policy
    std::int64_t m_totalRuns = 0;

    std::mutex m_mutex;
    std::condition_variable m_finished;
    std::size_t m_nextGroup = 0;
    std::int64_t m_nextOffset = 0;
    int m_finishedWorkers = 0;
    std::atomic<std::int64_t> m_done{0};
    std::atomic<bool> m_failed{false};
    std::string m_error;

    const bool m_fold; // add the blocks into totals (a whole study), else keep them
    std::mutex m_blockMutex;
    std::map<int, PendingBlock> m_pending; // blocks with runs done, not yet handed on
    std::size_t m_nextBlock = 0;           // index into m_data.blocks of the next block to hand on
};

} // namespace

MonteCarloOutcome runMonteCarlo(const Scenario &scenario, const MonteCarloOptions &options)
{
    MonteCarloOutcome outcome;
    const auto started = std::chrono::steady_clock::now();
    if (options.runs < 1) {
        outcome.error = "the number of runs must be at least 1";
        return outcome;
    }
    if (options.policies.empty()) {
        outcome.error = "no policy to run";
        return outcome;
    }
    if (options.shard.count < 1 || options.shard.index < 0 || options.shard.index >= options.shard.count) {
        outcome.error = "the shard must be I/N with 0 <= I < N";
        return outcome;
    }
    std::vector<std::string> targetNames;
    for (const Target &t : scenario.targets)
        targetNames.push_back(t.name);
    MonteCarloData &data = outcome.data;
    data.reset(options.runs, scenario.time.steps(), options.policies, targetNames);
    data.blocks = monteCarloShardBlocks(options.runs, options.shard);

    Study study(scenario, options, data);
    for (int block : data.blocks)
        for (int p = 0; p < data.policyCount(); ++p)
            study.addGroup(block, p);

    int threads = options.threads > 0 ? options.threads : static_cast<int>(std::thread::hardware_concurrency());
    threads = static_cast<int>(std::clamp<std::int64_t>(threads, 1, std::max<std::int64_t>(1, study.totalRuns())));
    outcome.threads = threads;
    std::vector<std::thread> workers;
    workers.reserve(threads);
    for (int w = 0; w < threads; ++w)
        workers.emplace_back([&study] { study.work(); });
    study.wait(threads);
    for (std::thread &worker : workers)
        worker.join();

    outcome.wallTimeS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (study.failed()) {
        outcome.error = study.error();
        return outcome;
    }
    if (options.cancel && options.cancel->load()) {
        outcome.cancelled = true;
        outcome.error = "interrupted";
        return outcome;
    }
    if (options.progress)
        options.progress(study.runsDone(), study.totalRuns());
    outcome.ok = true;
    return outcome;
}

MonteCarloSummary summarizeMonteCarlo(const MonteCarloData &data)
{
    MonteCarloSummary summary;
    const int P = data.policyCount();
    const int T = data.targetCount();
    const int K = data.steps;
    const std::int64_t N = data.runs;
    const double runs = static_cast<double>(N);
    const NeesBand band = neesBand95(N * K);
    const NeesBand stepBand = neesBand95(N);
    const std::size_t size = data.blockSize();
    const std::vector<MonteCarloStepSums> &total = data.totals;
    const auto stepMeanNees = [&](std::size_t i) { return i < total.size() ? total[i].nees / runs : std::nan(""); };

    summary.divergedRuns.assign(P, 0);
    for (int p = 0; p < P; ++p) {
        std::vector<char> anyDiverged(static_cast<std::size_t>(N), 0);
        const double *computeUs = data.runComputeUs.data() + static_cast<std::size_t>(p) * N;
        const double meanComputeUs = blockOrderedSum(computeUs, static_cast<std::size_t>(N)) / (runs * K);
        for (int t = 0; t < T; ++t) {
            std::vector<double> positionMs(N), velocityMs(N), positionRmse(N), nees(N);
            MonteCarloSummaryRow row;
            row.policy = data.policies[p];
            row.target = data.targets[t];
            row.runs = N;
            for (std::int64_t r = 0; r < N; ++r) {
                const MonteCarloRunValues &v = data.runValues[data.runIndex(p, t, r)];
                positionMs[r] = v.positionMeanSquare;
                velocityMs[r] = v.velocityMeanSquare;
                positionRmse[r] = std::sqrt(v.positionMeanSquare);
                nees[r] = v.meanNees;
                if (v.diverged) {
                    ++row.diverged;
                    anyDiverged[r] = 1;
                }
            }
            const RmseInterval position = rmseInterval95(positionMs);
            const RmseInterval velocity = rmseInterval95(velocityMs);
            row.positionRmseM = position.rmse;
            row.positionRmseLowM = position.low;
            row.positionRmseHighM = position.high;
            row.velocityRmseMps = velocity.rmse;
            row.velocityRmseLowMps = velocity.low;
            row.velocityRmseHighMps = velocity.high;
            row.hasInterval = position.hasInterval;
            row.positionMedianM = percentile(positionRmse, 0.5);
            row.positionP95M = percentile(positionRmse, 0.95);
            row.meanNees = blockOrderedSum(nees) / runs;
            row.neesBandLow = band.low;
            row.neesBandHigh = band.high;
            row.meanComputeUs = meanComputeUs;
            int stepsInBand = 0;
            for (int k = 1; k <= K; ++k) {
                const double meanNees = stepMeanNees(data.sumIndex(p, t, k));
                stepsInBand += meanNees >= stepBand.low && meanNees <= stepBand.high; // false for NaN
            }
            row.neesStepsInBand = K > 0 ? static_cast<double>(stepsInBand) / K : std::nan("");
            summary.rows.push_back(row);
        }
        summary.divergedRuns[p] = std::count(anyDiverged.begin(), anyDiverged.end(), 1);
    }

    // Paired against the first policy, run by run.
    for (int p = 1; p < P; ++p)
        for (int t = 0; t < T; ++t) {
            MonteCarloPairedRow row;
            row.policy = data.policies[p];
            row.reference = data.policies[0];
            row.target = data.targets[t];
            row.runs = N;
            const double reference = summary.rows[static_cast<std::size_t>(t)].positionRmseM;
            row.positionRmseRatio = summary.rows[static_cast<std::size_t>(p) * T + t].positionRmseM / reference;
            std::vector<double> differences(static_cast<std::size_t>(N));
            for (std::int64_t r = 0; r < N; ++r) {
                differences[r] = std::sqrt(data.runValues[data.runIndex(p, t, r)].positionMeanSquare) -
                                 std::sqrt(data.runValues[data.runIndex(0, t, r)].positionMeanSquare);
                row.runsBetter += differences[r] < 0.0;
            }
            row.positionRmseDifferenceM = meanInterval95(differences);
            summary.paired.push_back(row);
        }

    // Per step: the totals, which addBlock() formed in block order.
    summary.steps.resize(size);
    for (std::size_t i = 0; i < size && i < total.size(); ++i) {
        summary.steps[i].positionRmseM = std::sqrt(total[i].positionSquared / runs);
        summary.steps[i].velocityRmseMps = std::sqrt(total[i].velocitySquared / runs);
        summary.steps[i].meanNees = total[i].nees / runs;
        summary.steps[i].pcrlbPositionM = std::sqrt(total[i].pcrlbSquared / runs);
        summary.steps[i].neesBandLow = stepBand.low;
        summary.steps[i].neesBandHigh = stepBand.high;
    }
    return summary;
}

} // namespace msts
