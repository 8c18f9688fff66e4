#include "output/MonteCarloMerge.h"

#include "model/QtStrings.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

namespace msts {
namespace {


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

// ---------------------------------------------------------------------------------------------
// What a genuine shard can hold (issue 8, point 7): merge allocates by the counts in run.json, so
// each is checked against sane bounds and, before anything sized by it is allocated, against the
// rows the shard's files hold.

// The line of a key of run.json, given by its path from the top ({"runs"}, {"shard", "count"}),
// or 0; for messages. In JSON a key is a string followed by ':'.
int keyLine(const QByteArray &text, const std::vector<std::string_view> &path)
{
    std::vector<std::string> keys; // the last key seen at each depth
    int line = 1;
    std::size_t depth = 0;
    const qsizetype n = text.size();
    for (qsizetype i = 0; i < n; ++i) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
        } else if (c == '{' || c == '[') {
            ++depth;
        } else if ((c == '}' || c == ']') && depth > 0) {
            --depth;
        } else if (c == '"') {
            const qsizetype start = i + 1;
            for (++i; i < n && text[i] != '"'; ++i)
                if (text[i] == '\\')
                    ++i;
            qsizetype j = i + 1;
            while (j < n && (text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n'))
                ++j;
            if (j >= n || text[j] != ':' || depth == 0)
                continue;
            keys.resize(depth);
            keys[depth - 1] = text.mid(start, i - start).toStdString();
            if (depth == path.size() && std::equal(keys.begin(), keys.end(), path.begin()))
                return line;
        }
    }
    return 0;
}

// "FILE:LINE" of a key of run.json ("FILE" when the key is absent).
std::string keyWhere(const std::string &file, const QByteArray &text, const std::vector<std::string_view> &path)
{
    const int line = keyLine(text, path);
    return line > 0 ? file + ":" + std::to_string(line) : file;
}

std::string describeJson(const QJsonValue &v)
{
    switch (v.type()) {
    case QJsonValue::Null: return "null";
    case QJsonValue::Bool: return v.toBool() ? "true" : "false";
    case QJsonValue::Double: {
        if (v.toDouble() == std::trunc(v.toDouble()) && std::abs(v.toDouble()) < 1e15)
            return std::to_string(static_cast<long long>(v.toDouble())); // 100000000, not 1e+08
        char buf[64];
        const auto end = std::to_chars(buf, buf + sizeof buf, v.toDouble()).ptr;
        return std::string(buf, end);
    }
    case QJsonValue::String: {
        const std::string text = v.toString().left(40).toStdString();
        return "\"" + text + (v.toString().size() > 40 ? "...\"" : "\"");
    }
    case QJsonValue::Array: return "an array";
    case QJsonValue::Object: return "an object";
    case QJsonValue::Undefined: break;
    }
    return "nothing";
}

// A count of run.json: a JSON integer in [lo, hi], else an error naming the file, the key's line,
// the key and the value.
bool readCount(const QJsonObject &object, const QByteArray &text, const std::string &file,
               const std::vector<std::string_view> &path, std::int64_t lo, std::int64_t hi, std::int64_t &out,
               std::string &error)
{
    const QJsonValue v = object.value(QLatin1StringView(path.back().data(), static_cast<qsizetype>(path.back().size())));
    const double d = v.toDouble();
    if (!v.isDouble() || !std::isfinite(d) || d != std::trunc(d) || d < static_cast<double>(lo)
        || d > static_cast<double>(hi)) {
        std::string name;
        for (const std::string_view key : path) {
            if (!name.empty())
                name += '.';
            name += key;
        }
        error = keyWhere(file, text, path) + ": " + name + ": must be an integer from " + std::to_string(lo) + " to "
                + std::to_string(hi) + " (got " + describeJson(v) + ")";
        return false;
    }
    out = static_cast<std::int64_t>(d);
    return true;
}

// policies of run.json: 1 or more distinct registered names (so at most as many as are registered).
bool readPolicies(const QJsonObject &run, const QByteArray &text, const std::string &file,
                  std::vector<std::string> &out, std::string &error)
{
    const QJsonValue v = run.value(QStringLiteral("policies"));
    const std::vector<std::string> &known = policyNames();
    const QJsonArray list = v.toArray();
    bool ok = v.isArray() && !list.isEmpty() && static_cast<std::size_t>(list.size()) <= known.size();
    out.clear();
    for (qsizetype i = 0; ok && i < list.size(); ++i) {
        const std::string name = list.at(i).toString().toStdString();
        ok = list.at(i).isString() && std::find(known.begin(), known.end(), name) != known.end()
             && std::find(out.begin(), out.end(), name) == out.end();
        out.push_back(name);
    }
    if (!ok)
        error = keyWhere(file, text, {"policies"}) + ": policies: must list 1 to " + std::to_string(known.size())
                + " distinct registered policy names (got " + (v.isArray() ? std::to_string(list.size()) + " entries"
                                                                          : describeJson(v)) + ")";
    return ok;
}

// The records of a shard file after its header, counted without keeping them; false with the
// reader's error if the file is malformed.
bool countRecords(const QString &path, const char *header, std::int64_t &count, std::string &error)
{
    CsvReader reader;
    if (!openShardFile(reader, path, header, error))
        return false;
    std::vector<std::string> fields;
    count = 0;
    while (reader.next(fields))
        ++count;
    if (!reader.error().empty()) {
        error = reader.error();
        return false;
    }
    return true;
}

// Which values a genuine shard can write (MonteCarloWriter.h). Every sum and mean in blocks.csv
// and runs.csv is of terms that are never negative: squared errors, NEES (Ekf::nees is |L^-1 e|^2
// or, for a P that lost definiteness, a quotient by eigenvalues floored above 0) and
// [J^-1]_00 + [J^-1]_11 written as pcrlb_pos_m squared. Such a sum is >= 0, or +inf when a
// diverged run's error overflows, or nan when a diverged filter's arithmetic produced one
// (inf - inf); the writer records both exactly. So only a negative value (-inf included) is
// impossible there. compute_us_sum adds measured durations: always finite and >= 0.
bool possibleSum(double v) { return !(v < 0.0); }
bool possibleComputeTime(double v) { return std::isfinite(v) && v >= 0.0; }

struct ColumnRule {
    int field; // in the row
    const char *name;
    bool (*possible)(double);
    const char *rule;
};
constexpr const char *kSumRule = "must be >= 0, inf or nan (a sum or mean of squares or of NEES values)";
constexpr ColumnRule kBlocksColumns[4] = {{4, "sum_pos_err_sq_m2", possibleSum, kSumRule},
                                          {5, "sum_vel_err_sq_m2ps2", possibleSum, kSumRule},
                                          {6, "sum_nees", possibleSum, kSumRule},
                                          {7, "sum_pcrlb_pos_sq_m2", possibleSum, kSumRule}};
constexpr ColumnRule kRunsColumns[4] = {{3, "pos_mse_m2", possibleSum, kSumRule},
                                        {4, "vel_mse_m2ps2", possibleSum, kSumRule},
                                        {5, "mean_nees", possibleSum, kSumRule},
                                        {7, "compute_us_sum", possibleComputeTime, "must be a finite number >= 0"}};

// "COLUMN: RULE (got TEXT)" for the first value of a row no shard writes, else empty.
std::string impossibleValue(const ColumnRule (&rules)[4], const double (&values)[4], const std::vector<std::string> &fields)
{
    for (int c = 0; c < 4; ++c)
        if (!rules[c].possible(values[c]))
            return std::string(rules[c].name) + ": " + rules[c].rule + " (got " + fields[rules[c].field] + ")";
    return {};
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
    const QString folder = QDir::cleanPath(QFileInfo(qs(dir)).absoluteFilePath());
    const std::string name = dir;
    if (!QFileInfo(folder).isDir())
        return fail(name + ": not a folder");
    const QString runPath = folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kRunFile);
    const std::string runFile = runPath.toStdString();
    QByteArray bytes;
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
    const QJsonObject run = document.object();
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
    MonteCarloShard shard;
    shard.index = static_cast<int>(shardIndex);
    shard.count = static_cast<int>(shardCount);

    const QJsonObject scenarioObject = run.value(QStringLiteral("scenario")).toObject();
    const std::string scenarioJson = compactJson(scenarioObject);
    const std::string programVersion = run.value(QStringLiteral("program_version")).toString().toStdString();
    const std::int64_t seed = run.value(QStringLiteral("seed")).toInteger(-1);

    if (!m_started) {
        const ScenarioLoadResult loaded = parseScenario(QJsonDocument(scenarioObject).toJson(), runFile);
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
    const std::string shardName = std::to_string(shard.index) + "/" + std::to_string(shard.count);
    if (const auto given = m_shardPaths.find(shard.index); given != m_shardPaths.end())
        return fail(name + ": shard " + shardName + " was already given (" + given->second + ")");

    const std::vector<int> blocks = monteCarloShardBlocks(runs, shard); // runs <= kMonteCarloMaxRuns
    const QJsonArray listedBlocks = run.value(QStringLiteral("blocks")).toArray();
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
    const QString blocksPath = folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kBlocksFile);
    std::int64_t blockRows = 0;
    if (!countRecords(blocksPath, MonteCarloFiles::kBlocksHeader, blockRows, error))
        return fail(error);
    const std::int64_t expectedBlockRows = static_cast<std::int64_t>(blocks.size()) * P * T * K;
    if (blockRows != expectedBlockRows) // like a truncated file: exit 1, as before
        return fail(blocksPath.toStdString() + ": " + std::to_string(blockRows) + " rows, but "
                           + keyWhere(runFile, bytes, {"blocks"}) + " lists " + std::to_string(blocks.size())
                           + " blocks of " + std::to_string(P) + " policies x " + std::to_string(T) + " targets x "
                           + std::to_string(K) + " steps (" + std::to_string(expectedBlockRows) + " rows)");

    // runs.csv: run-major (the shard's runs ascending), then policy, target. The rows are kept as
    // read (one per row actually present) until finish().
    const QString runsPath = folder + QLatin1Char('/') + QLatin1String(MonteCarloFiles::kRunsFile);
    CsvReader reader;
    if (!openShardFile(reader, runsPath, MonteCarloFiles::kRunsHeader, error))
        return fail(error);
    std::vector<RunRow> rows;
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

    m_shardPaths[shard.index] = name;
    m_runRows[shard.index] = std::move(rows);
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
    int missingCount = 0;
    for (int i = 0; i < m_shardCount; ++i)
        if (!m_shardPaths.count(i) && ++missingCount <= 20)
            missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(m_shardCount);
    if (missingCount > 20)
        missing += " and " + std::to_string(missingCount - 20) + " more";
    if (!missing.empty())
        return fail("missing shard " + missing + " of the study of " + m_firstPath + " (give every shard folder)");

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
    if (!m_data.complete())
        return fail("the shards do not hold every block of the study");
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
    return true;
}

} // namespace msts
