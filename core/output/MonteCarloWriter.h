#pragma once
// The output folders of a Monte Carlo study (FORMATS.md "Monte Carlo output"), published
// atomically (AtomicFolder.h), and the shard folders that `msts merge` reads back
// (MonteCarloMerge.h).
//
// A study folder (`msts montecarlo` without --shard, or `msts merge`): summary.csv, per_step.csv
// and run.json (format "msts-montecarlo").
//
// A shard folder (`msts montecarlo --shard I/N`): its raw sums, enough for merge to compute the
// same summary.csv and per_step.csv as an unsharded run, bit for bit; every number in shortest
// round-trip form (std::to_chars, "inf" and "nan" included), so that it reads back exactly.
//   blocks.csv: one row per block of the shard, policy, target and step (in that order: block
//     ascending, policy as given, target in scenario order, step 1..K):
//     block,policy,target,step,sum_pos_err_sq_m2,sum_vel_err_sq_m2ps2,sum_nees,sum_pcrlb_pos_sq_m2
//     each the sum over the block's runs, in run order, of the squared position error, the
//     squared velocity error, the NEES and ([J^-1]_00 + [J^-1]_11) at that step.
//   runs.csv: one row per run of the shard, policy and target (run ascending, then policy, then
//     target):
//     run,policy,target,pos_mse_m2,vel_mse_m2ps2,mean_nees,diverged,compute_us_sum
//     the run's mean over steps 1..K of the squared position and velocity errors and of the NEES,
//     whether the track diverged (0 or 1), and the policy's compute time summed over the run's
//     steps (the same on every target's row).
//   run.json: format "msts-montecarlo-shard", with shard {index, count} and the list of blocks.
// Every run.json records the scenario as resolved, the seed, the runs, the policies, the thread
// count, the program version, the wall time and the per-policy counts of diverged runs.
#include "output/CsvRow.h"
#include "sim/MonteCarlo.h"

#include <atomic>
#include <string>
#include <vector>

namespace msts {

// What run.json records besides the figures.
struct MonteCarloProvenance {
    Scenario scenario; // as resolved
    std::vector<std::string> policies;
    std::int64_t runs = 0;
    int threads = 0;
    double wallTimeS = 0.0;
    MonteCarloShard shard; // of a shard folder
    struct Source {        // a merged study: the shard folders it came from
        std::string path;
        int shardIndex = 0;
        int threads = 0;
        double wallTimeS = 0.0;
    };
    std::vector<Source> mergedFrom;
};

struct MonteCarloFiles {
    static const char *const kSummaryFile;  // summary.csv
    static const char *const kPerStepFile;  // per_step.csv
    static const char *const kPairedFile;   // paired.csv
    static const char *const kBlocksFile;   // blocks.csv
    static const char *const kRunsFile;     // runs.csv
    static const char *const kRunFile;      // run.json
    static const char *const kStudyFormat;  // "msts-montecarlo"
    static const char *const kShardFormat;  // "msts-montecarlo-shard"
    static const char *const kSummaryHeader;
    static const char *const kPerStepHeader;
    static const char *const kPairedHeader;
    static const char *const kBlocksHeader;
    static const char *const kRunsHeader;
};

// The text of summary.csv and per_step.csv (exactly the bytes written).
// emptied (optional) counts, by column, the values written as empty cells because not finite.
std::string monteCarloSummaryCsv(const MonteCarloSummary &summary, std::vector<std::int64_t> *emptied = nullptr);
std::string monteCarloPairedCsv(const MonteCarloSummary &summary, std::vector<std::int64_t> *emptied = nullptr);
std::string monteCarloPerStepCsv(const MonteCarloData &data, const MonteCarloSummary &summary, const Scenario &scenario,
                                 std::vector<std::int64_t> *emptied = nullptr);

// True when `dir` may be written: absent, an empty folder, or provably an earlier study or shard
// folder (AtomicFolder.h: run.json of format "msts-montecarlo" or "msts-montecarlo-shard",
// version 1, and only that format's files); else false with a message naming what is in the way.
bool checkMonteCarloTarget(const std::string &dir, std::string &error);

// Writes summary.csv, per_step.csv and run.json into `dir`, atomically; `data` must be complete.
// If `cancel` is set before the folder is published, nothing is published (error "interrupted").
// targetPath receives the absolute folder. True exactly when the folder was published; `warning`
// then receives what could not be cleaned up (the old contents of a replaced folder), or "".
bool writeMonteCarloStudy(const std::string &dir, const MonteCarloData &data, const MonteCarloSummary &summary,
                          const MonteCarloProvenance &provenance, std::string &error, std::string *targetPath = nullptr,
                          const std::atomic<bool> *cancel = nullptr, std::string *warning = nullptr,
                          std::vector<NonFiniteColumn> *nonFinite = nullptr);

// Writes blocks.csv, runs.csv and run.json of the shard's blocks into `dir`, atomically.
bool writeMonteCarloShard(const std::string &dir, const MonteCarloData &data, const MonteCarloProvenance &provenance,
                          std::string &error, std::string *targetPath = nullptr,
                          const std::atomic<bool> *cancel = nullptr, std::string *warning = nullptr);

} // namespace msts
