// The merger: each shard checked against the first and its rows kept, then the blocks added in
// block order. The checks of a shard's run.json are ShardManifest's, the reading of its CSV files
// ShardCsv's.
#include "output/MonteCarloMerge.h"

#include "model/QtStrings.h"
#include "output/ShardCsv.h"
#include "output/ShardManifest.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>

namespace msts {
namespace {

using namespace output_detail;

std::string compactJson(const QJsonObject &object)
{
    return QJsonDocument(object).toJson(QJsonDocument::Compact).toStdString();
}

bool readFile(const QString &path, QByteArray &bytes, std::string &error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        error = QStringLiteral("%1: cannot read: %2").arg(path, file.errorString()).toStdString();
        return false;
    }
    bytes = file.readAll();
    return true;
}

} // namespace

bool MonteCarloMerger::fail(const std::string &message)
{
    m_error = message;
    m_failed = true;
    return false;
}

bool MonteCarloMerger::failInvalid(const std::string &message)
{
    m_invalid = true;
    return fail(message);
}

bool MonteCarloMerger::add(const std::string &dir)
{
    if (m_failed)
        return false;
    ShardHeader shard;
    if (!readShardHeader(dir, shard) || !joinStudy(shard))
        return false;
    const std::string shardName = std::to_string(shard.shard.index) + "/" + std::to_string(shard.shard.count);
    if (const auto given = m_shardPaths.find(shard.shard.index); given != m_shardPaths.end())
        return fail(shard.name + ": shard " + shardName + " was already given (" + given->second + ")");

    const std::vector<int> blocks = monteCarloShardBlocks(shard.runs, shard.shard); // runs <= kMonteCarloMaxRuns
    std::vector<RunRow> rows;
    if (!checkBlocks(shard, blocks, shardName) || !readRunRows(shard, blocks, rows))
        return false;

    m_shardPaths[shard.shard.index] = shard.name;
    m_runRows[shard.shard.index] = std::move(rows);
    MonteCarloProvenance::Source &source = m_sources[shard.shard.index];
    source.path = shard.folder.toStdString();
    source.shardIndex = shard.shard.index;
    source.threads = shard.run.value(QStringLiteral("threads")).toInt();
    source.wallTimeS = shard.run.value(QStringLiteral("wall_time_s")).toDouble();
    return true;
}

bool MonteCarloMerger::readShardHeader(const std::string &dir, ShardHeader &header)
{
    header.folder = QDir::cleanPath(QFileInfo(qs(dir)).absoluteFilePath());
    header.name = dir;
    const std::string &name = header.name;
    if (!QFileInfo(header.folder).isDir())
        return fail(name + ": not a folder");
    const QString runPath = header.folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kRunFile);
    header.runFile = runPath.toStdString();
    const std::string &runFile = header.runFile;
    QByteArray &bytes = header.bytes;
    std::string error;
    if (!readFile(runPath, bytes, error))
        return fail(name + ": not a Monte Carlo shard folder (" + error + ")");
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(bytes, &parseError);
    if (!document.isObject()) {
        const qsizetype at = std::clamp<qsizetype>(parseError.offset, 0, bytes.size());
        const auto line = 1 + std::count(bytes.constBegin(), bytes.constBegin() + at, '\n');
        return failInvalid(runFile + ":" + std::to_string(line) + ": not valid JSON: "
                           + parseError.errorString().toStdString());
    }
    header.run = document.object();
    const QJsonObject &run = header.run;
    const std::string format = run.value(QStringLiteral("format")).toString().toStdString();
    if (format != MonteCarloFiles::kShardFormat) {
        if (format == MonteCarloFiles::kStudyFormat)
            return fail(name + ": a finished study, not a shard folder (run msts montecarlo with --shard I/N)");
        return fail(name + ": not a Monte Carlo shard folder (run.json format '" + format + "', expected '"
                    + MonteCarloFiles::kShardFormat + "')");
    }
    if (run.value(QStringLiteral("version")).toInt() != 1)
        return fail(runFile + ": unsupported version");
    if (run.value(QStringLiteral("block_runs")).toInt() != kMonteCarloBlockRuns)
        return fail(runFile + ": block_runs is not " + std::to_string(kMonteCarloBlockRuns));

    // The counts, each within what `msts montecarlo` writes (the steps: FORMATS.md's limit).
    const QJsonObject shardObject = run.value(QStringLiteral("shard")).toObject();
    std::int64_t runs = 0, steps = 0, shardCount = 0, shardIndex = 0;
    std::vector<std::string> policies;
    if (!readCount(run, bytes, runFile, {"runs"}, 1, kMonteCarloMaxRuns, runs, error)
        || !readCount(run, bytes, runFile, {"steps"}, 1, 1000000, steps, error)
        || !readPolicies(run, bytes, runFile, policies, error)
        || !readCount(shardObject, bytes, runFile, {"shard", "count"}, 1, kMonteCarloMaxShards, shardCount, error)
        || !readCount(shardObject, bytes, runFile, {"shard", "index"}, 0, shardCount - 1, shardIndex, error))
        return failInvalid(error);
    header.shard.index = static_cast<int>(shardIndex);
    header.shard.count = static_cast<int>(shardCount);
    header.runs = runs;
    header.steps = steps;
    header.policies = std::move(policies);
    return true;
}

bool MonteCarloMerger::joinStudy(const ShardHeader &header)
{
    const QJsonObject &run = header.run;
    const std::string &name = header.name;
    const std::string &runFile = header.runFile;
    const std::int64_t runs = header.runs;
    const std::int64_t steps = header.steps;
    const std::vector<std::string> &policies = header.policies;
    const MonteCarloShard &shard = header.shard;
    const QJsonObject scenarioObject = run.value(QStringLiteral("scenario")).toObject();
    const std::string scenarioJson = compactJson(scenarioObject);
    const std::string programVersion = run.value(QStringLiteral("program_version")).toString().toStdString();
    const std::int64_t seed = run.value(QStringLiteral("seed")).toInteger(-1);

    if (!m_started) {
        const ScenarioLoadResult loaded = parseScenario(QJsonDocument(scenarioObject).toJson(), runFile, policyNames());
        if (!loaded.ok())
            return fail(loaded.errors.empty() ? runFile + ": invalid scenario" : loaded.errors.front().message);
        if (loaded.scenario->time.steps() != steps)
            return fail(runFile + ": steps does not match the scenario's duration");
        if (static_cast<std::uint64_t>(seed) != loaded.scenario->seed)
            return fail(runFile + ": seed does not match the scenario's");
        // The shape only: the vectors sized by it are allocated in finish() (see m_runRows).
        m_data.runs = runs;
        m_data.steps = static_cast<int>(steps);
        m_data.policies = policies;
        m_data.targets.clear();
        for (const Target &t : loaded.scenario->targets)
            m_data.targets.push_back(t.name);
        m_provenance.scenario = *loaded.scenario;
        m_provenance.policies = policies;
        m_provenance.runs = runs;
        m_scenarioJson = scenarioJson;
        m_programVersion = programVersion;
        m_firstPath = name;
        m_shardCount = shard.count;
        m_started = true;
    } else {
        const std::string differs = name + ": not from the same study as " + m_firstPath + ": ";
        if (scenarioJson != m_scenarioJson)
            return fail(differs + "the scenario differs");
        if (static_cast<std::uint64_t>(seed) != m_provenance.scenario.seed)
            return fail(differs + "seed " + std::to_string(seed) + ", not " + std::to_string(m_provenance.scenario.seed));
        if (runs != m_data.runs)
            return fail(differs + std::to_string(runs) + " runs, not " + std::to_string(m_data.runs));
        if (policies != m_data.policies)
            return fail(differs + "policies " + joined(policies) + ", not " + joined(m_data.policies));
        if (shard.count != m_shardCount)
            return fail(differs + "shard count " + std::to_string(shard.count) + ", not " + std::to_string(m_shardCount));
        if (programVersion != m_programVersion)
            return fail(differs + "program version " + programVersion + ", not " + m_programVersion);
    }
    return true;
}

bool MonteCarloMerger::checkBlocks(const ShardHeader &header, const std::vector<int> &blocks,
                                   const std::string &shardName)
{
    const std::string &runFile = header.runFile;
    const QJsonArray listedBlocks = header.run.value(QStringLiteral("blocks")).toArray();
    bool sameBlocks = listedBlocks.size() == static_cast<qsizetype>(blocks.size());
    for (qsizetype i = 0; sameBlocks && i < listedBlocks.size(); ++i)
        sameBlocks = listedBlocks.at(i).toInt(-1) == blocks[static_cast<std::size_t>(i)];
    if (!sameBlocks)
        return fail(runFile + ": the blocks listed are not those of shard " + shardName);

    const int P = m_data.policyCount();
    const int T = m_data.targetCount();
    const int K = m_data.steps;

    // blocks.csv must hold one row per block, policy, target and step: counted now (finish()
    // reads it), so that finish() allocates the P x T x K sums only when the files hold them.
    const QString blocksPath = header.folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kBlocksFile);
    std::int64_t blockRows = 0;
    std::string error;
    if (!countRecords(blocksPath, MonteCarloFiles::kBlocksHeader, blockRows, error))
        return fail(error);
    const std::int64_t expectedBlockRows = static_cast<std::int64_t>(blocks.size()) * P * T * K;
    if (blockRows != expectedBlockRows) // like a truncated file: exit 1, as before
        return fail(blocksPath.toStdString() + ": " + std::to_string(blockRows) + " rows, but " +
                    keyWhere(runFile, header.bytes, {"blocks"}) + " lists " + std::to_string(blocks.size()) +
                    " blocks of " + std::to_string(P) + " policies x " + std::to_string(T) + " targets x " +
                    std::to_string(K) + " steps (" + std::to_string(expectedBlockRows) + " rows)");
    return true;
}

bool MonteCarloMerger::readRunRows(const ShardHeader &header, const std::vector<int> &blocks, std::vector<RunRow> &rows)
{
    const int P = m_data.policyCount();
    const int T = m_data.targetCount();
    std::string error;
    // runs.csv: run-major (the shard's runs ascending), then policy, target. The rows are kept as
    // read (one per row actually present) until finish().
    const QString runsPath = header.folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kRunsFile);
    CsvReader reader;
    if (!openShardFile(reader, runsPath, MonteCarloFiles::kRunsHeader, error))
        return fail(error);
    std::vector<std::string> f;
    for (int b : blocks)
        for (std::int64_t r = monteCarloBlockBegin(b); r < monteCarloBlockEnd(b, header.runs); ++r)
            for (int p = 0; p < P; ++p)
                for (int t = 0; t < T; ++t) {
                    if (!nextShardRow(reader, f, error))
                        return fail(error);
                    long long runRead = 0, diverged = 0;
                    if (!parseExact(f[0], runRead) || runRead != r || f[1] != m_data.policies[p]
                        || f[2] != m_data.targets[t])
                        return fail(reader.where() + "expected run " + std::to_string(r) + ", policy "
                                    + m_data.policies[p] + ", target " + m_data.targets[t]);
                    RunRow row;
                    MonteCarloRunValues &v = row.values;
                    if (!parseExact(f[3], v.positionMeanSquare) || !parseExact(f[4], v.velocityMeanSquare)
                        || !parseExact(f[5], v.meanNees) || !parseExact(f[6], diverged) || (diverged != 0 && diverged != 1)
                        || !parseExact(f[7], row.computeUs))
                        return failInvalid(reader.where() + "not a number where one is expected");
                    const double values[] = {v.positionMeanSquare, v.velocityMeanSquare, v.meanNees, row.computeUs};
                    if (const std::string impossible = impossibleValue(kRunsColumns, values, f); !impossible.empty())
                        return failInvalid(reader.where() + impossible);
                    v.diverged = diverged != 0;
                    rows.push_back(row);
                }
    if (!atShardFileEnd(reader, error))
        return fail(error);

    return true;
}

bool MonteCarloMerger::finish()
{
    if (m_failed)
        return false;
    if (!m_started)
        return fail("no shard folder given");
    if (!checkEveryShardGiven())
        return false;
    placeRunRows();
    if (!addBlocksInOrder())
        return false;
    if (!m_data.complete())
        return fail("the shards do not hold every block of the study");
    recordMergedProvenance();
    return true;
}

bool MonteCarloMerger::checkEveryShardGiven()
{
    std::string missing;
    int missingCount = 0;
    for (int i = 0; i < m_shardCount; ++i)
        if (!m_shardPaths.count(i) && ++missingCount <= 20)
            missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(m_shardCount);
    if (missingCount > 20)
        missing += " and " + std::to_string(missingCount - 20) + " more";
    if (!missing.empty())
        return fail("missing shard " + missing + " of the study of " + m_firstPath + " (give every shard folder)");
    return true;
}

void MonteCarloMerger::placeRunRows()
{
    // Every shard's files hold the rows of its blocks: now the study's vectors may be allocated,
    // and the runs.csv rows put in place (each shard's freed as soon as it is in).
    const int P = m_data.policyCount();
    const int T = m_data.targetCount();
    const int K = m_data.steps;
    const std::vector<std::string> policies = m_data.policies;
    const std::vector<std::string> targets = m_data.targets;
    m_data.reset(m_data.runs, K, policies, targets);
    for (auto &[index, rows] : m_runRows) {
        std::size_t next = 0;
        for (int b : monteCarloShardBlocks(m_data.runs, MonteCarloShard{index, m_shardCount}))
            for (std::int64_t r = monteCarloBlockBegin(b); r < monteCarloBlockEnd(b, m_data.runs); ++r)
                for (int p = 0; p < P; ++p)
                    for (int t = 0; t < T; ++t) {
                        const RunRow &row = rows[next++];
                        m_data.runValues[m_data.runIndex(p, t, r)] = row.values;
                        m_data.runComputeUs[static_cast<std::size_t>(p) * m_data.runs + r] = row.computeUs;
                    }
        std::vector<RunRow>().swap(rows);
    }
}

bool MonteCarloMerger::addBlocksInOrder()
{
    const int P = m_data.policyCount();
    const int T = m_data.targetCount();
    const int K = m_data.steps;
    // blocks.csv of every shard, side by side: block b is the next block of shard b mod N.
    const int N = m_shardCount;
    std::vector<CsvReader> readers(static_cast<std::size_t>(N));
    std::string error;
    for (int i = 0; i < N; ++i) {
        const QString path = qs(m_sources[i].path) + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kBlocksFile);
        if (!openShardFile(readers[i], path, MonteCarloFiles::kBlocksHeader, error))
            return fail(error);
    }
    std::vector<MonteCarloStepSums> sums(m_data.blockSize());
    std::vector<std::string> f;
    const int blockCount = monteCarloBlockCount(m_data.runs);
    for (int block = 0; block < blockCount; ++block) {
        CsvReader &reader = readers[static_cast<std::size_t>(block % N)];
        for (int p = 0; p < P; ++p)
            for (int t = 0; t < T; ++t)
                for (int k = 1; k <= K; ++k) {
                    if (!nextShardRow(reader, f, error))
                        return fail(error);
                    long long blockRead = 0, stepRead = 0;
                    if (!parseExact(f[0], blockRead) || blockRead != block || f[1] != m_data.policies[p]
                        || f[2] != m_data.targets[t] || !parseExact(f[3], stepRead) || stepRead != k)
                        return fail(reader.where() + "expected block " + std::to_string(block) + ", policy "
                                    + m_data.policies[p] + ", target " + m_data.targets[t] + ", step " + std::to_string(k));
                    MonteCarloStepSums &s = sums[m_data.sumIndex(p, t, k)];
                    if (!parseExact(f[4], s.positionSquared) || !parseExact(f[5], s.velocitySquared)
                        || !parseExact(f[6], s.nees) || !parseExact(f[7], s.pcrlbSquared))
                        return failInvalid(reader.where() + "not a number where one is expected");
                    const double values[] = {s.positionSquared, s.velocitySquared, s.nees, s.pcrlbSquared};
                    if (const std::string impossible = impossibleValue(kBlocksColumns, values, f); !impossible.empty())
                        return failInvalid(reader.where() + impossible);
                }
        if (!m_data.addBlock(block, sums))
            return fail("internal error: block " + std::to_string(block) + " out of order");
    }
    for (CsvReader &reader : readers)
        if (!atShardFileEnd(reader, error))
            return fail(error);
    return true;
}

void MonteCarloMerger::recordMergedProvenance()
{
    const int blockCount = monteCarloBlockCount(m_data.runs);
    m_data.blocks.clear();
    for (int b = 0; b < blockCount; ++b)
        m_data.blocks.push_back(b);
    m_provenance.mergedFrom.clear();
    for (const auto &[index, source] : m_sources)
        m_provenance.mergedFrom.push_back(source);
    m_provenance.threads = 0;
    for (const MonteCarloProvenance::Source &s : m_provenance.mergedFrom)
        m_provenance.threads = std::max(m_provenance.threads, s.threads);
    m_provenance.shard = MonteCarloShard{};
}

} // namespace msts
