#include "output/MonteCarloMerge.h"

#include "scenario/ScenarioIo.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <charconv>

namespace msts {
namespace {

QString qs(const std::string &s) { return QString::fromStdString(s); }

// An RFC 4180 reader that streams a file: `\n` record ends (a `\r\n` is accepted too), quoted
// fields with doubled quotes.
class CsvReader {
public:
    bool open(const QString &path, std::string &error)
    {
        m_path = path.toStdString();
        m_file.setFileName(path);
        if (!m_file.open(QIODevice::ReadOnly)) {
            error = QStringLiteral("%1: cannot read: %2").arg(path, m_file.errorString()).toStdString();
            return false;
        }
        return true;
    }

    // The next record; false at the end or on malformed text (then error() is set).
    bool next(std::vector<std::string> &fields)
    {
        fields.clear();
        char c = 0;
        if (!get(c))
            return false;
        m_recordLine = m_line;
        std::string field;
        bool quoted = false;
        bool wasQuoted = false;
        do {
            if (quoted) {
                if (c == '"') {
                    if (peek() == '"') {
                        field += '"';
                        get(c);
                    } else {
                        quoted = false;
                    }
                } else {
                    if (c == '\n')
                        ++m_line;
                    field += c;
                }
                continue;
            }
            if (c == '"' && field.empty() && !wasQuoted) {
                quoted = wasQuoted = true;
            } else if (c == ',') {
                fields.push_back(std::move(field));
                field.clear();
                wasQuoted = false;
            } else if (c == '\n' || (c == '\r' && peek() == '\n')) {
                if (c == '\r')
                    get(c);
                ++m_line;
                fields.push_back(std::move(field));
                return true;
            } else if (wasQuoted) {
                m_error = where() + "text after a closing quote";
                return false;
            } else {
                field += c;
            }
        } while (get(c));
        if (quoted) {
            m_error = where() + "unterminated quoted field";
            return false;
        }
        fields.push_back(std::move(field)); // a last record without a line end
        return true;
    }

    // "FILE:LINE: " of the record last read.
    std::string where() const { return m_path + ":" + std::to_string(m_recordLine) + ": "; }
    const std::string &error() const { return m_error; }

private:
    bool fill()
    {
        if (m_pos < m_buffer.size())
            return true;
        m_buffer = m_file.read(1 << 20);
        m_pos = 0;
        return !m_buffer.isEmpty();
    }
    bool get(char &c)
    {
        if (!fill())
            return false;
        c = m_buffer[m_pos++];
        return true;
    }
    int peek()
    {
        return fill() ? static_cast<unsigned char>(m_buffer[m_pos]) : -1;
    }

    std::string m_path;
    QFile m_file;
    QByteArray m_buffer;
    qsizetype m_pos = 0;
    int m_line = 1;
    int m_recordLine = 1;
    std::string m_error;
};

bool parseExact(const std::string &text, double &value)
{
    const char *end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    return !text.empty() && result.ec == std::errc{} && result.ptr == end;
}

bool parseExact(const std::string &text, long long &value)
{
    const char *end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    return !text.empty() && result.ec == std::errc{} && result.ptr == end;
}

std::string compactJson(const QJsonObject &object)
{
    return QJsonDocument(object).toJson(QJsonDocument::Compact).toStdString();
}

std::vector<std::string> stringList(const QJsonValue &value)
{
    std::vector<std::string> out;
    for (const QJsonValue &v : value.toArray())
        out.push_back(v.toString().toStdString());
    return out;
}

std::string joined(const std::vector<std::string> &values)
{
    std::string out;
    for (const std::string &v : values)
        out += (out.empty() ? "" : ",") + v;
    return out;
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

// Opens a shard file and checks its header.
bool openShardFile(CsvReader &reader, const QString &path, const char *header, std::string &error)
{
    if (!reader.open(path, error))
        return false;
    std::vector<std::string> fields;
    std::string expected = header;
    expected.pop_back(); // the '\n'
    if (!reader.next(fields) || joined(fields) != expected) {
        error = path.toStdString() + ":1: expected the header " + expected;
        return false;
    }
    return true;
}

// The next row of a shard file, which must exist and have 8 fields.
bool nextShardRow(CsvReader &reader, std::vector<std::string> &fields, std::string &error)
{
    if (!reader.next(fields)) {
        error = reader.error().empty() ? reader.where() + "the file ends early (it is truncated)" : reader.error();
        return false;
    }
    if (fields.size() != 8) {
        error = reader.where() + "expected 8 fields, got " + std::to_string(fields.size());
        return false;
    }
    return true;
}

// After the last expected row: nothing more.
bool atShardFileEnd(CsvReader &reader, std::string &error)
{
    std::vector<std::string> fields;
    if (reader.next(fields)) {
        error = reader.where() + "more rows than the shard's blocks hold";
        return false;
    }
    if (!reader.error().empty()) {
        error = reader.error();
        return false;
    }
    return true;
}

} // namespace

bool MonteCarloMerger::fail(const std::string &message)
{
    m_error = message;
    m_failed = true;
    return false;
}

bool MonteCarloMerger::add(const std::string &dir)
{
    if (m_failed)
        return false;
    const QString folder = QDir::cleanPath(QFileInfo(qs(dir)).absoluteFilePath());
    const std::string name = dir;
    if (!QFileInfo(folder).isDir())
        return fail(name + ": not a folder");
    const QString runPath = folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kRunFile);
    QByteArray bytes;
    std::string error;
    if (!readFile(runPath, bytes, error))
        return fail(name + ": not a Monte Carlo shard folder (" + error + ")");
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(bytes, &parseError);
    if (!document.isObject())
        return fail(runPath.toStdString() + ": not valid JSON: " + parseError.errorString().toStdString());
    const QJsonObject run = document.object();
    const std::string format = run.value(QStringLiteral("format")).toString().toStdString();
    if (format != MonteCarloFiles::kShardFormat) {
        if (format == MonteCarloFiles::kStudyFormat)
            return fail(name + ": a finished study, not a shard folder (run msts montecarlo with --shard I/N)");
        return fail(name + ": not a Monte Carlo shard folder (run.json format '" + format + "', expected '"
                    + MonteCarloFiles::kShardFormat + "')");
    }
    if (run.value(QStringLiteral("version")).toInt() != 1)
        return fail(runPath.toStdString() + ": unsupported version");
    if (run.value(QStringLiteral("block_runs")).toInt() != kMonteCarloBlockRuns)
        return fail(runPath.toStdString() + ": block_runs is not " + std::to_string(kMonteCarloBlockRuns));

    const QJsonObject scenarioObject = run.value(QStringLiteral("scenario")).toObject();
    const std::string scenarioJson = compactJson(scenarioObject);
    const std::string programVersion = run.value(QStringLiteral("program_version")).toString().toStdString();
    const std::int64_t seed = run.value(QStringLiteral("seed")).toInteger(-1);
    const std::int64_t runs = run.value(QStringLiteral("runs")).toInteger(0);
    const int steps = run.value(QStringLiteral("steps")).toInt(0);
    const std::vector<std::string> policies = stringList(run.value(QStringLiteral("policies")));
    const QJsonObject shardObject = run.value(QStringLiteral("shard")).toObject();
    MonteCarloShard shard;
    shard.index = shardObject.value(QStringLiteral("index")).toInt(-1);
    shard.count = shardObject.value(QStringLiteral("count")).toInt(0);
    if (runs < 1 || steps < 1 || policies.empty() || shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
        return fail(runPath.toStdString() + ": incomplete shard description (runs, steps, policies, shard)");

    if (!m_started) {
        const ScenarioLoadResult loaded = parseScenario(QJsonDocument(scenarioObject).toJson(), runPath.toStdString());
        if (!loaded.ok())
            return fail(loaded.errors.empty() ? runPath.toStdString() + ": invalid scenario" : loaded.errors.front().message);
        if (loaded.scenario->time.steps() != steps)
            return fail(runPath.toStdString() + ": steps does not match the scenario's duration");
        if (static_cast<std::uint64_t>(seed) != loaded.scenario->seed)
            return fail(runPath.toStdString() + ": seed does not match the scenario's");
        std::vector<std::string> targets;
        for (const Target &t : loaded.scenario->targets)
            targets.push_back(t.name);
        m_data.reset(runs, steps, policies, targets);
        m_provenance.scenario = *loaded.scenario;
        m_provenance.policies = policies;
        m_provenance.runs = runs;
        m_scenarioJson = scenarioJson;
        m_programVersion = programVersion;
        m_firstPath = name;
        m_shardPaths.assign(shard.count, std::string());
        m_sources.assign(shard.count, MonteCarloProvenance::Source{});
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
        if (shard.count != static_cast<int>(m_shardPaths.size()))
            return fail(differs + "shard count " + std::to_string(shard.count) + ", not "
                        + std::to_string(m_shardPaths.size()));
        if (programVersion != m_programVersion)
            return fail(differs + "program version " + programVersion + ", not " + m_programVersion);
    }
    const std::string shardName = std::to_string(shard.index) + "/" + std::to_string(shard.count);
    if (!m_shardPaths[shard.index].empty())
        return fail(name + ": shard " + shardName + " was already given (" + m_shardPaths[shard.index] + ")");
    m_shardPaths[shard.index] = name;

    const std::vector<int> blocks = monteCarloShardBlocks(runs, shard);
    std::vector<int> listed;
    for (const QJsonValue &b : run.value(QStringLiteral("blocks")).toArray())
        listed.push_back(b.toInt(-1));
    if (listed != blocks)
        return fail(runPath.toStdString() + ": the blocks listed are not those of shard " + shardName);

    const int P = m_data.policyCount();
    const int T = m_data.targetCount();

    // runs.csv: run-major (the shard's runs ascending), then policy, target
    const QString runsPath = folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kRunsFile);
    CsvReader reader;
    if (!openShardFile(reader, runsPath, MonteCarloFiles::kRunsHeader, error))
        return fail(error);
    std::vector<std::string> f;
    for (int b : blocks)
        for (std::int64_t r = monteCarloBlockBegin(b); r < monteCarloBlockEnd(b, runs); ++r)
            for (int p = 0; p < P; ++p)
                for (int t = 0; t < T; ++t) {
                    if (!nextShardRow(reader, f, error))
                        return fail(error);
                    long long runRead = 0, diverged = 0;
                    if (!parseExact(f[0], runRead) || runRead != r || f[1] != m_data.policies[p]
                        || f[2] != m_data.targets[t])
                        return fail(reader.where() + "expected run " + std::to_string(r) + ", policy "
                                    + m_data.policies[p] + ", target " + m_data.targets[t]);
                    MonteCarloRunValues &v = m_data.runValues[m_data.runIndex(p, t, r)];
                    double computeUs = 0.0;
                    if (!parseExact(f[3], v.positionMeanSquare) || !parseExact(f[4], v.velocityMeanSquare)
                        || !parseExact(f[5], v.meanNees) || !parseExact(f[6], diverged) || (diverged != 0 && diverged != 1)
                        || !parseExact(f[7], computeUs))
                        return fail(reader.where() + "not a number where one is expected");
                    v.diverged = diverged != 0;
                    m_data.runComputeUs[static_cast<std::size_t>(p) * runs + r] = computeUs;
                }
    if (!atShardFileEnd(reader, error))
        return fail(error);
    CsvReader blocksReader; // read in finish(), block by block with the other shards'
    if (!openShardFile(blocksReader, folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kBlocksFile),
                       MonteCarloFiles::kBlocksHeader, error))
        return fail(error);

    MonteCarloProvenance::Source &source = m_sources[shard.index];
    source.path = folder.toStdString();
    source.shardIndex = shard.index;
    source.threads = run.value(QStringLiteral("threads")).toInt();
    source.wallTimeS = run.value(QStringLiteral("wall_time_s")).toDouble();
    return true;
}

bool MonteCarloMerger::finish()
{
    if (m_failed)
        return false;
    if (!m_started)
        return fail("no shard folder given");
    std::string missing;
    for (std::size_t i = 0; i < m_shardPaths.size(); ++i)
        if (m_shardPaths[i].empty())
            missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(m_shardPaths.size());
    if (!missing.empty())
        return fail("missing shard " + missing + " of the study of " + m_firstPath + " (give every shard folder)");
    // blocks.csv of every shard, side by side: block b is the next block of shard b mod N.
    const int N = static_cast<int>(m_sources.size());
    const int P = m_data.policyCount();
    const int T = m_data.targetCount();
    const int K = m_data.steps;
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
                        return fail(reader.where() + "not a number where one is expected");
                }
        if (!m_data.addBlock(block, sums))
            return fail("internal error: block " + std::to_string(block) + " out of order");
    }
    for (CsvReader &reader : readers)
        if (!atShardFileEnd(reader, error))
            return fail(error);
    if (!m_data.complete())
        return fail("the shards do not hold every block of the study");
    m_data.blocks.clear();
    for (int b = 0; b < blockCount; ++b)
        m_data.blocks.push_back(b);
    m_provenance.mergedFrom = m_sources;
    m_provenance.threads = 0;
    for (const MonteCarloProvenance::Source &s : m_sources)
        m_provenance.threads = std::max(m_provenance.threads, s.threads);
    m_provenance.shard = MonteCarloShard{};
    return true;
}

} // namespace msts
