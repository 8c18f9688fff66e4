// Smoke tests of the `msts` executable: help and version, validate and a short run of every file
// in scenarios/, exit codes and messages of bad usage, and the benchmark; and the safety of --out:
// a folder that is not provably an earlier output refused untouched by every command, a run
// stopped by SIGINT or SIGTERM leaving nothing behind, a SIGKILLed run's temporary folder removed
// by the next run (and nothing else), and a read-only parent refused before any work.
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include "CliProcess.h"

#include <QtTest>

#include <csignal>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace {

using msts::test::CliResult;
using msts::test::describe;
using msts::test::runMsts;


QStringList scenarioFiles()
{
    const QDir dir(QStringLiteral(MSTS_SOURCE_DIR "/scenarios"));
    QStringList files;
    for (const QString &name : dir.entryList({QStringLiteral("*.msts.json")}, QDir::Files, QDir::Name))
        files << dir.filePath(name);
    return files;
}

// The data rows of a test over scenarios/, or one empty row (then the test skips) when none exist yet.
void addScenarioRows()
{
    QTest::addColumn<QString>("path");
    const QStringList files = scenarioFiles();
    for (const QString &f : files)
        QTest::newRow(qPrintable(QFileInfo(f).fileName())) << f;
    if (files.isEmpty())
        QTest::newRow("no scenarios") << QString();
}

const char *const kMinimalScenario = R"({
  "format": "msts-scenario",
  "version": 1,
  "name": "minimal",
  "transmitters": [ { "name": "Base", "position_m": [0, 0] } ],
  "receivers": [ { "name": "UAV 1", "position_m": [10000, 20000] },
                 { "name": "UAV 2", "position_m": [10000, 10000] } ],
  "targets": [ { "name": "Target", "position_m": [0, 50000] } ]
}
)";

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System, QDir::Name);
}

QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The temporary folders of `msts run --out PARENT/NAME` in PARENT.
QStringList temporaries(const QString &parent, const QString &name)
{
    return QDir(parent).entryList({QStringLiteral(".") + name + QStringLiteral(".tmp-*")},
                                  QDir::AllEntries | QDir::Hidden | QDir::System);
}

// Starts a run of the paper scenario of 10^6 steps (minutes of work) into `out` and waits until it
// is writing: its temporary folder's tracks.csv has received its first block.
bool startLongRun(QProcess &process, const QString &out)
{
    process.start(QStringLiteral(MSTS_CLI_PATH), {QStringLiteral("run"), msts::test::paperScenarioPath(),
                                                  QStringLiteral("--duration-s"), QStringLiteral("1000000"),
                                                  QStringLiteral("--out"), out});
    if (!process.waitForStarted(10000))
        return false;
    const QFileInfo target(out);
    QElapsedTimer waiting;
    waiting.start();
    while (waiting.elapsed() < 60000 && process.state() == QProcess::Running) {
        for (const QString &temp : temporaries(target.path(), target.fileName()))
            if (QFileInfo(target.path() + '/' + temp + QStringLiteral("/tracks.csv")).size() > 0)
                return true;
        QTest::qWait(20);
    }
    return false;
}

// A folder nobody may write in: mode 0555; as root, whom modes do not stop, a read-only bind mount.
class ReadOnlyFolder {
public:
    explicit ReadOnlyFolder(const QString &path) : m_path(path)
    {
        if (::geteuid() != 0) {
            m_chmod = ::chmod(QFile::encodeName(path).constData(), 0555) == 0;
        } else if (QProcess::execute(QStringLiteral("mount"), {QStringLiteral("--bind"), path, path}) == 0) {
            m_mounted = true;
            QProcess::execute(QStringLiteral("mount"), {QStringLiteral("-o"), QStringLiteral("remount,ro,bind"), path});
        }
        QFile probe(path + QStringLiteral("/probe"));
        m_ok = (m_chmod || m_mounted) && !probe.open(QIODevice::WriteOnly);
        if (!m_ok)
            QFile::remove(probe.fileName());
    }
    ~ReadOnlyFolder()
    {
        if (m_mounted)
            QProcess::execute(QStringLiteral("umount"), {m_path});
        if (m_chmod)
            ::chmod(QFile::encodeName(m_path).constData(), 0755);
    }
    ReadOnlyFolder(const ReadOnlyFolder &) = delete;
    ReadOnlyFolder &operator=(const ReadOnlyFolder &) = delete;
    bool ok() const { return m_ok; }

private:
    QString m_path;
    bool m_chmod = false;
    bool m_mounted = false;
    bool m_ok = false;
};

} // namespace

class TestCli : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void helpOnEveryCommand_data();
    void helpOnEveryCommand();
    void version();
    void validateEveryScenario_data();
    void validateEveryScenario();
    void validateReportsTheFileAndKey();
    void validateReportsSyntaxErrorsWithLineAndColumn();
    void runEveryScenario_data();
    void runEveryScenario();
    void runPrintsASummary();
    void runWithABadSetFails();
    void runWithBadUsageFails_data();
    void runWithBadUsageFails();
    void unknownCommandOrOptionFails();
    void benchPrintsTheTableAndRatios();
    void outInTheWayIsRefusedUntouched_data();
    void outInTheWayIsRefusedUntouched();
    void runInterruptedLeavesNothing_data();
    void runInterruptedLeavesNothing();
    void sigkilledRunsTemporaryIsRemovedByTheNextRun();
    void readOnlyParentIsRefusedBeforeWork_data();
    void readOnlyParentIsRefusedBeforeWork();

private:
    QTemporaryDir m_dir;
    QString m_minimal;
};

void TestCli::initTestCase()
{
    QVERIFY(QFileInfo(QStringLiteral(MSTS_CLI_PATH)).isExecutable());
    QVERIFY(m_dir.isValid());
    m_minimal = m_dir.filePath(QStringLiteral("minimal.msts.json"));
    QVERIFY(writeFile(m_minimal, kMinimalScenario));
}

void TestCli::helpOnEveryCommand_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("usage");
    QTest::newRow("--help") << QStringList{"--help"} << "Usage: msts COMMAND";
    QTest::newRow("help") << QStringList{"help"} << "Usage: msts COMMAND";
    QTest::newRow("help run") << QStringList{"help", "run"} << "Usage: msts run";
    QTest::newRow("run --help") << QStringList{"run", "--help"} << "Usage: msts run";
    QTest::newRow("validate --help") << QStringList{"validate", "--help"} << "Usage: msts validate";
    QTest::newRow("bench --help") << QStringList{"bench", "--help"} << "Usage: msts bench";
    QTest::newRow("run -h") << QStringList{"run", "-h"} << "Usage: msts run";
}

void TestCli::helpOnEveryCommand()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, usage);
    const CliResult r = runMsts(arguments);
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QVERIFY2(r.out.startsWith(usage), qPrintable(describe(r)));
    QVERIFY(r.err.isEmpty());
    if (arguments.contains(QStringLiteral("run")))
        for (const char *option : {"--out", "--policy", "--seed", "--duration-s", "--set"})
            QVERIFY2(r.out.contains(QLatin1String(option)), option);
}

void TestCli::version()
{
    const CliResult r = runMsts({QStringLiteral("--version")});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QCOMPARE(r.out, QStringLiteral("msts " MSTS_VERSION "\n"));
    QCOMPARE(r.out, QStringLiteral("msts 0.1.0\n"));
}

void TestCli::validateEveryScenario_data() { addScenarioRows(); }

void TestCli::validateEveryScenario()
{
    QFETCH(QString, path);
    if (path.isEmpty())
        QSKIP("scenarios/ holds no *.msts.json yet");
    const CliResult r = runMsts({QStringLiteral("validate"), path});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QCOMPARE(r.out, path + QStringLiteral(": ok\n"));
}

void TestCli::validateReportsTheFileAndKey()
{
    QByteArray bad = kMinimalScenario;
    bad.replace("[10000, 10000] }", "[10000, 10000], \"speed_mps\": -3 }");
    const QString badPath = m_dir.filePath(QStringLiteral("bad-speed.msts.json"));
    QVERIFY(writeFile(badPath, bad));
    const CliResult r = runMsts({QStringLiteral("validate"), m_minimal, badPath});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY2(r.err.contains(QStringLiteral("bad-speed.msts.json")), qPrintable(describe(r)));
    QVERIFY2(r.err.contains(QStringLiteral("receivers[1].speed_mps")), qPrintable(describe(r)));
    QVERIFY2(r.out.contains(m_minimal + QStringLiteral(": ok")), qPrintable(describe(r))); // the good one still
    QVERIFY(!r.out.contains(QStringLiteral("bad-speed.msts.json: ok")));
}

void TestCli::validateReportsSyntaxErrorsWithLineAndColumn()
{
    const QString badPath = m_dir.filePath(QStringLiteral("bad-syntax.msts.json"));
    QVERIFY(writeFile(badPath, "{\n  \"format\": \"msts-scenario\",\n  \"version\": 1,,\n}\n"));
    const CliResult r = runMsts({QStringLiteral("validate"), badPath});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    const QRegularExpression location(QRegularExpression::escape(badPath) + QStringLiteral(":\\d+:\\d+: "));
    QVERIFY2(location.match(r.err).hasMatch(), qPrintable(describe(r)));
}

void TestCli::runEveryScenario_data() { addScenarioRows(); }

void TestCli::runEveryScenario()
{
    QFETCH(QString, path);
    if (path.isEmpty())
        QSKIP("scenarios/ holds no *.msts.json yet");
    const QString out = m_dir.filePath(QStringLiteral("runs/") + QFileInfo(path).fileName());
    const CliResult r = runMsts({QStringLiteral("run"), path, QStringLiteral("--duration-s"), QStringLiteral("30"),
                              QStringLiteral("--out"), out},
                             300000);
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    for (const char *file : {"tracks.csv", "platforms.csv", "measurements.csv", "decisions.csv", "run.json"})
        QVERIFY2(QFileInfo(out + '/' + file).isFile(), file);
    QFile runFile(out + QStringLiteral("/run.json"));
    QVERIFY(runFile.open(QIODevice::ReadOnly));
    const QJsonObject run = QJsonDocument::fromJson(runFile.readAll()).object();
    QCOMPARE(run[QStringLiteral("format")].toString(), QStringLiteral("msts-run"));
    const double stepS = run[QStringLiteral("scenario")].toObject()[QStringLiteral("time")].toObject()[QStringLiteral("step_s")].toDouble();
    QCOMPARE(run[QStringLiteral("steps")].toInt() * stepS, 30.0);
    // Nothing but the run folder in its parent.
    const QStringList left = QDir(m_dir.filePath(QStringLiteral("runs")))
                                 .entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden);
    for (const QString &name : left)
        QVERIFY2(!name.startsWith(QLatin1Char('.')), qPrintable(name));
}

void TestCli::runPrintsASummary()
{
    const QString out = m_dir.filePath(QStringLiteral("summary-run"));
    const CliResult r = runMsts({QStringLiteral("run"), m_minimal, QStringLiteral("--duration-s"), QStringLiteral("20"),
                              QStringLiteral("--policy"), QStringLiteral("random"), QStringLiteral("--seed"),
                              QStringLiteral("7"), QStringLiteral("--out"), out});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QVERIFY2(r.out.contains(QDir::cleanPath(out)), qPrintable(describe(r)));
    for (const char *text : {"20 steps", "policy random", "seed 7", "Target", "RMS pos (m)", "diverged",
                             "us per step", "excluded channels"})
        QVERIFY2(r.out.contains(QLatin1String(text)), text);
    QFile decisions(out + QStringLiteral("/decisions.csv"));
    QVERIFY(decisions.open(QIODevice::ReadOnly));
    QCOMPARE(decisions.readAll().count('\n'), 21);
    // Running again into the same folder replaces the run.
    const CliResult again = runMsts({QStringLiteral("run"), m_minimal, QStringLiteral("--duration-s"),
                                  QStringLiteral("10"), QStringLiteral("--out"), out});
    QVERIFY2(again.finished && again.exitCode == 0, qPrintable(describe(again)));
    decisions.close();
    QVERIFY(decisions.open(QIODevice::ReadOnly));
    QCOMPARE(decisions.readAll().count('\n'), 11);
}

void TestCli::runWithABadSetFails()
{
    const QString out = m_dir.filePath(QStringLiteral("bad-set-run"));
    const CliResult r = runMsts({QStringLiteral("run"), m_minimal, QStringLiteral("--set"),
                              QStringLiteral("receivers[1].speed_mps=-3"), QStringLiteral("--out"), out});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY2(r.err.contains(QStringLiteral("--set")), qPrintable(describe(r)));
    QVERIFY2(r.err.contains(QStringLiteral("receivers[1].speed_mps")), qPrintable(describe(r)));
    QVERIFY(!QFileInfo::exists(out));
}

void TestCli::runWithBadUsageFails_data()
{
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("named"); // what the message must name
    QTest::newRow("no --out") << QStringList{} << "--out";
    QTest::newRow("unknown option") << QStringList{"--out", "x", "--frobnicate"} << "--frobnicate";
    QTest::newRow("bad --policy") << QStringList{"--out", "x", "--policy", "best"} << "--policy";
    QTest::newRow("bad --seed") << QStringList{"--out", "x", "--seed", "minus one"} << "--seed";
    QTest::newRow("bad --duration-s") << QStringList{"--out", "x", "--duration-s", "long"} << "--duration-s";
    QTest::newRow("--set without =") << QStringList{"--out", "x", "--set", "seed"} << "--set";
    QTest::newRow("--set unknown key") << QStringList{"--out", "x", "--set", "polcy.name=mii"} << "polcy";
    QTest::newRow("--out without value") << QStringList{"--out"} << "--out";
}

void TestCli::runWithBadUsageFails()
{
    QFETCH(QStringList, extra);
    QFETCH(QString, named);
    const QString out = m_dir.filePath(QStringLiteral("x"));
    extra.replaceInStrings(QRegularExpression(QStringLiteral("^x$")), out);
    const CliResult r = runMsts(QStringList{QStringLiteral("run"), m_minimal} + extra);
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY2(r.err.contains(named), qPrintable(describe(r)));
    QVERIFY(!QFileInfo::exists(out));
}

void TestCli::unknownCommandOrOptionFails()
{
    CliResult r = runMsts({QStringLiteral("frobnicate")});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY(r.err.contains(QStringLiteral("frobnicate")));
    r = runMsts({QStringLiteral("--frobnicate")});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY(r.err.contains(QStringLiteral("--frobnicate")));
    r = runMsts({});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    r = runMsts({QStringLiteral("validate")});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    r = runMsts({QStringLiteral("validate"), m_dir.filePath(QStringLiteral("missing.msts.json"))});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY(r.err.contains(QStringLiteral("missing.msts.json")));
}

void TestCli::benchPrintsTheTableAndRatios()
{
    QStringList arguments{QStringLiteral("bench"), QStringLiteral("--steps"), QStringLiteral("20"),
                          QStringLiteral("--repeat"), QStringLiteral("3")};
    // The default scenario is the source tree's paper-2010, found near the executable when the
    // build folder is inside the source tree; otherwise given.
    const QString paper = QStringLiteral(MSTS_SOURCE_DIR "/scenarios/paper-2010.msts.json");
    if (!QFileInfo::exists(paper))
        arguments << m_minimal;
    else if (!QStringLiteral(MSTS_CLI_PATH).startsWith(QStringLiteral(MSTS_SOURCE_DIR "/")))
        arguments << paper;
    const CliResult r = runMsts(arguments, 500000);
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    for (const char *text : {"median us", "p95 us", "quasi-newton", "grid", "mia", "random", "fixed", "Ekf::update",
                             "steps/s", "ratio MII grid / MIA", "ratio ECM grid / ECM quasi-Newton",
                             "within 1% of the grid", "UAV 3"})
        QVERIFY2(r.out.contains(QLatin1String(text)), text);
    QCOMPARE(r.out.count(QStringLiteral("ratio MII grid / MIA")), 2); // the scenario and its 3-UAV variant
}

void TestCli::outInTheWayIsRefusedUntouched_data()
{
    // The issue's reproducer: a folder holding run.json ({}) and the user's thesis.tex.
    QTest::addColumn<QStringList>("arguments"); // before --out
    const QString paper = msts::test::paperScenarioPath();
    QTest::newRow("run") << QStringList{"run", paper, "--duration-s", "5"};
    QTest::newRow("montecarlo") << QStringList{"montecarlo", paper, "--runs", "2", "--duration-s", "5"};
    QTest::newRow("merge") << QStringList{"merge", m_dir.filePath(QStringLiteral("no-such-shard"))};
    QTest::newRow("figures") << QStringList{"figures", paper, "--runs", "2", "--duration-s", "5"};
}

void TestCli::outInTheWayIsRefusedUntouched()
{
    QFETCH(QStringList, arguments);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString p = parent.filePath(QStringLiteral("p"));
    QVERIFY(QDir().mkpath(p));
    QVERIFY(writeFile(p + QStringLiteral("/run.json"), "{}\n"));
    QVERIFY(writeFile(p + QStringLiteral("/thesis.tex"), "x\n"));
    const CliResult r = runMsts(arguments + QStringList{QStringLiteral("--out"), p});
    QVERIFY2(r.finished && r.exitCode == 2, qPrintable(describe(r)));
    QVERIFY2(r.err.contains(p + QStringLiteral(": not replacing it: it holds thesis.tex, which msts did not write")),
             qPrintable(describe(r)));
    QVERIFY2(!r.err.contains(QStringLiteral("Ctrl-C stops")), qPrintable(describe(r))); // refused before any work
    QCOMPARE(entries(p), (QStringList{"run.json", "thesis.tex"}));
    QCOMPARE(readAll(p + QStringLiteral("/run.json")), QByteArray("{}\n"));
    QCOMPARE(readAll(p + QStringLiteral("/thesis.tex")), QByteArray("x\n"));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("p")}); // nothing else created
}

void TestCli::runInterruptedLeavesNothing_data()
{
    QTest::addColumn<int>("signal");
    QTest::addColumn<bool>("earlierRun"); // --out holds an earlier run, which must stay as it was
    QTest::newRow("SIGINT") << int(SIGINT) << false;
    QTest::newRow("SIGTERM") << int(SIGTERM) << false;
    QTest::newRow("SIGINT over an earlier run") << int(SIGINT) << true;
    QTest::newRow("SIGTERM over an earlier run") << int(SIGTERM) << true;
}

void TestCli::runInterruptedLeavesNothing()
{
    QFETCH(int, signal);
    QFETCH(bool, earlierRun);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString out = parent.filePath(QStringLiteral("run"));
    QMap<QString, QByteArray> before;
    if (earlierRun) {
        const CliResult r = runMsts({QStringLiteral("run"), m_minimal, QStringLiteral("--duration-s"), QStringLiteral("5"),
                                     QStringLiteral("--out"), out});
        QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
        for (const QString &name : entries(out))
            before[name] = readAll(out + '/' + name);
    }
    QProcess process;
    QVERIFY2(startLongRun(process, out), process.readAllStandardError().constData());
    QElapsedTimer stopping;
    stopping.start();
    QCOMPARE(::kill(static_cast<pid_t>(process.processId()), signal), 0);
    const bool finished = process.waitForFinished(20000);
    if (!finished)
        process.kill();
    QVERIFY2(finished, "did not stop");
    qInfo("stopped %lld ms after the signal", static_cast<long long>(stopping.elapsed()));
    const QByteArray err = process.readAllStandardError();
    QCOMPARE(process.exitStatus(), QProcess::NormalExit); // handled, not killed by the signal
    QCOMPARE(process.exitCode(), 128 + signal);
    QVERIFY2(err.contains("msts run: interrupted; no output written"), err.constData());
    if (!earlierRun) {
        QCOMPARE(entries(parent.path()), QStringList{}); // neither the folder nor a temporary one
        return;
    }
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("run")});
    QCOMPARE(QStringList(before.keys()), entries(out));
    for (auto it = before.cbegin(); it != before.cend(); ++it)
        QCOMPARE(readAll(out + '/' + it.key()), it.value());
}

void TestCli::sigkilledRunsTemporaryIsRemovedByTheNextRun()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString killed = parent.filePath(QStringLiteral("killed"));
    QProcess process;
    QVERIFY2(startLongRun(process, killed), process.readAllStandardError().constData());
    QCOMPARE(::kill(static_cast<pid_t>(process.processId()), SIGKILL), 0);
    QVERIFY(process.waitForFinished(20000));
    const QStringList stale = temporaries(parent.path(), QStringLiteral("killed"));
    QCOMPARE(stale.size(), 1); // what nobody could clean up
    QVERIFY(QFileInfo::exists(parent.filePath(stale.front() + QStringLiteral("/.msts-owner"))));
    // Someone else's folder that merely looks like one of ours.
    const QString foreign = parent.filePath(QStringLiteral(".x.tmp-abc123"));
    QVERIFY(QDir().mkpath(foreign));
    QVERIFY(writeFile(foreign + QStringLiteral("/tracks.csv"), "mine\n"));

    const CliResult r = runMsts({QStringLiteral("run"), m_minimal, QStringLiteral("--duration-s"), QStringLiteral("5"),
                                 QStringLiteral("--out"), parent.filePath(QStringLiteral("next"))});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QCOMPARE(entries(parent.path()), (QStringList{".x.tmp-abc123", "next"}));
    QCOMPARE(readAll(foreign + QStringLiteral("/tracks.csv")), QByteArray("mine\n"));
}

void TestCli::readOnlyParentIsRefusedBeforeWork_data()
{
    QTest::addColumn<QStringList>("arguments"); // before --out
    QTest::addColumn<QString>("below");         // --out below the read-only folder
    const QString paper = msts::test::paperScenarioPath();
    const QStringList run{"run", paper, "--duration-s", "1000000"};
    const QStringList montecarlo{"montecarlo", paper, "--runs", "100000"};
    QTest::newRow("run") << run << "out";
    QTest::newRow("run, parent to be made") << run << "a/b/out";
    QTest::newRow("montecarlo") << montecarlo << "out";
    QTest::newRow("montecarlo, parent to be made") << montecarlo << "a/out";
    QTest::newRow("figures") << QStringList{"figures", paper, "--runs", "100000"} << "out";
}

void TestCli::readOnlyParentIsRefusedBeforeWork()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, below);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString ro = parent.filePath(QStringLiteral("ro"));
    QVERIFY(QDir().mkpath(ro));
    const ReadOnlyFolder readOnly(ro);
    if (!readOnly.ok())
        QSKIP("cannot make a read-only folder here (root without a read-only bind mount)");
    const CliResult r = runMsts(arguments + QStringList{QStringLiteral("--out"), ro + '/' + below});
    QVERIFY2(r.finished && r.exitCode == 1, qPrintable(describe(r)));
    QVERIFY2(r.err.contains(ro), qPrintable(describe(r)));
    QVERIFY2(r.err.contains(QStringLiteral("Read-only file system")) || r.err.contains(QStringLiteral("Permission denied")),
             qPrintable(describe(r)));
    QVERIFY2(!r.err.contains(QStringLiteral("Ctrl-C stops")), qPrintable(describe(r))); // no study started
    QVERIFY2(r.out.isEmpty(), qPrintable(describe(r)));                                // no run summary
    QCOMPARE(entries(ro), QStringList{});
}

QTEST_GUILESS_MAIN(TestCli)
#include "tst_cli.moc"
