// Smoke tests of `msts montecarlo` and `msts merge`: help, bad usage and its exit codes, a short
// study's files, shards merged by the executable equal to the unsharded files, merge's refusal of
// shards that do not belong together, and Ctrl-C (SIGINT) leaving no folder behind.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include "CliProcess.h"
#include "OutputFiles.h"

#include <QtTest>

#include <csignal>
#include <sys/types.h>

namespace {

using msts::test::readAll;
using msts::test::withoutColumn;

using msts::test::CliResult;
using msts::test::describe;

CliResult runMsts(const QStringList &arguments, int timeoutMs = 300000) { return msts::test::runMsts(arguments, timeoutMs); }


QString paperScenario() { return msts::test::paperScenarioPath(); }

QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System, QDir::Name);
}

} // namespace

class TestCliMonteCarlo : public QObject {
    Q_OBJECT

private slots:
    void help();
    void badUsage_data();
    void badUsage();
    void refusesAnUnrelatedFolder();
    void shortStudy();
    void horizonVariants();
    void shardsAndMerge();
    void mergeRejectsMismatchedShards();
    void mergeRejectsImpossibleRunCounts_data();
    void mergeRejectsImpossibleRunCounts();
    void sigintLeavesNoFolder();
};

void TestCliMonteCarlo::help()
{
    const CliResult top = runMsts({"--help"});
    QVERIFY2(top.finished && top.exitCode == 0, qPrintable(describe(top)));
    QVERIFY(top.out.contains("montecarlo"));
    QVERIFY(top.out.contains("merge"));
    const CliResult mc = runMsts({"montecarlo", "--help"});
    QVERIFY2(mc.finished && mc.exitCode == 0, qPrintable(describe(mc)));
    QVERIFY(mc.out.startsWith("Usage: msts montecarlo"));
    QVERIFY(mc.out.contains("--shard I/N"));
    QVERIFY(mc.out.contains("--threads K"));
    const CliResult merge = runMsts({"help", "merge"});
    QVERIFY2(merge.finished && merge.exitCode == 0, qPrintable(describe(merge)));
    QVERIFY(merge.out.startsWith("Usage: msts merge"));
}

void TestCliMonteCarlo::badUsage_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    const QString scenario = paperScenario();
    const QString out = QDir::temp().filePath(QStringLiteral("msts-never-written"));
    QTest::newRow("no runs") << QStringList{"montecarlo", scenario, "--out", out} << "--runs N is required";
    QTest::newRow("no out") << QStringList{"montecarlo", scenario, "--runs", "3"} << "--out DIR is required";
    QTest::newRow("zero runs") << QStringList{"montecarlo", scenario, "--runs", "0", "--out", out} << "--runs";
    QTest::newRow("unknown policy") << QStringList{"montecarlo", scenario, "--runs", "3", "--policies", "mia,nope", "--out", out}
                                    << "unknown policy 'nope'";
    for (const char *variant : {"ecm@h0", "ecm@h51", "mia@h5", "ecm@hx", "ecm@h05"})
        QTest::newRow(variant) << QStringList{"montecarlo", scenario, "--runs", "3", "--policies", variant, "--out", out}
                               << QStringLiteral("unknown policy '%1'").arg(QLatin1String(variant)) + " (known: ";
    QTest::newRow("repeated policy") << QStringList{"montecarlo", scenario, "--runs", "3", "--policies", "mia,mia", "--out", out}
                                     << "'mia' given twice";
    QTest::newRow("bad shard") << QStringList{"montecarlo", scenario, "--runs", "3", "--shard", "3/3", "--out", out}
                               << "--shard";
    QTest::newRow("bad threads") << QStringList{"montecarlo", scenario, "--runs", "3", "--threads", "0", "--out", out}
                                 << "--threads";
    QTest::newRow("bad set") << QStringList{"montecarlo", scenario, "--runs", "3", "--set", "receivers[1].speed_mps=-3", "--out", out}
                             << "receivers[1].speed_mps";
    QTest::newRow("merge without folders") << QStringList{"merge", "--out", out} << "SHARD_DIR";
}

void TestCliMonteCarlo::badUsage()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    const CliResult r = runMsts(arguments);
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY2(r.err.contains(message), qPrintable(describe(r)));
    QVERIFY(!QFileInfo::exists(QDir::temp().filePath(QStringLiteral("msts-never-written"))));
}

void TestCliMonteCarlo::refusesAnUnrelatedFolder()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("precious"));
    QVERIFY(QDir().mkpath(dir));
    QFile keep(dir + "/notes.txt");
    QVERIFY(keep.open(QIODevice::WriteOnly));
    keep.close();
    const CliResult r = runMsts({"montecarlo", paperScenario(), "--runs", "2", "--duration-s", "5", "--out", dir});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r))); // a folder in the way is a usage error
    QVERIFY2(r.err.contains(dir), qPrintable(describe(r)));
    QCOMPARE(entries(dir), QStringList{QStringLiteral("notes.txt")});
}

void TestCliMonteCarlo::shortStudy()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("study"));
    const CliResult r = runMsts({"montecarlo", paperScenario(), "--runs", "4", "--policies", "mia,fixed", "--seed", "7",
                              "--set", "time.duration_s=20", "--threads", "2", "--out", dir});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("study")});
    QCOMPARE(entries(dir), (QStringList{"paired.csv", "per_step.csv", "run.json", "summary.csv"}));
    const QList<QByteArray> paired = readAll(dir + "/paired.csv").split('\n');
    QCOMPARE(paired.size(), 3); // header, fixed against mia, the empty piece after the last \n
    QVERIFY(paired[0].startsWith("policy,reference,target,runs,pos_rmse_ratio,"));
    QVERIFY(paired[1].startsWith("fixed,mia,Target,4,"));
    QVERIFY2(r.out.contains("paired against mia"), qPrintable(describe(r)));
    const QList<QByteArray> summary = readAll(dir + "/summary.csv").split('\n');
    QCOMPARE(summary.size(), 4); // header, mia, fixed, and the empty piece after the last \n
    QVERIFY(summary[1].startsWith("mia,Target,4,"));
    QVERIFY(summary[2].startsWith("fixed,Target,4,"));
    QCOMPARE(readAll(dir + "/per_step.csv").count('\n'), 1 + 2 * 20);
    const QJsonObject run = QJsonDocument::fromJson(readAll(dir + "/run.json")).object();
    QCOMPARE(run.value("seed").toInt(), 7);
    QCOMPARE(run.value("runs").toInt(), 4);
    QCOMPARE(run.value("threads").toInt(), 2);
    QCOMPARE(run.value("scenario").toObject().value("time").toObject().value("duration_s").toDouble(), 20.0);
    // stdout: the table; stderr (not a terminal): the start line and progress lines.
    QVERIFY2(r.out.contains("mia") && r.out.contains("RMSE"), qPrintable(describe(r)));
    QVERIFY2(r.err.contains("100% (8/8 runs"), qPrintable(describe(r)));
    QVERIFY(!r.err.contains('\r'));
}

// ecm@h3 is ECM planning three steps ahead in the same study, on the same runs (MODEL.md 7.7).
void TestCliMonteCarlo::horizonVariants()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("study"));
    const CliResult r = runMsts({"montecarlo", paperScenario(), "--runs", "2", "--policies", "ecm,ecm@h3", "--set",
                                 "time.duration_s=15", "--threads", "2", "--out", dir});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    const QList<QByteArray> summary = readAll(dir + "/summary.csv").split('\n');
    QVERIFY(summary[1].startsWith("ecm,Target,2,"));
    QVERIFY(summary[2].startsWith("ecm@h3,Target,2,"));
    QVERIFY(summary[1].split(',')[3] != summary[2].split(',')[3]); // other headings, other errors
    QVERIFY(readAll(dir + "/paired.csv").contains("\necm@h3,ecm,Target,2,"));
}

void TestCliMonteCarlo::shardsAndMerge()
{
    // 130 runs span three blocks; shards 0/2 (blocks 0 and 2) and 1/2 (block 1).
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QStringList common{"montecarlo", paperScenario(), "--runs", "130", "--policies", "mia,random",
                             "--duration-s", "20"};
    const QString whole = parent.filePath(QStringLiteral("whole"));
    CliResult r = runMsts(common + QStringList{"--threads", "2", "--out", whole});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QStringList shardDirs;
    for (int i = 0; i < 2; ++i) {
        const QString dir = parent.filePath(QStringLiteral("shard-%1").arg(i));
        r = runMsts(common + QStringList{"--threads", i == 0 ? "1" : "3", "--shard", QStringLiteral("%1/2").arg(i), "--out", dir});
        QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
        QCOMPARE(entries(dir), (QStringList{"blocks.csv", "run.json", "runs.csv"}));
        shardDirs << dir;
    }
    const QJsonObject shardRun = QJsonDocument::fromJson(readAll(shardDirs[0] + "/run.json")).object();
    QCOMPARE(shardRun.value("shard").toObject().value("index").toInt(), 0);
    QCOMPARE(shardRun.value("shard").toObject().value("count").toInt(), 2);
    const QString merged = parent.filePath(QStringLiteral("merged"));
    r = runMsts(QStringList{"merge"} + shardDirs + QStringList{"--out", merged});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QCOMPARE(readAll(merged + "/per_step.csv"), readAll(whole + "/per_step.csv"));
    QCOMPARE(readAll(merged + "/paired.csv"), readAll(whole + "/paired.csv"));
    QCOMPARE(withoutColumn(readAll(merged + "/summary.csv"), "mean_compute_us"),
             withoutColumn(readAll(whole + "/summary.csv"), "mean_compute_us"));
    QVERIFY(readAll(merged + "/summary.csv").startsWith("policy,target,runs,"));
}

void TestCliMonteCarlo::mergeRejectsMismatchedShards()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString a = parent.filePath(QStringLiteral("seed-1"));
    const QString b = parent.filePath(QStringLiteral("seed-2"));
    const QStringList common{"montecarlo", paperScenario(), "--runs", "70", "--policies", "fixed", "--duration-s", "5"};
    CliResult r = runMsts(common + QStringList{"--seed", "1", "--shard", "0/2", "--out", a});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    r = runMsts(common + QStringList{"--seed", "2", "--shard", "1/2", "--out", b});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    const QString merged = parent.filePath(QStringLiteral("merged"));
    r = runMsts({"merge", a, b, "--out", merged});
    QVERIFY2(r.finished && r.exitCode == 1, qPrintable(describe(r)));
    QVERIFY2(r.err.contains(b) && r.err.contains("not from the same study"), qPrintable(describe(r)));
    r = runMsts({"merge", a, "--out", merged});
    QVERIFY2(r.finished && r.exitCode == 1, qPrintable(describe(r)));
    QVERIFY2(r.err.contains("missing shard 1/2"), qPrintable(describe(r)));
    QVERIFY(!QFileInfo::exists(merged));
}

void TestCliMonteCarlo::mergeRejectsImpossibleRunCounts_data()
{
    QTest::addColumn<QByteArray>("runs");
    QTest::addColumn<QString>("expected"); // after "run.json:LINE: "
    QTest::newRow("1e8") << QByteArray("100000000") << "runs: must be an integer from 1 to 1000000 (got 100000000)";
    QTest::newRow("1e9") << QByteArray("1e9") << "runs: must be an integer from 1 to 1000000 (got 1000000000)";
    QTest::newRow("-5") << QByteArray("-5") << "runs: must be an integer from 1 to 1000000 (got -5)";
    QTest::newRow("1.5") << QByteArray("1.5") << "runs: must be an integer from 1 to 1000000 (got 1.5)";
    QTest::newRow("1e400") << QByteArray("1e400") << "not valid JSON";
}

void TestCliMonteCarlo::mergeRejectsImpossibleRunCounts()
{
    // A shard whose run.json claims runs it cannot hold: rejected before anything sized by it is
    // allocated (100000000 took 8.1 GB before), exit 2, nothing written.
    QFETCH(QByteArray, runs);
    QFETCH(QString, expected);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString shard = parent.filePath(QStringLiteral("shard"));
    CliResult r = runMsts({"montecarlo", paperScenario(), "--runs", "3", "--policies", "fixed", "--duration-s", "5",
                           "--shard", "0/1", "--out", shard});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QByteArray run = readAll(shard + "/run.json");
    QVERIFY(run.contains("\"runs\": 3,"));
    const int line = static_cast<int>(run.left(run.indexOf("\"runs\": 3,")).count('\n')) + 1;
    run.replace("\"runs\": 3,", "\"runs\": " + runs + ",");
    QFile file(shard + "/run.json");
    QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
    file.write(run);
    file.close();
    const QString merged = parent.filePath(QStringLiteral("merged"));
    r = runMsts({"merge", shard, "--out", merged});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY2(r.err.contains("/run.json:" + QString::number(line) + ": " + expected), qPrintable(describe(r)));
    QVERIFY(!QFileInfo::exists(merged));
    QCOMPARE(entries(parent.path()), QStringList{"shard"});
}

void TestCliMonteCarlo::sigintLeavesNoFolder()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("long-study"));
    QProcess process;
    // Hours of work: 100000 runs of 1500 steps.
    process.start(QStringLiteral(MSTS_CLI_PATH),
                  {"montecarlo", paperScenario(), "--runs", "100000", "--policies", "mia", "--threads", "2", "--out", dir});
    QVERIFY(process.waitForStarted(10000));
    // The start line on stderr comes after the handler is installed; then let it compute a while.
    QByteArray err;
    QElapsedTimer waiting;
    waiting.start();
    while (!err.contains("Ctrl-C stops") && waiting.elapsed() < 30000) {
        process.waitForReadyRead(100);
        err += process.readAllStandardError();
    }
    QVERIFY2(err.contains("Ctrl-C stops"), err.constData());
    QTest::qWait(500);
    QCOMPARE(process.state(), QProcess::Running);
    QElapsedTimer stopping;
    stopping.start();
    QCOMPARE(::kill(static_cast<pid_t>(process.processId()), SIGINT), 0);
    const bool finished = process.waitForFinished(5000);
    const qint64 stopMs = stopping.elapsed();
    if (!finished)
        process.kill();
    QVERIFY2(finished, "did not stop within 5 s");
    qInfo("stopped %lld ms after SIGINT", static_cast<long long>(stopMs));
    QVERIFY2(stopMs < 1000, qPrintable(QStringLiteral("stopped after %1 ms").arg(stopMs)));
    err += process.readAllStandardError();
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 130);
    QVERIFY2(err.contains("interrupted"), err.constData());
    QCOMPARE(entries(parent.path()), QStringList{}); // neither the folder nor a temporary one
}

QTEST_GUILESS_MAIN(TestCliMonteCarlo)
#include "tst_cli_montecarlo.moc"
