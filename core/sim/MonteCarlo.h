#pragma once
// Monte Carlo studies (FORMATS.md "Monte Carlo output"): N paired runs per policy, where run r of
// every policy is Simulation(scenario, r, policy), so that run r of every policy sees the same
// truth and the same measurement noise. Runs are spread over threads; their results are reduced
// in FORMATS.md's fixed order ("Reduction order": blocks of 64 consecutive run indices, summed in
// run order within a block, then block by block), so the figures are the same bits whatever the
// thread count and however the blocks are split into shards (--shard I/N, block b belongs to
// shard b mod N) and merged again.
//
// The study's raw material is MonteCarloData: the per-step sums over the runs (per block for a
// shard, added block by block for the whole study) and the per-run figures. A study run in one
// piece, or its shards read back and merged, give the same MonteCarloData through the same
// MonteCarloData::addBlock(), and summarizeMonteCarlo() turns it into the rows of summary.csv
// and per_step.csv.
#include "sim/MonteCarloStatistics.h"
#include "model/Scenario.h"
#include "sim/StepRecord.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace msts {

// The per-step sums over the runs of one block, for one policy, target and step.
struct MonteCarloStepSums {
    double positionSquared = 0.0; // sum of |p_hat - p|^2 (m^2)
    double velocitySquared = 0.0; // sum of |v_hat - v|^2 (m^2/s^2)
    double nees = 0.0;            // sum of NEES
    double pcrlbSquared = 0.0;    // sum of [J^-1]_00 + [J^-1]_11 (m^2), the square of pcrlb_pos_m
};

// One run's figures for one policy and target, over steps 1..K (sums in step order).
struct MonteCarloRunValues {
    double positionMeanSquare = 0.0; // mean over steps of |p_hat - p|^2
    double velocityMeanSquare = 0.0;
    double meanNees = 0.0;
    bool diverged = false; // any step's position error above metrics.divergence_m
};

// Which runs and blocks a study (or one shard of it) covers.
struct MonteCarloShard {
    int index = 0; // I of --shard I/N
    int count = 1; // N
};

// The largest study and shard count `msts montecarlo` runs, and so the largest `msts merge` reads.
inline constexpr std::int64_t kMonteCarloMaxRuns = 1000000;
inline constexpr int kMonteCarloMaxShards = 1000000;

inline int monteCarloBlockCount(std::int64_t runs)
{
    return static_cast<int>((runs + kMonteCarloBlockRuns - 1) / kMonteCarloBlockRuns);
}
// Block b's runs: [blockBegin, blockEnd).
std::int64_t monteCarloBlockBegin(int block);
std::int64_t monteCarloBlockEnd(int block, std::int64_t runs);
// The blocks of shard I/N, ascending: b = I, I + N, I + 2N, ...
std::vector<int> monteCarloShardBlocks(std::int64_t runs, const MonteCarloShard &shard);

// The sums and per-run figures of a study, or of the blocks of it one shard ran.
struct MonteCarloData {
    std::int64_t runs = 0;             // of the whole study
    int steps = 0;                     // K
    std::vector<std::string> policies; // in the order given
    std::vector<std::string> targets;  // in scenario order
    // The blocks covered, ascending: every block of a whole study, a shard's blocks otherwise.
    std::vector<int> blocks;
    // A whole study: the per-step sums over all runs, indexed sumIndex(), formed by addBlock()
    // from the block sums in block order (FORMATS.md "Reduction order").
    std::vector<MonteCarloStepSums> totals;
    int blocksAdded = 0; // blocks 0 .. blocksAdded - 1 are in totals
    // A shard: its blocks' sums as they are (for blocks.csv), indexed like totals.
    std::map<int, std::vector<MonteCarloStepSums>> blockSums;
    // Indexed runIndex(); meaningful for the runs of the blocks covered.
    std::vector<MonteCarloRunValues> runValues;
    // The policy's own compute time summed over a run's steps (us), indexed policy * runs + run.
    std::vector<double> runComputeUs;

    // Sizes the per-run vectors and totals (zero) for the given shape; no block yet.
    void reset(std::int64_t runCount, int stepCount, std::vector<std::string> policyNames,
               std::vector<std::string> targetNames);
    // Adds one block's sums to totals. Blocks must come in order (0, 1, 2, ...): false otherwise.
    // The one place where block sums are added, for a study run whole and for merged shards.
    bool addBlock(int block, const std::vector<MonteCarloStepSums> &sums);
    int policyCount() const { return static_cast<int>(policies.size()); }
    int targetCount() const { return static_cast<int>(targets.size()); }
    std::size_t blockSize() const { return policies.size() * targets.size() * static_cast<std::size_t>(steps); }
    std::size_t sumIndex(int policy, int target, int step) const
    {
        return (static_cast<std::size_t>(policy) * targets.size() + target) * steps + (step - 1);
    }
    std::size_t runIndex(int policy, int target, std::int64_t run) const
    {
        return (static_cast<std::size_t>(policy) * targets.size() + target) * runs + run;
    }
    // True when totals holds every block of the study.
    bool complete() const { return blocksAdded == monteCarloBlockCount(runs); }
};

struct MonteCarloOptions {
    std::vector<std::string> policies; // registered names, no repeats
    std::int64_t runs = 0;
    int threads = 0; // 0: std::thread::hardware_concurrency()
    MonteCarloShard shard;
    // Keep each block's sums (MonteCarloData::blockSums, for a shard folder; always for a shard
    // I/N with N > 1). Otherwise (the whole study) they are added into MonteCarloData::totals as
    // the blocks complete, in block order, so memory does not grow with the number of runs beyond
    // the per-run figures.
    bool keepBlockSums = false;
    // Set (from any thread, e.g. a signal handler) to stop: workers check it between steps.
    const std::atomic<bool> *cancel = nullptr;
    // Called on the calling thread about ten times a second and once at the end.
    std::function<void(std::int64_t runsDone, std::int64_t runsTotal)> progress;
    // Called on the worker threads with every step of every run (tests and diagnostics).
    std::function<void(int policy, std::int64_t run, const StepRecord &record)> onStep;
};

struct MonteCarloOutcome {
    bool ok = false;
    bool cancelled = false;
    std::string error;
    MonteCarloData data;
    int threads = 0; // used
    double wallTimeS = 0.0;
};

// Runs the shard's blocks (all of them for the default shard 0/1) of every policy. The scenario
// must be valid (resolved); options.policies registered names.
MonteCarloOutcome runMonteCarlo(const Scenario &scenario, const MonteCarloOptions &options);

// One row of summary.csv.
struct MonteCarloSummaryRow {
    std::string policy;
    std::string target;
    std::int64_t runs = 0;
    double positionRmseM = 0.0, positionRmseLowM = 0.0, positionRmseHighM = 0.0;
    double velocityRmseMps = 0.0, velocityRmseLowMps = 0.0, velocityRmseHighMps = 0.0;
    bool hasInterval = false; // false for a single run (the interval cells are empty)
    double positionMedianM = 0.0;
    double positionP95M = 0.0;
    std::int64_t diverged = 0;
    double meanNees = 0.0, neesBandLow = 0.0, neesBandHigh = 0.0;
    double meanComputeUs = 0.0;
    // Bar-Shalom's test, which does not take a run's NEES values as independent: the fraction of
    // the K steps whose mean NEES over the runs lies in that mean's 95% band (MonteCarloStepRow).
    double neesStepsInBand = 0.0;
};

// One row of per_step.csv.
struct MonteCarloStepRow {
    double positionRmseM = 0.0;
    double velocityRmseMps = 0.0;
    double meanNees = 0.0;
    double pcrlbPositionM = 0.0; // sqrt of the mean over runs of [J^-1]_00 + [J^-1]_11
    // The 95% band of meanNees for a consistent filter: the N runs' NEES at one step are
    // independent, so N * meanNees is chi-square with 4N degrees of freedom.
    double neesBandLow = 0.0, neesBandHigh = 0.0;
};

// One row of paired.csv: a policy against the study's first (the reference), run by run: run r
// of both saw the same truth and noise, so the per-run difference is what the policy changed.
struct MonteCarloPairedRow {
    std::string policy;
    std::string reference;
    std::string target;
    std::int64_t runs = 0;
    double positionRmseRatio = 0.0; // pos_rmse_m of the policy over the reference's
    // sqrt(MSE_r) of the policy minus the reference's: mean and 95% interval over the runs.
    MeanInterval positionRmseDifferenceM;
    std::int64_t runsBetter = 0; // runs with a negative difference
};

struct MonteCarloSummary {
    std::vector<MonteCarloSummaryRow> rows; // policy-major, then target
    std::vector<MonteCarloPairedRow> paired; // every policy after the first, then target
    std::vector<MonteCarloStepRow> steps;   // indexed like MonteCarloData::sumIndex
    std::vector<std::int64_t> divergedRuns; // per policy: runs in which any target diverged
};

// The statistics of FORMATS.md from complete data (every block in totals).
MonteCarloSummary summarizeMonteCarlo(const MonteCarloData &data);

} // namespace msts
