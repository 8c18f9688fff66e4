// Sharded Monte Carlo studies against FORMATS.md "Determinism" (core/output/MonteCarloMerge):
// shards merged in any order give the whole study's bytes, and merge's checks: shards of another
// study, missing and repeated shards, impossible counts and values named with file and line, inf
// and nan sums accepted, and a huge shard count kept small.
#include "sim/MonteCarlo.h"
#include "output/MonteCarloMerge.h"
#include "output/MonteCarloWriter.h"
#include "MonteCarloTestSupport.h"
#include "OutputFiles.h"
#include "scenario/ScenarioIo.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <string>
#include <vector>

using namespace msts;

namespace {

using msts::test::lines;
using msts::test::provenanceOf;
using msts::test::readAll;
using msts::test::shortScenario;
using msts::test::study;
using msts::test::withoutColumn;
using msts::test::writeStudy;

} // namespace

class TestMonteCarloMerge : public QObject {
    Q_OBJECT

private slots:
    void shardsMergeToTheSameBytes_data();
    void shardsMergeToTheSameBytes();
    void mergeRejectsShardsOfAnotherStudy();
    void mergeRejectsMissingAndRepeatedShards();
    void mergeRejectsImpossibleCounts_data();
    void mergeRejectsImpossibleCounts();
    void mergeRejectsImpossibleValues_data();
    void mergeRejectsImpossibleValues();
    void mergeAcceptsInfAndNanSums();
    void mergeOfAHugeShardCountStaysSmall();
};

void TestMonteCarloMerge::shardsMergeToTheSameBytes_data()
{
    QTest::addColumn<int>("shards");
    QTest::newRow("2 shards") << 2;
    QTest::newRow("3 shards") << 3;
    QTest::newRow("4 shards (one empty)") << 4;
}

void TestMonteCarloMerge::shardsMergeToTheSameBytes()
{
    QFETCH(int, shards);
    const Scenario s = shortScenario(25.0);
    const std::vector<std::string> policies{"mia", "random", "fixed"};
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const MonteCarloOutcome whole = study(s, 130, policies, 2);
    QVERIFY(whole.ok);
    const QString wholeDir = parent.filePath(QStringLiteral("whole"));
    QVERIFY(writeStudy(s, whole, wholeDir));

    MonteCarloMerger merger;
    for (int i = shards - 1; i >= 0; --i) { // in any order
        const MonteCarloShard shard{i, shards};
        const MonteCarloOutcome part = study(s, 130, policies, 2, shard);
        QVERIFY(part.ok);
        const QString dir = parent.filePath(QStringLiteral("shard-%1").arg(i));
        std::string error;
        QVERIFY2(writeMonteCarloShard(dir.toStdString(), part.data, provenanceOf(s, part, shard), error), error.c_str());
        QVERIFY(QFile::exists(dir + "/blocks.csv"));
        QVERIFY(QFile::exists(dir + "/runs.csv"));
        QVERIFY(!QFile::exists(dir + "/summary.csv"));
        QVERIFY2(merger.add(dir.toStdString()), merger.errorString().c_str());
    }
    QVERIFY2(merger.finish(), merger.errorString().c_str());
    const QString mergedDir = parent.filePath(QStringLiteral("merged"));
    std::string error;
    QVERIFY2(writeMonteCarloStudy(mergedDir.toStdString(), merger.data(), summarizeMonteCarlo(merger.data()),
                                  merger.provenance(), error),
             error.c_str());

    QCOMPARE(readAll(mergedDir + "/per_step.csv"), readAll(wholeDir + "/per_step.csv"));
    QCOMPARE(withoutColumn(readAll(mergedDir + "/summary.csv"), "mean_compute_us"),
             withoutColumn(readAll(wholeDir + "/summary.csv"), "mean_compute_us"));
    QCOMPARE(lines(readAll(mergedDir + "/summary.csv")).size(), 4);
    QFile runFile(mergedDir + "/run.json");
    QVERIFY(runFile.open(QIODevice::ReadOnly));
    const QJsonObject run = QJsonDocument::fromJson(runFile.readAll()).object();
    QCOMPARE(run.value("merged_from").toArray().size(), shards);
    QCOMPARE(run.value("scenario").toObject(), scenarioToJson(s));
}

void TestMonteCarloMerge::mergeRejectsShardsOfAnotherStudy()
{
    const Scenario s = shortScenario(10.0);
    Scenario other = s;
    other.seed = 2;
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString a = parent.filePath(QStringLiteral("a"));
    const QString b = parent.filePath(QStringLiteral("b"));
    const QString c = parent.filePath(QStringLiteral("c"));
    std::string error;
    const MonteCarloOutcome partA = study(s, 70, {"fixed"}, 1, MonteCarloShard{0, 2});
    const MonteCarloOutcome partB = study(other, 70, {"fixed"}, 1, MonteCarloShard{1, 2});
    const MonteCarloOutcome partC = study(s, 70, {"random"}, 1, MonteCarloShard{1, 2});
    QVERIFY(writeMonteCarloShard(a.toStdString(), partA.data, provenanceOf(s, partA, {0, 2}), error));
    QVERIFY(writeMonteCarloShard(b.toStdString(), partB.data, provenanceOf(other, partB, {1, 2}), error));
    QVERIFY(writeMonteCarloShard(c.toStdString(), partC.data, provenanceOf(s, partC, {1, 2}), error));
    {
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(!merger.add(b.toStdString()));
        QVERIFY2(QString::fromStdString(merger.errorString()).startsWith(b), merger.errorString().c_str());
    }
    {
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(!merger.add(c.toStdString()));
        QVERIFY2(QString::fromStdString(merger.errorString()).contains(c)
                     && QString::fromStdString(merger.errorString()).contains("policies"),
                 merger.errorString().c_str());
    }
    {
        // A study folder is not a shard; a damaged blocks.csv is named with its line.
        const MonteCarloOutcome whole = study(s, 3, {"fixed"}, 1);
        const QString d = parent.filePath(QStringLiteral("whole"));
        QVERIFY(writeStudy(s, whole, d));
        MonteCarloMerger merger;
        QVERIFY(!merger.add(d.toStdString()));
        QVERIFY(QString::fromStdString(merger.errorString()).contains(d));
    }
    {
        // A damaged blocks.csv is named with its line.
        const QString a1 = parent.filePath(QStringLiteral("a1"));
        const MonteCarloOutcome partA1 = study(s, 70, {"fixed"}, 1, MonteCarloShard{1, 2});
        QVERIFY(writeMonteCarloShard(a1.toStdString(), partA1.data, provenanceOf(s, partA1, {1, 2}), error));
        {
            MonteCarloMerger merger; // intact, the two shards merge
            QVERIFY(merger.add(a.toStdString()));
            QVERIFY(merger.add(a1.toStdString()));
            QVERIFY2(merger.finish(), merger.errorString().c_str());
        }
        QByteArray blocks = readAll(a + "/blocks.csv");
        QVERIFY(blocks.contains("\n0,fixed,Target,3,"));
        blocks.replace("\n0,fixed,Target,3,", "\n0,fixed,Target,4,");
        QFile f(a + "/blocks.csv");
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(blocks);
        f.close();
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(merger.add(a1.toStdString()));
        QVERIFY(!merger.finish());
        QVERIFY2(QString::fromStdString(merger.errorString()).contains("blocks.csv:4:"), merger.errorString().c_str());
    }
    {
        // A truncated runs.csv.
        QByteArray runs = readAll(a + "/runs.csv");
        QFile f(a + "/runs.csv");
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(runs.left(runs.size() / 2));
        f.close();
        MonteCarloMerger merger;
        QVERIFY(!merger.add(a.toStdString()));
        QVERIFY2(QString::fromStdString(merger.errorString()).contains("runs.csv:"), merger.errorString().c_str());
    }
}

void TestMonteCarloMerge::mergeRejectsMissingAndRepeatedShards()
{
    const Scenario s = shortScenario(10.0);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    std::string error;
    const QString a = parent.filePath(QStringLiteral("a"));
    const QString a2 = parent.filePath(QStringLiteral("a2"));
    const MonteCarloOutcome part = study(s, 70, {"fixed"}, 1, MonteCarloShard{0, 3});
    QVERIFY(writeMonteCarloShard(a.toStdString(), part.data, provenanceOf(s, part, {0, 3}), error));
    QVERIFY(writeMonteCarloShard(a2.toStdString(), part.data, provenanceOf(s, part, {0, 3}), error));
    {
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(!merger.finish());
        QVERIFY2(QString::fromStdString(merger.errorString()).contains("1/3, 2/3"), merger.errorString().c_str());
    }
    {
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(!merger.add(a2.toStdString()));
        QVERIFY2(QString::fromStdString(merger.errorString()).contains(a2)
                     && QString::fromStdString(merger.errorString()).contains("already given"),
                 merger.errorString().c_str());
    }
}

namespace {

// A one-shard study of 70 runs (two blocks) of "fixed", written to parent/name.
QString writeOneShard(const QTemporaryDir &parent, const QString &name, MonteCarloShard shard = {0, 1})
{
    const Scenario s = shortScenario(5.0);
    const MonteCarloOutcome part = study(s, 70, {"fixed"}, 1, shard);
    const QString dir = parent.filePath(name);
    std::string error;
    if (!writeMonteCarloShard(dir.toStdString(), part.data, provenanceOf(s, part, shard), error))
        qWarning("%s", error.c_str());
    return dir;
}

void writeAll(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(f.write(bytes), bytes.size());
}

// The 1-based line of text that contains needle, 0 if none.
int lineOf(const QByteArray &text, const QByteArray &needle)
{
    const qsizetype at = text.indexOf(needle);
    return at < 0 ? 0 : static_cast<int>(text.left(at).count('\n')) + 1;
}

} // namespace

void TestMonteCarloMerge::mergeRejectsImpossibleCounts_data()
{
    // run.json as the writer indents it: "runs": 70, "steps": 5, "count": 1, "index": 0.
    QTest::addColumn<QByteArray>("key"); // the line named is this key's
    QTest::addColumn<QByteArray>("original");
    QTest::addColumn<QByteArray>("replacement");
    QTest::addColumn<QString>("expected"); // after "run.json:LINE: "
    QTest::newRow("runs 1e8") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": 100000000")
                              << "runs: must be an integer from 1 to 1000000 (got 100000000)";
    QTest::newRow("runs 1e9") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": 1e9")
                              << "runs: must be an integer from 1 to 1000000 (got 1000000000)";
    QTest::newRow("runs -5") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": -5")
                             << "runs: must be an integer from 1 to 1000000 (got -5)";
    QTest::newRow("runs 1.5") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": 1.5")
                              << "runs: must be an integer from 1 to 1000000 (got 1.5)";
    QTest::newRow("runs 1e400") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": 1e400") << "not valid JSON";
    QTest::newRow("runs a string") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": \"70\"")
                                   << "runs: must be an integer from 1 to 1000000 (got \"70\")";
    QTest::newRow("steps 1e9") << QByteArray("\"steps\"") << QByteArray("\"steps\": 5") << QByteArray("\"steps\": 1000000000")
                               << "steps: must be an integer from 1 to 1000000 (got 1000000000)";
    QTest::newRow("shard count 1e9") << QByteArray("\"count\"") << QByteArray("\"count\": 1") << QByteArray("\"count\": 1000000000")
                                     << "shard.count: must be an integer from 1 to 1000000 (got 1000000000)";
    QTest::newRow("shard index -5") << QByteArray("\"index\"") << QByteArray("\"index\": 0") << QByteArray("\"index\": -5")
                                    << "shard.index: must be an integer from 0 to 0 (got -5)";
    QTest::newRow("policies repeated") << QByteArray("\"policies\"") << QByteArray("\"fixed\"\n") << QByteArray("\"fixed\", \"fixed\"\n")
                                       << "policies: must list 1 to ";
}

void TestMonteCarloMerge::mergeRejectsImpossibleCounts()
{
    QFETCH(QByteArray, key);
    QFETCH(QByteArray, original);
    QFETCH(QByteArray, replacement);
    QFETCH(QString, expected);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = writeOneShard(parent, "shard");
    QByteArray run = readAll(dir + "/run.json");
    QVERIFY2(run.contains(original), run.constData());
    const int line = lineOf(run, key);
    run.replace(original, replacement);
    writeAll(dir + "/run.json", run);

    MonteCarloMerger merger;
    QVERIFY(!merger.add(dir.toStdString()));
    const QString message = QString::fromStdString(merger.errorString());
    QVERIFY2(message.startsWith(dir + "/run.json:" + QString::number(line) + ": " + expected), qPrintable(message));
    QVERIFY(merger.invalidInput());
    QVERIFY(!merger.finish());
}

void TestMonteCarloMerge::mergeRejectsImpossibleValues_data()
{
    // Rows of blocks.csv: block,policy,target,step,sum_pos_err_sq_m2,sum_vel_err_sq_m2ps2,sum_nees,sum_pcrlb_pos_sq_m2
    // Rows of runs.csv: run,policy,target,pos_mse_m2,vel_mse_m2ps2,mean_nees,diverged,compute_us_sum
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("field");
    QTest::addColumn<QByteArray>("value");
    QTest::addColumn<QString>("expected"); // after "FILE:LINE: "
    QTest::newRow("negative position sum") << "blocks.csv" << 3 << 4 << QByteArray("-1")
                                           << "sum_pos_err_sq_m2: must be >= 0, inf or nan";
    QTest::newRow("-inf NEES sum") << "blocks.csv" << 7 << 6 << QByteArray("-inf") << "sum_nees: must be >= 0, inf or nan";
    QTest::newRow("negative pcrlb sum") << "blocks.csv" << 8 << 7 << QByteArray("-0.5")
                                        << "sum_pcrlb_pos_sq_m2: must be >= 0, inf or nan (a sum or mean of squares or of NEES values) (got -0.5)";
    QTest::newRow("sum not a number") << "blocks.csv" << 2 << 5 << QByteArray("1e") << "not a number where one is expected";
    QTest::newRow("negative mse") << "runs.csv" << 4 << 3 << QByteArray("-2") << "pos_mse_m2: must be >= 0, inf or nan";
    QTest::newRow("nan compute time") << "runs.csv" << 5 << 7 << QByteArray("nan")
                                      << "compute_us_sum: must be a finite number >= 0 (got nan)";
    QTest::newRow("inf compute time") << "runs.csv" << 2 << 7 << QByteArray("inf")
                                      << "compute_us_sum: must be a finite number >= 0 (got inf)";
    QTest::newRow("negative compute time") << "runs.csv" << 6 << 7 << QByteArray("-3")
                                           << "compute_us_sum: must be a finite number >= 0 (got -3)";
    QTest::newRow("mse not a number") << "runs.csv" << 3 << 4 << QByteArray("x") << "not a number where one is expected";
}

void TestMonteCarloMerge::mergeRejectsImpossibleValues()
{
    QFETCH(QString, file);
    QFETCH(int, line);
    QFETCH(int, field);
    QFETCH(QByteArray, value);
    QFETCH(QString, expected);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = writeOneShard(parent, "shard");
    const QString path = dir + "/" + file;
    QList<QByteArray> rows = readAll(path).split('\n');
    QVERIFY(rows.size() > line);
    QList<QByteArray> fields = rows[line - 1].split(',');
    QCOMPARE(fields.size(), 8);
    fields[field] = value;
    rows[line - 1] = fields.join(',');
    writeAll(path, rows.join('\n'));

    MonteCarloMerger merger;
    const bool added = merger.add(dir.toStdString());
    QCOMPARE(added, file == "blocks.csv"); // runs.csv is read by add(), blocks.csv by finish()
    QVERIFY(!added || !merger.finish());
    const QString message = QString::fromStdString(merger.errorString());
    QVERIFY2(message.startsWith(path + ":" + QString::number(line) + ": " + expected), qPrintable(message));
    QVERIFY(merger.invalidInput());
}

void TestMonteCarloMerge::mergeAcceptsInfAndNanSums()
{
    // What a diverged run can write (MonteCarloWriter.h): inf and nan sums merge, and reach the figures.
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = writeOneShard(parent, "shard");
    QList<QByteArray> rows = readAll(dir + "/blocks.csv").split('\n');
    QList<QByteArray> fields = rows[1].split(','); // block 0, step 1
    fields[4] = "inf";
    fields[6] = "nan";
    rows[1] = fields.join(',');
    writeAll(dir + "/blocks.csv", rows.join('\n'));
    MonteCarloMerger merger;
    QVERIFY2(merger.add(dir.toStdString()), merger.errorString().c_str());
    QVERIFY2(merger.finish(), merger.errorString().c_str());
    const MonteCarloSummary summary = summarizeMonteCarlo(merger.data());
    QVERIFY(std::isinf(summary.steps[merger.data().sumIndex(0, 0, 1)].positionRmseM));
    QVERIFY(std::isnan(summary.steps[merger.data().sumIndex(0, 0, 1)].meanNees));
}

void TestMonteCarloMerge::mergeOfAHugeShardCountStaysSmall()
{
    // Shard 0 of 1000000 holds block 0 of 70 runs: a consistent folder, but merge needs the other
    // 999999; the list of missing ones is cut short (and nothing is allocated per shard).
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = writeOneShard(parent, "shard", MonteCarloShard{0, 1000000});
    MonteCarloMerger merger;
    QVERIFY2(merger.add(dir.toStdString()), merger.errorString().c_str());
    QVERIFY(!merger.finish());
    const QString message = QString::fromStdString(merger.errorString());
    QVERIFY2(message.startsWith("missing shard 1/1000000, 2/1000000, ") && message.contains("and 999979 more")
                 && message.size() < 600,
             qPrintable(message));
    QVERIFY(!merger.invalidInput());
}

QTEST_GUILESS_MAIN(TestMonteCarloMerge)
#include "tst_montecarlomerge.moc"
