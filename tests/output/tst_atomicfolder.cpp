// AtomicFolder, the publication of every output folder: which existing targets it replaces and
// which it refuses untouched (every kind of msts output, and everything that only looks like one),
// the modes it gives folders and files under a umask, the one-step exchange over an existing
// target, the removal of stale temporary folders (ours only), and write errors in words.
#include "model/WriteError.h"
#include "output/AtomicFolder.h"
#include "output/MonteCarloWriter.h"
#include "output/OutputKinds.h"
#include "output/RunToFolder.h"
#include "sim/MonteCarlo.h"

#include "OutputFiles.h"
#include "TestSupport.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace msts;
using msts::test::readAll;

namespace {

bool writeFile(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

// Every path under `dir` (not following links) with its type and bytes: what "untouched" means.
QStringList snapshot(const QString &dir)
{
    QStringList out;
    QFileInfo root(dir);
    if (!root.exists() && !root.isSymLink())
        return {QStringLiteral("(absent)")};
    if (root.isSymLink())
        return {QStringLiteral("link -> ") + root.symLinkTarget()};
    if (!root.isDir())
        return {QStringLiteral("file ") + QString::fromUtf8(readAll(dir))};
    const QFileInfoList entries = QDir(dir).entryInfoList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System, QDir::Name);
    for (const QFileInfo &e : entries) {
        if (e.isSymLink())
            out << e.fileName() + QStringLiteral(" link -> ") + e.symLinkTarget();
        else if (e.isDir())
            for (const QString &inner : snapshot(e.filePath()))
                out << e.fileName() + QStringLiteral("/ ") + inner;
        else
            out << e.fileName() + QStringLiteral(" = ") + QString::fromUtf8(readAll(e.filePath()));
    }
    return out;
}

QStringList entries(const QString &dir)
{
    return QDir(dir).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System, QDir::Name);
}

Scenario shortScenario(double durationS)
{
    Scenario s = test::paperScenario();
    s.time.durationS = durationS;
    return s;
}

bool writeRealRun(const QString &dir)
{
    Simulation simulation(shortScenario(3.0));
    const RunOutcome outcome = runToFolder(simulation, dir.toStdString());
    if (!outcome.ok)
        qWarning("%s", outcome.error.c_str());
    return outcome.ok;
}

bool writeRealStudy(const QString &dir, bool shard)
{
    const Scenario s = shortScenario(3.0);
    MonteCarloOptions options;
    options.runs = 2;
    options.policies = {"fixed"};
    options.threads = 1;
    options.keepBlockSums = shard;
    const MonteCarloOutcome outcome = runMonteCarlo(s, options);
    MonteCarloProvenance p;
    p.scenario = s;
    p.policies = options.policies;
    p.runs = 2;
    std::string error;
    const bool ok = shard ? writeMonteCarloShard(dir.toStdString(), outcome.data, p, error)
                          : writeMonteCarloStudy(dir.toStdString(), outcome.data, summarizeMonteCarlo(outcome.data), p, error);
    if (!ok)
        qWarning("%s", error.c_str());
    return ok;
}

// A figures folder as msts figures leaves it (the images' bytes do not matter to the rules).
bool writeFiguresFolder(const QString &dir, const QStringList &names)
{
    if (!QDir().mkpath(dir))
        return false;
    for (const QString &n : names)
        if (!writeFile(dir + '/' + n, "image"))
            return false;
    return writeFile(dir + "/run.json", R"({"format": "msts-figures", "version": 1, "files": []})");
}

const QByteArray kRunJson = R"({"format": "msts-run", "version": 1})";

enum class Kinds { Run, MonteCarlo, Figures };

std::vector<const OutputKind *> kindsOf(Kinds k)
{
    switch (k) {
    case Kinds::Run:
        return runOutputKinds();
    case Kinds::MonteCarlo:
        return monteCarloOutputKinds();
    case Kinds::Figures:
        return figuresOutputKinds();
    }
    return {};
}

// Builds the case's target (dir, in parent) for replaceRules.
bool setUp(const QString &setup, const QString &parent, const QString &dir)
{
    const auto mk = [&] { return QDir().mkpath(dir); };
    if (setup == "absent")
        return true;
    if (setup == "empty folder")
        return mk();
    if (setup == "run.json {} and thesis.tex")
        return mk() && writeFile(dir + "/run.json", "{}") && writeFile(dir + "/thesis.tex", "x");
    if (setup == "run.json {}")
        return mk() && writeFile(dir + "/run.json", "{}");
    if (setup == "run.json not json")
        return mk() && writeFile(dir + "/run.json", "hello");
    if (setup == "run.json an array")
        return mk() && writeFile(dir + "/run.json", "[1]");
    if (setup == "run.json a folder")
        return mk() && QDir().mkpath(dir + "/run.json");
    if (setup == "run.json a symlink")
        return mk() && writeFile(parent + "/elsewhere.json", kRunJson)
            && QFile::link(parent + "/elsewhere.json", dir + "/run.json");
    if (setup == "foreign format")
        return mk() && writeFile(dir + "/run.json", R"({"format": "latex-project", "version": 1})");
    if (setup == "another msts format")
        return writeFiguresFolder(dir, {"mia-error.png"});
    if (setup == "wrong version")
        return mk() && writeFile(dir + "/run.json", R"({"format": "msts-run", "version": 2})");
    if (setup == "version a string")
        return mk() && writeFile(dir + "/run.json", R"({"format": "msts-run", "version": "1"})");
    if (setup == "no run.json")
        return mk() && writeFile(dir + "/tracks.csv", "x");
    if (setup == "earlier run")
        return writeRealRun(dir);
    if (setup == "earlier run and an extra file")
        return writeRealRun(dir) && writeFile(dir + "/notes.txt", "mine");
    if (setup == "earlier run and a hidden file")
        return writeRealRun(dir) && writeFile(dir + "/.notes", "mine");
    if (setup == "earlier run and a subfolder")
        return writeRealRun(dir) && QDir().mkpath(dir + "/data") && writeFile(dir + "/data/a.csv", "mine");
    if (setup == "earlier run, a csv as a symlink")
        return writeRealRun(dir) && writeFile(parent + "/precious.csv", "mine") && QFile::remove(dir + "/tracks.csv")
            && QFile::link(parent + "/precious.csv", dir + "/tracks.csv");
    if (setup == "symlink to an earlier run")
        return writeRealRun(parent + "/real") && QFile::link(parent + "/real", dir);
    if (setup == "symlink to nothing")
        return QFile::link(parent + "/nowhere", dir);
    if (setup == "a file")
        return writeFile(dir, "text");
    if (setup == "earlier study")
        return writeRealStudy(dir, false);
    if (setup == "earlier shard")
        return writeRealStudy(dir, true);
    if (setup == "study holding a shard's file")
        return writeRealStudy(dir, false) && writeFile(dir + "/blocks.csv", "x");
    if (setup == "earlier figures")
        return writeFiguresFolder(dir, {"mia-trajectories.png", "mia-headings.png", "mia-error.png",
                                        "ecm-trajectories.svg", "comparison-rmse.svg"});
    if (setup == "figures of an unknown policy")
        return writeFiguresFolder(dir, {"thesis-trajectories.png"});
    qWarning("unknown setup %s", qPrintable(setup));
    return false;
}

class ScopedUmask {
public:
    explicit ScopedUmask(mode_t mask) : m_previous(::umask(mask)) {}
    ~ScopedUmask() { ::umask(m_previous); }

private:
    mode_t m_previous;
};

unsigned modeOf(const QString &path)
{
    struct stat st = {};
    if (::lstat(QFile::encodeName(path).constData(), &st) != 0)
        return 0xFFFF;
    return st.st_mode & 07777;
}

// An owner file as AtomicFolder writes it.
QByteArray ownerFile(qint64 pid, const QString &host, qint64 startedMs)
{
    return QStringLiteral("msts temporary folder\npid %1\nhost %2\nstarted_ms %3\n").arg(pid).arg(host).arg(startedMs).toUtf8();
}

QString thisHost()
{
    char name[256] = {};
    ::gethostname(name, sizeof name - 1);
    return QString::fromLocal8Bit(name);
}

// The pid of a process that has finished (and been reaped).
qint64 deadPid()
{
    QProcess p;
    p.start(QStringLiteral("/bin/sh"), {QStringLiteral("-c"), QStringLiteral("exit 0")});
    if (!p.waitForStarted(10000))
        return -1;
    const qint64 pid = p.processId();
    p.waitForFinished(10000);
    return pid;
}

bool setOld(const QString &path)
{
    const timespec times[2] = {{QDateTime::currentSecsSinceEpoch() - 3600, 0}, {QDateTime::currentSecsSinceEpoch() - 3600, 0}};
    return ::utimensat(AT_FDCWD, QFile::encodeName(path).constData(), times, AT_SYMLINK_NOFOLLOW) == 0;
}

} // namespace

class TestAtomicFolder : public QObject {
    Q_OBJECT

private slots:
  void savedFileReplacesOnlyARegularFile();
  void replaceRules_data();
  void replaceRules();
  void unusableNames();
  void modesFollowTheUmask_data();
  void modesFollowTheUmask();
  void exchangeLeavesTheTargetComplete();
  void renameFallbackReplacesToo_data();
  void renameFallbackReplacesToo();
  void preflightLeavesNothing();
  void staleTemporariesRemovedOnlyWhenOurs();
  void writeErrorsSayWhy();
};

void TestAtomicFolder::replaceRules_data()
{
    QTest::addColumn<QString>("setup");
    QTest::addColumn<int>("kinds");
    QTest::addColumn<bool>("replaced");
    QTest::addColumn<QString>("named"); // what a refusal must name

    const int run = static_cast<int>(Kinds::Run);
    const int mc = static_cast<int>(Kinds::MonteCarlo);
    const int fig = static_cast<int>(Kinds::Figures);
    QTest::newRow("absent") << "absent" << run << true << "";
    QTest::newRow("empty folder") << "empty folder" << run << true << "";
    QTest::newRow("earlier run") << "earlier run" << run << true << "";
    QTest::newRow("earlier study") << "earlier study" << mc << true << "";
    QTest::newRow("earlier shard") << "earlier shard" << mc << true << "";
    QTest::newRow("earlier figures") << "earlier figures" << fig << true << "";

    QTest::newRow("run.json {} and thesis.tex") << "run.json {} and thesis.tex" << run << false << "it holds thesis.tex, which msts did not write";
    QTest::newRow("run.json {} (mc)") << "run.json {} and thesis.tex" << mc << false << "thesis.tex";
    QTest::newRow("run.json {} (figures)") << "run.json {} and thesis.tex" << fig << false << "thesis.tex";
    QTest::newRow("run.json {} alone") << "run.json {}" << run << false << "names no format";
    QTest::newRow("run.json not JSON") << "run.json not json" << run << false << "not a JSON object";
    QTest::newRow("run.json an array") << "run.json an array" << run << false << "not a JSON object";
    QTest::newRow("run.json a folder") << "run.json a folder" << run << false << "the folder run.json";
    QTest::newRow("run.json a symlink") << "run.json a symlink" << run << false << "the symbolic link run.json";
    QTest::newRow("foreign format") << "foreign format" << run << false << "format 'latex-project'";
    QTest::newRow("figures for run") << "another msts format" << run << false << "format 'msts-figures'";
    QTest::newRow("run for montecarlo") << "earlier run" << mc << false << "format 'msts-run'";
    QTest::newRow("study for run") << "earlier study" << run << false << "format 'msts-montecarlo'";
    QTest::newRow("wrong version") << "wrong version" << run << false << "version 2";
    QTest::newRow("version a string") << "version a string" << run << false << "no version number";
    QTest::newRow("no run.json") << "no run.json" << run << false << "no run.json";
    QTest::newRow("extra file") << "earlier run and an extra file" << run << false << "notes.txt";
    QTest::newRow("hidden file") << "earlier run and a hidden file" << run << false << ".notes";
    QTest::newRow("extra subfolder") << "earlier run and a subfolder" << run << false << "the folder data";
    QTest::newRow("csv a symlink") << "earlier run, a csv as a symlink" << run << false << "the symbolic link tracks.csv";
    QTest::newRow("symlinked target") << "symlink to an earlier run" << run << false << "symbolic link";
    QTest::newRow("dangling symlink") << "symlink to nothing" << run << false << "symbolic link";
    QTest::newRow("a file") << "a file" << run << false << "not a folder";
    QTest::newRow("study with a shard file") << "study holding a shard's file" << mc << false
                                             << "it holds blocks.csv, which a 'msts-montecarlo' folder does not hold";
    QTest::newRow("figures of no policy") << "figures of an unknown policy" << fig << false << "thesis-trajectories.png";
}

void TestAtomicFolder::replaceRules()
{
    QFETCH(QString, setup);
    QFETCH(int, kinds);
    QFETCH(bool, replaced);
    QFETCH(QString, named);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("p"));
    QVERIFY(setUp(setup, parent.path(), dir));
    const QStringList before = snapshot(parent.path());

    AtomicFolder folder(dir.toStdString(), kindsOf(static_cast<Kinds>(kinds)));
    const bool ok = folder.checkTarget();
    const QString error = QString::fromStdString(folder.errorString());
    QVERIFY2(ok == replaced, qPrintable(error));
    if (!replaced) {
        QVERIFY(folder.inTheWay());
        QVERIFY2(error.startsWith(dir + QStringLiteral(": not replacing it: ")), qPrintable(error));
        QVERIFY2(error.contains(named), qPrintable(error));
        QVERIFY(!folder.preflight());
        QVERIFY(folder.inTheWay());
        QVERIFY(!folder.create());
        QCOMPARE(snapshot(parent.path()), before); // nothing touched, nothing created
        return;
    }
    QVERIFY2(folder.preflight(), folder.errorString().c_str());
    QCOMPARE(snapshot(parent.path()), before);
    QVERIFY2(folder.create(), folder.errorString().c_str());
    QVERIFY(writeFile(folder.filePath(QStringLiteral("run.json")), "new"));
    QVERIFY2(folder.commit(), folder.errorString().c_str());
    QVERIFY(folder.published());
    QCOMPARE(folder.warning(), std::string());
    QCOMPARE(entries(dir), QStringList{QStringLiteral("run.json")}); // the old files went with the old folder
    QCOMPARE(readAll(dir + "/run.json"), QByteArray("new"));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("p")});
}

void TestAtomicFolder::unusableNames()
{
    for (const char *name : {"/", "/tmp/.."}) {
        AtomicFolder folder(name, runOutputKinds());
        QVERIFY2(!folder.checkTarget(), name);
        QVERIFY(folder.inTheWay());
        QVERIFY2(QString::fromStdString(folder.errorString()).contains(QStringLiteral("not a usable output folder name")),
                 folder.errorString().c_str());
    }
}

void TestAtomicFolder::modesFollowTheUmask_data()
{
    QTest::addColumn<unsigned>("mask");
    QTest::addColumn<unsigned>("folderMode");
    QTest::addColumn<unsigned>("fileMode");
    QTest::newRow("022") << 022u << 0755u << 0644u;
    QTest::newRow("027") << 027u << 0750u << 0640u;
    QTest::newRow("077") << 077u << 0700u << 0600u;
}

void TestAtomicFolder::modesFollowTheUmask()
{
    QFETCH(unsigned, mask);
    QFETCH(unsigned, folderMode);
    QFETCH(unsigned, fileMode);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const ScopedUmask umask(static_cast<mode_t>(mask));
    QCOMPARE(AtomicFolder::currentUmask(), mask);
    const QString dir = parent.filePath(QStringLiteral("made/for/run"));
    QVERIFY(writeRealRun(dir));
    QCOMPARE(modeOf(dir), folderMode);
    QCOMPARE(modeOf(parent.filePath(QStringLiteral("made"))), folderMode);
    for (const QString &name : entries(dir))
        QCOMPARE(modeOf(dir + '/' + name), fileMode);
    // Replacing it (the exchange) gives the same.
    QVERIFY(writeRealRun(dir));
    QCOMPARE(modeOf(dir), folderMode);
    QCOMPARE(modeOf(dir + "/run.json"), fileMode);
}

void TestAtomicFolder::exchangeLeavesTheTargetComplete()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("run"));
    QVERIFY(writeRealRun(dir));
    struct stat oldTarget = {};
    QCOMPARE(::stat(QFile::encodeName(dir).constData(), &oldTarget), 0);

    AtomicFolder folder(dir.toStdString(), runOutputKinds());
    QVERIFY(folder.create());
    const QString temp = QFileInfo(folder.filePath(QStringLiteral("x"))).path();
    QVERIFY2(QFileInfo(temp).fileName().startsWith(QStringLiteral(".run.tmp-")), qPrintable(temp));
    QCOMPARE(entries(temp), QStringList{QStringLiteral(".msts-owner")});
    for (const char *name : {"tracks.csv", "platforms.csv", "measurements.csv", "decisions.csv", "run.json"})
        QVERIFY(writeFile(folder.filePath(QLatin1String(name)), QByteArray("new ") + name));
    struct stat newFolder = {};
    QCOMPARE(::stat(QFile::encodeName(temp).constData(), &newFolder), 0);
    QVERIFY(folder.commit());
    QVERIFY(folder.published());
    // The target is the folder that was written, moved in one step (the same inode), complete,
    // without the owner file; the old one and the temporary name are gone.
    struct stat target = {};
    QCOMPARE(::stat(QFile::encodeName(dir).constData(), &target), 0);
    QCOMPARE(target.st_ino, newFolder.st_ino);
    QVERIFY(target.st_ino != oldTarget.st_ino);
    QCOMPARE(entries(dir), (QStringList{"decisions.csv", "measurements.csv", "platforms.csv", "run.json", "tracks.csv"}));
    QCOMPARE(readAll(dir + "/tracks.csv"), QByteArray("new tracks.csv"));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("run")});
}

void TestAtomicFolder::renameFallbackReplacesToo_data()
{
    QTest::addColumn<bool>("earlier");
    QTest::newRow("absent target") << false;
    QTest::newRow("earlier run") << true;
}

void TestAtomicFolder::renameFallbackReplacesToo()
{
    QFETCH(bool, earlier);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("run"));
    if (earlier)
        QVERIFY(writeRealRun(dir));
    AtomicFolder::useRenameFallbackForTesting(true);
    AtomicFolder folder(dir.toStdString(), runOutputKinds());
    const bool created = folder.create();
    const bool written = created && writeFile(folder.filePath(QStringLiteral("run.json")), "new");
    const bool committed = written && folder.commit();
    AtomicFolder::useRenameFallbackForTesting(false);
    QVERIFY2(committed, folder.errorString().c_str());
    QVERIFY(folder.published());
    QCOMPARE(folder.warning(), std::string());
    QCOMPARE(entries(dir), QStringList{QStringLiteral("run.json")});
    QCOMPARE(readAll(dir + "/run.json"), QByteArray("new"));
    QCOMPARE(entries(parent.path()), QStringList{QStringLiteral("run")}); // no .run.old-* left
}

void TestAtomicFolder::preflightLeavesNothing()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    AtomicFolder present(parent.filePath(QStringLiteral("out")).toStdString(), runOutputKinds());
    QVERIFY(present.preflight());
    QCOMPARE(entries(parent.path()), QStringList{});
    // A parent that does not exist yet: its nearest existing ancestor decides; nothing is made.
    AtomicFolder deep(parent.filePath(QStringLiteral("a/b/out")).toStdString(), runOutputKinds());
    QVERIFY(deep.preflight());
    QCOMPARE(entries(parent.path()), QStringList{});
    // An ancestor that is a file.
    QVERIFY(writeFile(parent.filePath(QStringLiteral("f")), "x"));
    AtomicFolder underFile(parent.filePath(QStringLiteral("f/b/out")).toStdString(), runOutputKinds());
    QVERIFY(!underFile.preflight());
    QVERIFY(!underFile.inTheWay());
    QVERIFY2(QString::fromStdString(underFile.errorString()).contains(QStringLiteral("not a folder")),
             underFile.errorString().c_str());
}

void TestAtomicFolder::staleTemporariesRemovedOnlyWhenOurs()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    AtomicFolder started(parent.filePath(QStringLiteral("x")).toStdString(), runOutputKinds()); // our start time
    const qint64 dead = deadPid();
    QVERIFY(dead > 0);
    const qint64 hourAgo = QDateTime::currentMSecsSinceEpoch() - 3600 * 1000;
    const QString host = thisHost();
    struct Case {
        const char *name;
        QByteArray owner; // empty: none
        QStringList files;
        bool removed;
    };
    const std::vector<Case> cases{
        {".run.tmp-AAAAAA", ownerFile(dead, host, hourAgo), {"tracks.csv", "run.json"}, true},
        {".study.tmp-Bb1234", ownerFile(dead, host, hourAgo), {"summary.csv"}, true},
        {".empty.tmp-CCCCCC", ownerFile(dead, host, hourAgo), {}, true},
        {".x.tmp-abc123", QByteArray(), {"tracks.csv"}, false},                               // no owner file
        {".alive.tmp-DDDDDD", ownerFile(::getpid(), host, hourAgo), {"tracks.csv"}, false},   // still running
        {".host.tmp-EEEEEE", ownerFile(dead, host + "-other", hourAgo), {"tracks.csv"}, false}, // another machine
        {".young.tmp-FFFFFF", ownerFile(dead, host, hourAgo + 7200 * 1000), {"tracks.csv"}, false}, // newer than us
        {".thesis.tmp-GGGGGG", ownerFile(dead, host, hourAgo), {"thesis.tex"}, false},      // not our file
        {".bad.tmp-HHHHHH", QByteArray("pid 1\n"), {"tracks.csv"}, false},                  // not our owner file
        {"run.tmp-IIIIII", ownerFile(dead, host, hourAgo), {"tracks.csv"}, false},          // not our name
        {".short.tmp-JJJ", ownerFile(dead, host, hourAgo), {"tracks.csv"}, false},          // not our name
    };
    for (const Case &c : cases) {
        const QString dir = parent.filePath(QLatin1String(c.name));
        QVERIFY(QDir().mkpath(dir));
        for (const QString &f : c.files)
            QVERIFY(writeFile(dir + '/' + f, "partial"));
        if (!c.owner.isEmpty())
            QVERIFY(writeFile(dir + "/.msts-owner", c.owner));
        QVERIFY(setOld(dir));
    }
    // A subfolder inside an otherwise stale folder; a symbolic link named like one.
    const QString withFolder = parent.filePath(QStringLiteral(".sub.tmp-KKKKKK"));
    QVERIFY(QDir().mkpath(withFolder + "/data"));
    QVERIFY(writeFile(withFolder + "/.msts-owner", ownerFile(dead, host, hourAgo)));
    QVERIFY(setOld(withFolder));
    QVERIFY(QFile::link(parent.filePath(QStringLiteral(".run.tmp-AAAAAA")), parent.filePath(QStringLiteral(".link.tmp-LLLLLL"))));

    QStringList expected;
    for (const Case &c : cases)
        if (!c.removed)
            expected << QLatin1String(c.name);
    expected << QStringLiteral(".sub.tmp-KKKKKK") << QStringLiteral(".link.tmp-LLLLLL");
    expected.sort();
    QCOMPARE(AtomicFolder::removeStaleTemporaries(parent.path()), 3);
    QCOMPARE(entries(parent.path()), expected);
    QCOMPARE(entries(parent.filePath(QStringLiteral(".x.tmp-abc123"))), QStringList{QStringLiteral("tracks.csv")});
    // create() does the same in its parent.
    QVERIFY(QDir().mkpath(parent.filePath(QStringLiteral(".again.tmp-MMMMMM"))));
    QVERIFY(writeFile(parent.filePath(QStringLiteral(".again.tmp-MMMMMM/.msts-owner")), ownerFile(dead, host, hourAgo)));
    QVERIFY(setOld(parent.filePath(QStringLiteral(".again.tmp-MMMMMM"))));
    QVERIFY(started.create());
    QVERIFY(!QFileInfo::exists(parent.filePath(QStringLiteral(".again.tmp-MMMMMM"))));
    started.discard();
    QCOMPARE(entries(parent.path()), expected);
}

void TestAtomicFolder::writeErrorsSayWhy()
{
    // A real ENOSPC: /dev/full.
    QString error;
    QVERIFY(!writeWholeFile(QStringLiteral("/dev/full"), QByteArray(1 << 20, 'x'), error));
    QVERIFY2(error.startsWith(QStringLiteral("/dev/full: cannot write: ")), qPrintable(error));
    QVERIFY2(error.contains(QStringLiteral("No space left on device")), qPrintable(error));
    QVERIFY(!writeWholeFile(QStringLiteral("/dev/full"), QByteArray(10, 'x'), error)); // buffered: fails at the flush
    QVERIFY2(error.contains(QStringLiteral("No space left on device")), qPrintable(error));
    // A short write (a full disk's large write) sets no QFile error: errno says why.
    QFile none;
    QCOMPARE(writeErrorText(none, ENOSPC), QStringLiteral("No space left on device"));
    QCOMPARE(writeErrorText(none, 0), QStringLiteral("write incomplete"));
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    QVERIFY(!writeWholeFile(parent.filePath(QStringLiteral("missing/x")), "x", error));
    QVERIFY2(error.contains(QStringLiteral("No such file or directory")), qPrintable(error));
}

// The single files (a saved scenario, an exported chart or map) are written by saveFileAtomically:
// a regular file is replaced whole, with nothing left beside it; a FIFO, a device or a folder in
// the way is refused and left as it was (a rename over it would have replaced it).
void TestAtomicFolder::savedFileReplacesOnlyARegularFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString file = dir.filePath(QStringLiteral("chart.png"));
    QString reason;
    QVERIFY2(saveFileAtomically(file, "first", reason), qPrintable(reason));
    QVERIFY2(saveFileAtomically(file, "second", reason), qPrintable(reason));
    QCOMPARE(test::readAll(file), QByteArray("second"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
             QStringList{QStringLiteral("chart.png")});

    const QString fifo = dir.filePath(QStringLiteral("pipe"));
    QCOMPARE(::mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QVERIFY(!saveFileAtomically(fifo, "data", reason));
    QCOMPARE(reason, QStringLiteral("not a regular file"));
    struct stat st {};
    QCOMPARE(::lstat(QFile::encodeName(fifo).constData(), &st), 0);
    QVERIFY(S_ISFIFO(st.st_mode));

    const QString folder = dir.filePath(QStringLiteral("folder"));
    QVERIFY(QDir().mkdir(folder));
    QVERIFY(!saveFileAtomically(folder, "data", reason));
    QCOMPARE(reason, QStringLiteral("a folder is in the way"));
    QVERIFY(QFileInfo(folder).isDir());
    QCOMPARE(QDir(dir.path()).entryList(QDir::AllEntries | QDir::System | QDir::NoDotAndDotDot | QDir::Hidden).size(),
             3);
}

QTEST_GUILESS_MAIN(TestAtomicFolder)
#include "tst_atomicfolder.moc"
