// The run folder against FORMATS.md "Run output" and "Determinism": exact headers, row counts and
// order, values equal to the StepRecords and round-tripping, RFC 4180 quoting, byte-identical
// reruns, and publication that leaves nothing behind on failure.
#include "OutputFiles.h"
#include "output/RunWriter.h"
#include "scenario/ScenarioIo.h"
#include "sim/Simulation.h"
#include "TestSupport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <charconv>
#include <cmath>
#include <limits>

using namespace msts;

namespace QTest {
template <>
inline char *toString(const std::string &text)
{
    return qstrdup(text.c_str());
}
} // namespace QTest

// Exact equality of doubles (QCOMPARE's is fuzzy): the shortest form must round-trip.
#define COMPARE_EXACT(actual, expected)                                                                     \
    do {                                                                                                   \
        const double a_ = (actual), e_ = (expected);                                                       \
        QVERIFY2(a_ == e_, qPrintable(QStringLiteral("%1 != %2").arg(a_, 0, 'g', 17).arg(e_, 0, 'g', 17))); \
    } while (false)

namespace {

using Table = std::vector<std::vector<std::string>>;

const char *const kTracksHeader =
    "step,time_s,target,true_x_m,true_y_m,true_vx_mps,true_vy_mps,est_x_m,est_y_m,est_vx_mps,est_vy_mps,"
    "cov_00,cov_01,cov_02,cov_03,cov_11,cov_12,cov_13,cov_22,cov_23,cov_33,pos_err_m,vel_err_mps,nees,pcrlb_pos_m";
const char *const kPlatformsHeader = "step,time_s,platform,kind,x_m,y_m,vx_mps,vy_mps,heading_deg";
const char *const kMeasurementsHeader =
    "step,time_s,target,transmitter,receiver,status,delay_s,doppler_hz,sigma_delay_s,sigma_doppler_hz,snr_db";
const char *const kDecisionsHeader = "step,time_s,policy,cost_kind,cost,compute_us";

using msts::test::readAll;

// A strict RFC 4180 reader: `\n` record ends (a `\r` outside quotes is an error), quoted fields
// with doubled quotes. Returns false on malformed text.
bool parseCsv(const QByteArray &bytes, Table &table)
{
    table.clear();
    const std::string text = bytes.toStdString();
    if (text.empty() || text.back() != '\n')
        return false;
    std::vector<std::string> record;
    std::string field;
    bool quoted = false;
    bool fieldWasQuoted = false;
    for (std::size_t k = 0; k < text.size(); ++k) {
        const char c = text[k];
        if (quoted) {
            if (c == '"') {
                if (k + 1 < text.size() && text[k + 1] == '"') {
                    field += '"';
                    ++k;
                } else {
                    quoted = false;
                }
            } else {
                field += c;
            }
            continue;
        }
        if (c == '"') {
            if (!field.empty() || fieldWasQuoted)
                return false; // a quote inside an unquoted field
            quoted = true;
            fieldWasQuoted = true;
        } else if (c == ',') {
            record.push_back(field);
            field.clear();
            fieldWasQuoted = false;
        } else if (c == '\n') {
            record.push_back(field);
            table.push_back(record);
            record.clear();
            field.clear();
            fieldWasQuoted = false;
        } else if (c == '\r') {
            return false;
        } else {
            if (fieldWasQuoted)
                return false; // text after a closing quote
            field += c;
        }
    }
    return !quoted && record.empty();
}

std::string join(const std::vector<std::string> &cells)
{
    std::string line;
    for (std::size_t k = 0; k < cells.size(); ++k)
        line += (k ? "," : "") + cells[k];
    return line;
}

// The number a cell holds; NaN when empty or not exactly a number.
double number(const std::string &cell)
{
    double value = std::numeric_limits<double>::quiet_NaN();
    const char *end = cell.data() + cell.size();
    const auto result = std::from_chars(cell.data(), end, value);
    if (cell.empty() || result.ec != std::errc{} || result.ptr != end)
        return std::numeric_limits<double>::quiet_NaN();
    return value;
}

// Two transmitters (one moving, named with quotes), two receivers (one named with a comma) and two
// targets, the second flying exactly on top of the moving transmitter so that its channels are
// excluded (d_t = 0, MODEL.md sec. 4).
Scenario richScenario(double durationS = 20.0)
{
    Scenario s = test::paperScenario();
    s.time.durationS = durationS;
    Transmitter mover;
    mover.name = "Tx \"2\"";
    mover.positionM = {0.0, -5000.0};
    mover.velocityMps = {10.0, 0.0};
    s.transmitters.push_back(mover);
    s.receivers[0].name = "UAV, 1";
    Target ghost;
    ghost.name = "Ghost";
    ghost.positionM = {0.0, -5000.0};
    ghost.speedMps = 10.0;
    ghost.headingDeg = 0.0;
    ghost.processNoise = Vec4::Zero();
    s.targets.push_back(ghost);
    return s;
}

struct WrittenRun {
    std::vector<StepRecord> records; // step 0..K
    RunCounters counters;
    Scenario scenario;               // as the simulation resolved it
};

bool writeRun(const Scenario &scenario, const QString &dir, WrittenRun *run = nullptr)
{
    Simulation sim(scenario);
    RunWriter writer(dir.toStdString());
    if (!writer.open(sim.scenario()))
        return false;
    if (run) {
        run->scenario = sim.scenario();
        run->records.push_back(sim.initialRecord());
    }
    if (!writer.writeStep(sim.initialRecord()))
        return false;
    while (!sim.finished()) {
        const StepRecord &r = sim.step();
        if (run)
            run->records.push_back(r);
        if (!writer.writeStep(r))
            return false;
    }
    RunInfo info;
    info.counters = sim.counters();
    info.wallTimeS = 0.25;
    if (run)
        run->counters = sim.counters();
    return writer.commit(info);
}

QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System, QDir::Name);
}

} // namespace

class TestRunWriter : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void headersAreTheFormats();
    void rowCountsAndOrder();
    void valuesEqualTheRecordsAndRoundTrip();
    void errorsRecomputeFromTheRowsOwnColumns();
    void namesAreQuotedWhenTheyNeedIt();
    void runJsonRecordsTheRun();
    void rerunsAreByteIdentical();
    void nonFiniteNumbersBecomeEmptyCells();
    void rowsAreStreamedBeforeTheCommit();
    void destroyedWithoutCommitLeavesNothing();
    void failedWriteLeavesNothing();
    void replacesAnEarlierRun();
    void refusesToReplaceAnUnrelatedFolder();

private:
    QTemporaryDir m_dir;
    QString m_runDir;
    WrittenRun m_run;
    Table m_tracks, m_platforms, m_measurements, m_decisions;
};

void TestRunWriter::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_runDir = m_dir.filePath(QStringLiteral("run"));
    QVERIFY(writeRun(richScenario(), m_runDir, &m_run));
    QVERIFY(parseCsv(readAll(m_runDir + "/tracks.csv"), m_tracks));
    QVERIFY(parseCsv(readAll(m_runDir + "/platforms.csv"), m_platforms));
    QVERIFY(parseCsv(readAll(m_runDir + "/measurements.csv"), m_measurements));
    QVERIFY(parseCsv(readAll(m_runDir + "/decisions.csv"), m_decisions));
    // Nothing but the run folder is left in the parent.
    QCOMPARE(entries(m_dir.path()), QStringList{QStringLiteral("run")});
    QCOMPARE(entries(m_runDir), QStringList({"decisions.csv", "measurements.csv", "platforms.csv", "run.json",
                                             "tracks.csv"}));
}

void TestRunWriter::headersAreTheFormats()
{
    QCOMPARE(QString::fromStdString(join(m_tracks.front())), QString::fromLatin1(kTracksHeader));
    QCOMPARE(QString::fromStdString(join(m_platforms.front())), QString::fromLatin1(kPlatformsHeader));
    QCOMPARE(QString::fromStdString(join(m_measurements.front())), QString::fromLatin1(kMeasurementsHeader));
    QCOMPARE(QString::fromStdString(join(m_decisions.front())), QString::fromLatin1(kDecisionsHeader));
    for (const Table *t : {&m_tracks, &m_platforms, &m_measurements, &m_decisions})
        for (const auto &row : *t)
            QCOMPARE(row.size(), t->front().size());
}

void TestRunWriter::rowCountsAndOrder()
{
    const Scenario &s = m_run.scenario;
    const std::size_t K = 20, T = s.targets.size(), M = s.transmitters.size(), N = s.receivers.size();
    QCOMPARE(m_run.records.size(), K + 1);
    QCOMPARE(m_tracks.size() - 1, (K + 1) * T);
    QCOMPARE(m_platforms.size() - 1, (K + 1) * (M + N));
    QCOMPARE(m_measurements.size() - 1, K * T * M * N);
    QCOMPARE(m_decisions.size() - 1, K);

    // Step, then target, then transmitter, then receiver, each in scenario order.
    std::size_t row = 1;
    for (std::size_t k = 0; k <= K; ++k)
        for (std::size_t t = 0; t < T; ++t, ++row) {
            QCOMPARE(m_tracks[row][0], std::to_string(k));
            QCOMPARE(m_tracks[row][2], s.targets[t].name);
        }
    row = 1;
    for (std::size_t k = 0; k <= K; ++k)
        for (std::size_t p = 0; p < M + N; ++p, ++row) {
            QCOMPARE(m_platforms[row][0], std::to_string(k));
            QCOMPARE(m_platforms[row][2], p < M ? s.transmitters[p].name : s.receivers[p - M].name);
            QCOMPARE(m_platforms[row][3], std::string(p < M ? "transmitter" : "receiver"));
        }
    row = 1;
    for (std::size_t k = 1; k <= K; ++k)
        for (std::size_t t = 0; t < T; ++t)
            for (std::size_t j = 0; j < M; ++j)
                for (std::size_t i = 0; i < N; ++i, ++row) {
                    QCOMPARE(m_measurements[row][0], std::to_string(k));
                    QCOMPARE(m_measurements[row][2], s.targets[t].name);
                    QCOMPARE(m_measurements[row][3], s.transmitters[j].name);
                    QCOMPARE(m_measurements[row][4], s.receivers[i].name);
                }
    for (std::size_t k = 1; k <= K; ++k) {
        QCOMPARE(m_decisions[k][0], std::to_string(k));
        QCOMPARE(m_decisions[k][2], s.policy.name);
    }
}

void TestRunWriter::valuesEqualTheRecordsAndRoundTrip()
{
    const Scenario &s = m_run.scenario;
    const std::size_t T = s.targets.size(), M = s.transmitters.size(), N = s.receivers.size();
    std::size_t trackRow = 1, platformRow = 1, measurementRow = 1;
    int excluded = 0;
    for (const StepRecord &r : m_run.records) {
        for (std::size_t t = 0; t < T; ++t, ++trackRow) {
            const auto &row = m_tracks[trackRow];
            const TrackRecord &tr = r.tracks[t];
            COMPARE_EXACT(number(row[1]), r.timeS);
            std::vector<double> expected;
            for (int c = 0; c < 4; ++c)
                expected.push_back(tr.truth[c]);
            for (int c = 0; c < 4; ++c)
                expected.push_back(tr.estimate[c]);
            for (int a = 0; a < 4; ++a)
                for (int b = a; b < 4; ++b)
                    expected.push_back(tr.covariance(a, b));
            for (double v : {tr.positionErrorM, tr.velocityErrorMps, tr.nees, tr.pcrlbPositionM})
                expected.push_back(v);
            for (std::size_t c = 0; c < expected.size(); ++c)
                COMPARE_EXACT(number(row[3 + c]), expected[c]); // exact: shortest form round-trips
        }
        for (std::size_t p = 0; p < M + N; ++p, ++platformRow) {
            const auto &row = m_platforms[platformRow];
            const PlatformRecord &pr = r.platforms[p];
            COMPARE_EXACT(number(row[4]), pr.positionM.x());
            COMPARE_EXACT(number(row[5]), pr.positionM.y());
            COMPARE_EXACT(number(row[6]), pr.velocityMps.x());
            COMPARE_EXACT(number(row[7]), pr.velocityMps.y());
            if (pr.headingDeg)
                COMPARE_EXACT(number(row[8]), *pr.headingDeg);
            else
                QCOMPARE(row[8], std::string());
        }
        if (r.step == 0)
            continue;
        for (std::size_t c = 0; c < T * M * N; ++c, ++measurementRow) {
            const auto &row = m_measurements[measurementRow];
            const MeasurementRecord &mr = r.measurements[c];
            if (!mr.ok) {
                ++excluded;
                QCOMPARE(row[5], std::string("excluded"));
                for (int cell = 6; cell <= 10; ++cell)
                    QCOMPARE(row[cell], std::string());
                continue;
            }
            QCOMPARE(row[5], std::string("ok"));
            COMPARE_EXACT(number(row[6]), mr.delayS);
            COMPARE_EXACT(number(row[7]), mr.dopplerHz);
            COMPARE_EXACT(number(row[8]), mr.sigmaDelayS);
            COMPARE_EXACT(number(row[9]), mr.sigmaDopplerHz);
            COMPARE_EXACT(number(row[10]), mr.snrDb);
        }
        const auto &decision = m_decisions[r.step];
        COMPARE_EXACT(number(decision[1]), r.timeS);
        if (r.costKind == CostKind::None) {
            QCOMPARE(decision[3], std::string());
            QCOMPARE(decision[4], std::string());
        } else {
            QCOMPARE(decision[3], std::string(costKindName(r.costKind)));
            COMPARE_EXACT(number(decision[4]), r.cost);
        }
        COMPARE_EXACT(number(decision[5]), r.computeUs);
    }
    // The ghost target sits on the moving transmitter: its channels with it are excluded.
    QVERIFY(excluded >= 20 * 2);
    // The still transmitter has no heading, the moving one flies east.
    QCOMPARE(m_platforms[1][8], std::string());
    COMPARE_EXACT(number(m_platforms[2][8]), 0.0);
}

void TestRunWriter::errorsRecomputeFromTheRowsOwnColumns()
{
    for (std::size_t row = 1; row < m_tracks.size(); ++row) {
        const auto &r = m_tracks[row];
        const double dx = number(r[7]) - number(r[3]), dy = number(r[8]) - number(r[4]);
        const double dvx = number(r[9]) - number(r[5]), dvy = number(r[10]) - number(r[6]);
        QVERIFY(std::abs(std::sqrt(dx * dx + dy * dy) - number(r[21])) <= 1e-9 * (1.0 + number(r[21])));
        QVERIFY(std::abs(std::sqrt(dvx * dvx + dvy * dvy) - number(r[22])) <= 1e-9 * (1.0 + number(r[22])));
    }
}

void TestRunWriter::namesAreQuotedWhenTheyNeedIt()
{
    const QByteArray platforms = readAll(m_runDir + "/platforms.csv");
    QVERIFY(platforms.contains("\n0,0,\"UAV, 1\",receiver,"));
    QVERIFY(platforms.contains("\n0,0,\"Tx \"\"2\"\"\",transmitter,"));
    QVERIFY(platforms.contains("\n0,0,UAV 2,receiver,")); // no quotes when not needed
    QVERIFY(readAll(m_runDir + "/measurements.csv").contains(",Target,\"Tx \"\"2\"\"\",\"UAV, 1\",ok,"));
    QVERIFY(!platforms.contains('\r'));
}

void TestRunWriter::runJsonRecordsTheRun()
{
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(readAll(m_runDir + "/run.json"), &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
    const QJsonObject run = doc.object();
    QCOMPARE(run["format"].toString(), QStringLiteral("msts-run"));
    QCOMPARE(run["version"].toInt(), 1);
    QCOMPARE(run["program"].toString(), QStringLiteral("msts"));
    QCOMPARE(run["program_version"].toString(), QStringLiteral(MSTS_VERSION));
    QCOMPARE(run["seed"].toInteger(), static_cast<qint64>(m_run.scenario.seed));
    QCOMPARE(run["run_index"].toInteger(), qint64(0));
    QCOMPARE(run["policy"].toString(), QString::fromStdString(m_run.scenario.policy.name));
    QCOMPARE(run["steps"].toInt(), 20);
    QCOMPARE(run["wall_time_s"].toDouble(), 0.25);
    QCOMPARE(run["scenario"].toObject(), scenarioToJson(m_run.scenario));
    const QJsonObject counters = run["counters"].toObject();
    QCOMPARE(counters["excluded_channels"].toInteger(), qint64(m_run.counters.excludedChannels));
    QVERIFY(m_run.counters.excludedChannels > 0);
    QCOMPARE(counters["prior_fallbacks"].toInteger(), qint64(m_run.counters.priorFallbacks));
    QCOMPARE(counters["rejected_updates"].toInteger(), qint64(m_run.counters.rejectedUpdates));
    QCOMPARE(counters["invalid_headings"].toInteger(), qint64(m_run.counters.invalidHeadings));
    QCOMPARE(counters["nonfinite_cells"].toInteger(), qint64(0));
    QVERIFY(counters["nonfinite_by_column"].isObject());
    QVERIFY(counters["nonfinite_by_column"].toObject().isEmpty());
    const QJsonArray targets = run["targets"].toArray();
    QCOMPARE(targets.size(), 2);
    QCOMPARE(targets[0].toObject()["name"].toString(), QStringLiteral("Target"));
    QCOMPARE(targets[1].toObject()["name"].toString(), QStringLiteral("Ghost"));
    QVERIFY(targets[0].toObject()["diverged"].isBool());
    QCOMPARE(targets[0].toObject()["diverged"].toBool(), m_run.counters.diverged[0] != 0);
}

void TestRunWriter::rerunsAreByteIdentical()
{
    const QString again = m_dir.filePath(QStringLiteral("again"));
    QVERIFY(writeRun(richScenario(), again));
    for (const char *file : {"tracks.csv", "platforms.csv", "measurements.csv"})
        QVERIFY2(readAll(m_runDir + '/' + file) == readAll(again + '/' + file), file);
    // decisions.csv: identical except compute_us, the last column.
    Table first, second;
    QVERIFY(parseCsv(readAll(again + "/decisions.csv"), second));
    first = m_decisions;
    QCOMPARE(first.size(), second.size());
    for (std::size_t row = 0; row < first.size(); ++row) {
        first[row].pop_back();
        second[row].pop_back();
        QCOMPARE(join(first[row]), join(second[row]));
    }
    // run.json: identical except the wall time.
    QJsonObject a = QJsonDocument::fromJson(readAll(m_runDir + "/run.json")).object();
    QJsonObject b = QJsonDocument::fromJson(readAll(again + "/run.json")).object();
    a.remove("wall_time_s");
    b.remove("wall_time_s");
    QCOMPARE(a, b);
    QVERIFY(QDir(again).removeRecursively());
}

void TestRunWriter::nonFiniteNumbersBecomeEmptyCells()
{
    const Scenario s = test::paperScenario();
    const QString dir = m_dir.filePath(QStringLiteral("nonfinite"));
    StepRecord record;
    record.step = 1;
    record.timeS = 1.0;
    TrackRecord track;
    track.estimate[0] = std::numeric_limits<double>::quiet_NaN();
    track.nees = std::numeric_limits<double>::infinity();
    record.tracks = {track};
    record.platforms.resize(3);
    record.platforms[0].headingDeg = -std::numeric_limits<double>::infinity();
    record.platforms[1].headingDeg = 90.0;
    record.platforms[2].headingDeg = 0.0;
    record.measurements.resize(2);
    record.measurements[0].ok = true;
    record.measurements[0].snrDb = std::numeric_limits<double>::quiet_NaN();
    record.costKind = CostKind::LogDet;
    record.cost = std::numeric_limits<double>::quiet_NaN();
    {
        RunWriter writer(dir.toStdString());
        QVERIFY(writer.open(s));
        QVERIFY(writer.writeStep(record));
        QCOMPARE(writer.nonFiniteCells(), std::int64_t(5));
        RunInfo info;
        info.counters.diverged = {0};
        QVERIFY(writer.commit(info));
    }
    for (const char *file : {"tracks.csv", "platforms.csv", "measurements.csv", "decisions.csv"}) {
        const QByteArray text = readAll(dir + '/' + file).toLower();
        QVERIFY2(!text.contains("nan") && !text.contains("inf"), file);
    }
    Table tracks, platforms, measurements, decisions;
    QVERIFY(parseCsv(readAll(dir + "/tracks.csv"), tracks));
    QCOMPARE(tracks[1][7], std::string());
    QCOMPARE(tracks[1][23], std::string());
    QVERIFY(parseCsv(readAll(dir + "/platforms.csv"), platforms));
    QCOMPARE(platforms[1][8], std::string());
    QCOMPARE(platforms[2][8], std::string("90"));
    QVERIFY(parseCsv(readAll(dir + "/measurements.csv"), measurements));
    QCOMPARE(measurements[1][5], std::string("ok"));
    QCOMPARE(measurements[1][10], std::string());
    QCOMPARE(measurements[2][5], std::string("excluded"));
    QVERIFY(parseCsv(readAll(dir + "/decisions.csv"), decisions));
    QCOMPARE(decisions[1][3], std::string("logdet"));
    QCOMPARE(decisions[1][4], std::string());
    const QJsonObject run = QJsonDocument::fromJson(readAll(dir + "/run.json")).object();
    QCOMPARE(run["counters"].toObject()["nonfinite_cells"].toInteger(), qint64(5));
    // By column, named FILE.COLUMN, only the columns that lost a value.
    const QJsonObject expected{{"tracks.est_x_m", 1},     {"tracks.nees", 1},    {"platforms.heading_deg", 1},
                               {"measurements.snr_db", 1}, {"decisions.cost", 1}};
    QCOMPARE(run["counters"].toObject()["nonfinite_by_column"].toObject(), expected);
}

void TestRunWriter::rowsAreStreamedBeforeTheCommit()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    Scenario s = test::paperScenario();
    s.time.durationS = 3000.0;
    Simulation sim(s);
    RunWriter writer(parent.filePath(QStringLiteral("long")).toStdString());
    QVERIFY(writer.open(sim.scenario()));
    QVERIFY(writer.writeStep(sim.initialRecord()));
    while (!sim.finished())
        QVERIFY(writer.writeStep(sim.step()));
    // Before the commit: only the temporary folder, whose files already hold most of the rows.
    const QStringList before = entries(parent.path());
    QCOMPARE(before.size(), 1);
    QVERIFY(before.front().startsWith(QStringLiteral(".long.tmp-")));
    QVERIFY(QFileInfo(parent.filePath(before.front() + "/tracks.csv")).size() > 500000);
    RunInfo info;
    info.counters = sim.counters();
    QVERIFY(writer.commit(info));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("long")});
    Table tracks;
    QVERIFY(parseCsv(readAll(parent.filePath(QStringLiteral("long/tracks.csv"))), tracks));
    QCOMPARE(tracks.size(), std::size_t(3002));
}

void TestRunWriter::destroyedWithoutCommitLeavesNothing()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    Scenario s = test::paperScenario();
    s.time.durationS = 5.0;
    {
        Simulation sim(s);
        RunWriter writer(parent.filePath(QStringLiteral("sub/run")).toStdString());
        QVERIFY(writer.open(sim.scenario()));
        QVERIFY(writer.writeStep(sim.initialRecord()));
        QVERIFY(writer.writeStep(sim.step()));
        QCOMPARE(entries(parent.filePath(QStringLiteral("sub"))).size(), 1); // the temporary folder
    }
    QCOMPARE(entries(parent.filePath(QStringLiteral("sub"))), QStringList{});
}

void TestRunWriter::failedWriteLeavesNothing()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    Scenario s = test::paperScenario();
    s.time.durationS = 5.0;
    Simulation sim(s);
    RunWriter writer(parent.filePath(QStringLiteral("run")).toStdString());
    QVERIFY(writer.open(sim.scenario()));
    StepRecord wrong = sim.step();
    wrong.tracks.push_back(wrong.tracks.front()); // a record that does not match the scenario
    QVERIFY(!writer.writeStep(wrong));
    QVERIFY(!writer.errorString().empty());
    QCOMPARE(entries(parent.path()), QStringList{});
    QVERIFY(!writer.commit(RunInfo{}));
    QCOMPARE(entries(parent.path()), QStringList{});
}

void TestRunWriter::replacesAnEarlierRun()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("run"));
    Scenario s = test::paperScenario();
    s.time.durationS = 5.0;
    QVERIFY(writeRun(s, dir));
    s.time.durationS = 7.0;
    QVERIFY(writeRun(s, dir));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("run")});
    Table decisions;
    QVERIFY(parseCsv(readAll(dir + "/decisions.csv"), decisions));
    QCOMPARE(decisions.size(), std::size_t(8));
    // A file the user added makes it no longer provably a run folder: it is kept, and so is the run.
    QFile extra(dir + "/notes.txt");
    QVERIFY(extra.open(QIODevice::WriteOnly));
    extra.close();
    s.time.durationS = 3.0;
    QVERIFY(!writeRun(s, dir));
    QVERIFY(QFileInfo::exists(dir + "/notes.txt"));
    QVERIFY(parseCsv(readAll(dir + "/decisions.csv"), decisions));
    QCOMPARE(decisions.size(), std::size_t(8));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("run")});
}

void TestRunWriter::refusesToReplaceAnUnrelatedFolder()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("precious"));
    QVERIFY(QDir().mkpath(dir));
    QFile keep(dir + "/thesis.tex");
    QVERIFY(keep.open(QIODevice::WriteOnly));
    keep.write("keep me");
    keep.close();
    RunWriter writer(dir.toStdString());
    QVERIFY(!writer.open(test::paperScenario()));
    QVERIFY(QString::fromStdString(writer.errorString()).contains(dir));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("precious")});
    QCOMPARE(readAll(dir + "/thesis.tex"), QByteArray("keep me"));
}

QTEST_GUILESS_MAIN(TestRunWriter)
#include "tst_runwriter.moc"
