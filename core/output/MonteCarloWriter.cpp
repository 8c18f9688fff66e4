#include "output/MonteCarloWriter.h"

#include "model/QtStrings.h"
#include "model/WriteError.h"
#include "output/AtomicFolder.h"
#include "output/CsvRow.h"
#include "output/OutputKinds.h"
#include "scenario/ScenarioIo.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace msts {

const char *const MonteCarloFiles::kSummaryFile = "summary.csv";
const char *const MonteCarloFiles::kPerStepFile = "per_step.csv";
const char *const MonteCarloFiles::kPairedFile = "paired.csv";
const char *const MonteCarloFiles::kBlocksFile = "blocks.csv";
const char *const MonteCarloFiles::kRunsFile = "runs.csv";
const char *const MonteCarloFiles::kRunFile = "run.json";
const char *const MonteCarloFiles::kStudyFormat = "msts-montecarlo";
const char *const MonteCarloFiles::kShardFormat = "msts-montecarlo-shard";
const char *const MonteCarloFiles::kPairedHeader =
    "policy,reference,target,runs,pos_rmse_ratio,pos_rmse_diff_m,pos_rmse_diff_ci_low_m,pos_rmse_diff_ci_high_m,"
    "runs_better\n";
const char *const MonteCarloFiles::kSummaryHeader =
    "policy,target,runs,pos_rmse_m,pos_rmse_ci_low_m,pos_rmse_ci_high_m,vel_rmse_mps,vel_rmse_ci_low_mps,"
    "vel_rmse_ci_high_mps,pos_median_m,pos_p95_m,diverged,mean_nees,nees_band_low,nees_band_high,mean_compute_us,nees_"
    "steps_in_band\n";
const char *const MonteCarloFiles::kPerStepHeader =
    "policy,target,step,time_s,pos_rmse_m,vel_rmse_mps,mean_nees,pcrlb_pos_m,nees_band_low,nees_band_high\n";
const char *const MonteCarloFiles::kBlocksHeader =
    "block,policy,target,step,sum_pos_err_sq_m2,sum_vel_err_sq_m2ps2,sum_nees,sum_pcrlb_pos_sq_m2\n";
const char *const MonteCarloFiles::kRunsHeader =
    "run,policy,target,pos_mse_m2,vel_mse_m2ps2,mean_nees,diverged,compute_us_sum\n";

namespace {


std::vector<std::string> quoted(const std::vector<std::string> &names)
{
    std::vector<std::string> out;
    for (const std::string &n : names)
        out.push_back(csvField(n));
    return out;
}

bool writeFile(const AtomicFolder &folder, const char *name, const std::string &text, std::string &error)
{
    QString why;
    if (writeWholeFile(folder.filePath(QLatin1String(name)), QByteArray::fromStdString(text), why))
        return true;
    error = why.toStdString();
    return false;
}

QJsonArray stringArray(const std::vector<std::string> &values)
{
    QJsonArray array;
    for (const std::string &v : values)
        array.append(qs(v));
    return array;
}

// Per policy: the runs (of the blocks present) in which each target, and any target, diverged.
QJsonArray divergedJson(const MonteCarloData &data)
{
    QJsonArray policies;
    for (int p = 0; p < data.policyCount(); ++p) {
        std::vector<std::int64_t> perTarget(data.targetCount(), 0);
        std::int64_t anyTarget = 0;
        for (int block : data.blocks) {
            for (std::int64_t r = monteCarloBlockBegin(block); r < monteCarloBlockEnd(block, data.runs); ++r) {
                bool any = false;
                for (int t = 0; t < data.targetCount(); ++t)
                    if (data.runValues[data.runIndex(p, t, r)].diverged) {
                        ++perTarget[t];
                        any = true;
                    }
                anyTarget += any ? 1 : 0;
            }
        }
        QJsonArray targets;
        for (int t = 0; t < data.targetCount(); ++t)
            targets.append(QJsonObject{{"name", qs(data.targets[t])}, {"diverged_runs", static_cast<qint64>(perTarget[t])}});
        policies.append(QJsonObject{{"policy", qs(data.policies[p])},
                                    {"diverged_runs", static_cast<qint64>(anyTarget)},
                                    {"targets", targets}});
    }
    return policies;
}

QJsonObject runJson(const char *format, const MonteCarloData &data, const MonteCarloProvenance &provenance)
{
    QJsonObject run;
    run[QStringLiteral("format")] = QLatin1String(format);
    run[QStringLiteral("version")] = 1;
    run[QStringLiteral("program")] = QStringLiteral("msts");
    run[QStringLiteral("program_version")] = QStringLiteral(MSTS_VERSION);
    run[QStringLiteral("seed")] = static_cast<qint64>(provenance.scenario.seed);
    run[QStringLiteral("runs")] = static_cast<qint64>(data.runs);
    run[QStringLiteral("steps")] = data.steps;
    run[QStringLiteral("block_runs")] = kMonteCarloBlockRuns;
    run[QStringLiteral("policies")] = stringArray(data.policies);
    run[QStringLiteral("threads")] = provenance.threads;
    run[QStringLiteral("diverged")] = divergedJson(data);
    run[QStringLiteral("scenario")] = scenarioToJson(provenance.scenario);
    run[QStringLiteral("wall_time_s")] = std::isfinite(provenance.wallTimeS) ? provenance.wallTimeS : 0.0;
    return run;
}

bool publish(AtomicFolder &folder, const QJsonObject &run, std::string &error, const std::atomic<bool> *cancel,
             std::string *warning)
{
    const QByteArray json = QJsonDocument(run).toJson(QJsonDocument::Indented);
    if (!writeFile(folder, MonteCarloFiles::kRunFile, json.toStdString(), error))
        return false;
    if (cancel && cancel->load()) {
        folder.discard();
        error = "interrupted";
        return false;
    }
    if (!folder.commit()) {
        error = folder.errorString();
        return false;
    }
    if (warning)
        *warning = folder.warning();
    return true;
}

} // namespace

std::string monteCarloSummaryCsv(const MonteCarloSummary &summary, std::vector<std::int64_t> *emptied)
{
    std::string out = MonteCarloFiles::kSummaryHeader;
    for (const MonteCarloSummaryRow &s : summary.rows) {
        CsvRow row(out, emptied);
        row.field(csvField(s.policy)).field(csvField(s.target)).integer(s.runs).number(s.positionRmseM);
        if (s.hasInterval)
            row.number(s.positionRmseLowM).number(s.positionRmseHighM);
        else
            row.empty(2);
        row.number(s.velocityRmseMps);
        if (s.hasInterval)
            row.number(s.velocityRmseLowMps).number(s.velocityRmseHighMps);
        else
            row.empty(2);
        row.number(s.positionMedianM)
            .number(s.positionP95M)
            .integer(s.diverged)
            .number(s.meanNees)
            .number(s.neesBandLow)
            .number(s.neesBandHigh)
            .number(s.meanComputeUs)
            .number(s.neesStepsInBand);
        row.end();
    }
    return out;
}

std::string monteCarloPairedCsv(const MonteCarloSummary &summary, std::vector<std::int64_t> *emptied)
{
    std::string out = MonteCarloFiles::kPairedHeader;
    for (const MonteCarloPairedRow &s : summary.paired) {
        CsvRow row(out, emptied);
        row.field(csvField(s.policy)).field(csvField(s.reference)).field(csvField(s.target)).integer(s.runs);
        row.number(s.positionRmseRatio).number(s.positionRmseDifferenceM.mean);
        if (s.positionRmseDifferenceM.hasInterval)
            row.number(s.positionRmseDifferenceM.low).number(s.positionRmseDifferenceM.high);
        else
            row.empty(2);
        row.integer(s.runsBetter);
        row.end();
    }
    return out;
}

std::string monteCarloPerStepCsv(const MonteCarloData &data, const MonteCarloSummary &summary, const Scenario &scenario,
                                 std::vector<std::int64_t> *emptied)
{
    std::string out = MonteCarloFiles::kPerStepHeader;
    const std::vector<std::string> policies = quoted(data.policies);
    const std::vector<std::string> targets = quoted(data.targets);
    out.reserve(out.size() + summary.steps.size() * 80);
    for (int p = 0; p < data.policyCount(); ++p)
        for (int t = 0; t < data.targetCount(); ++t)
            for (int k = 1; k <= data.steps; ++k) {
                const MonteCarloStepRow &s = summary.steps[data.sumIndex(p, t, k)];
                CsvRow row(out, emptied);
                row.field(policies[p])
                    .field(targets[t])
                    .integer(k)
                    .number(scenario.time.timeAt(k))
                    .number(s.positionRmseM)
                    .number(s.velocityRmseMps)
                    .number(s.meanNees)
                    .number(s.pcrlbPositionM)
                    .number(s.neesBandLow)
                    .number(s.neesBandHigh);
                row.end();
            }
    return out;
}

bool checkMonteCarloTarget(const std::string &dir, std::string &error)
{
    AtomicFolder folder(dir, monteCarloOutputKinds());
    if (folder.checkTarget())
        return true;
    error = folder.errorString();
    return false;
}

bool writeMonteCarloStudy(const std::string &dir, const MonteCarloData &data, const MonteCarloSummary &summary,
                          const MonteCarloProvenance &provenance, std::string &error, std::string *targetPath,
                          const std::atomic<bool> *cancel, std::string *warning,
                          std::vector<NonFiniteColumn> *nonFinite)
{
    AtomicFolder folder(dir, monteCarloOutputKinds());
    if (targetPath)
        *targetPath = folder.target().toStdString();
    if (!data.complete()) {
        error = folder.target().toStdString() + ": the study is incomplete (blocks are missing)";
        return false;
    }
    if (!folder.create()) {
        error = folder.errorString();
        return false;
    }
    std::vector<std::int64_t> summaryEmptied, perStepEmptied, pairedEmptied;
    if (!writeFile(folder, MonteCarloFiles::kSummaryFile, monteCarloSummaryCsv(summary, &summaryEmptied), error)
        || !writeFile(folder, MonteCarloFiles::kPerStepFile,
                      monteCarloPerStepCsv(data, summary, provenance.scenario, &perStepEmptied), error)
        || !writeFile(folder, MonteCarloFiles::kPairedFile, monteCarloPairedCsv(summary, &pairedEmptied), error))
        return false;
    // A statistic that is not finite (a mean NEES over a run whose covariance overflowed) is an
    // empty cell; run.json says how many, by column, as a run's does.
    std::vector<NonFiniteColumn> emptied;
    appendNonFiniteColumns("summary", MonteCarloFiles::kSummaryHeader, summaryEmptied, emptied);
    appendNonFiniteColumns("per_step", MonteCarloFiles::kPerStepHeader, perStepEmptied, emptied);
    appendNonFiniteColumns("paired", MonteCarloFiles::kPairedHeader, pairedEmptied, emptied);
    if (nonFinite)
        *nonFinite = emptied;

    QJsonObject run = runJson(MonteCarloFiles::kStudyFormat, data, provenance);
    QJsonObject emptiedJson;
    for (const NonFiniteColumn &column : emptied)
        emptiedJson[qs(column.column)] = static_cast<qint64>(column.cells);
    run[QStringLiteral("nonfinite_by_column")] = emptiedJson;
    if (!provenance.mergedFrom.empty()) {
        QJsonArray sources;
        double computeWallTimeS = 0.0;
        for (const MonteCarloProvenance::Source &s : provenance.mergedFrom) {
            sources.append(QJsonObject{{"path", qs(s.path)},
                                       {"shard_index", s.shardIndex},
                                       {"threads", s.threads},
                                       {"wall_time_s", s.wallTimeS}});
            computeWallTimeS += s.wallTimeS;
        }
        run[QStringLiteral("merged_from")] = sources;
        run[QStringLiteral("shard_count")] = static_cast<int>(provenance.mergedFrom.size());
        run[QStringLiteral("shards_wall_time_s")] = computeWallTimeS;
    }
    return publish(folder, run, error, cancel, warning);
}

bool writeMonteCarloShard(const std::string &dir, const MonteCarloData &data, const MonteCarloProvenance &provenance,
                          std::string &error, std::string *targetPath, const std::atomic<bool> *cancel,
                          std::string *warning)
{
    AtomicFolder folder(dir, monteCarloOutputKinds());
    if (targetPath)
        *targetPath = folder.target().toStdString();
    if (!folder.create()) {
        error = folder.errorString();
        return false;
    }
    const std::vector<std::string> policies = quoted(data.policies);
    const std::vector<std::string> targets = quoted(data.targets);
    const int P = data.policyCount();
    const int T = data.targetCount();

    std::string blocks = MonteCarloFiles::kBlocksHeader;
    QJsonArray blockList;
    for (int block : data.blocks) {
        const auto found = data.blockSums.find(block);
        if (found == data.blockSums.end() || found->second.size() != data.blockSize()) {
            error = folder.target().toStdString() + ": the sums of block " + std::to_string(block) + " are missing";
            return false;
        }
        const std::vector<MonteCarloStepSums> &sums = found->second;
        blockList.append(block);
        for (int p = 0; p < P; ++p)
            for (int t = 0; t < T; ++t)
                for (int k = 1; k <= data.steps; ++k) {
                    const MonteCarloStepSums &s = sums[data.sumIndex(p, t, k)];
                    CsvRow row(blocks, nullptr, CsvRow::NonFinite::Exact);
                    row.integer(block)
                        .field(policies[p])
                        .field(targets[t])
                        .integer(k)
                        .number(s.positionSquared)
                        .number(s.velocitySquared)
                        .number(s.nees)
                        .number(s.pcrlbSquared);
                    row.end();
                }
    }
    std::string runs = MonteCarloFiles::kRunsHeader;
    for (int block : data.blocks) {
        for (std::int64_t r = monteCarloBlockBegin(block); r < monteCarloBlockEnd(block, data.runs); ++r)
            for (int p = 0; p < P; ++p)
                for (int t = 0; t < T; ++t) {
                    const MonteCarloRunValues &v = data.runValues[data.runIndex(p, t, r)];
                    CsvRow row(runs, nullptr, CsvRow::NonFinite::Exact);
                    row.integer(r)
                        .field(policies[p])
                        .field(targets[t])
                        .number(v.positionMeanSquare)
                        .number(v.velocityMeanSquare)
                        .number(v.meanNees)
                        .integer(v.diverged ? 1 : 0)
                        .number(data.runComputeUs[static_cast<std::size_t>(p) * data.runs + r]);
                    row.end();
                }
    }
    if (!writeFile(folder, MonteCarloFiles::kBlocksFile, blocks, error)
        || !writeFile(folder, MonteCarloFiles::kRunsFile, runs, error))
        return false;

    QJsonObject run = runJson(MonteCarloFiles::kShardFormat, data, provenance);
    run[QStringLiteral("shard")] = QJsonObject{{"index", provenance.shard.index}, {"count", provenance.shard.count}};
    run[QStringLiteral("blocks")] = blockList;
    return publish(folder, run, error, cancel, warning);
}

} // namespace msts
