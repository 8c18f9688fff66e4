#pragma once
// Running the `msts` executable from a test (MSTS_CLI_PATH, set by tests/CMakeLists.txt) and
// describing what it did when an assertion fails.
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>

namespace msts::test {

struct CliResult {
    bool finished = false; // exited normally within the timeout
    int exitCode = -1;
    QString out;
    QString err;
};

// Runs msts with the arguments and waits up to timeoutMs; environment: the test's, unless given.
inline CliResult runMsts(const QStringList &arguments, int timeoutMs = 120000,
                         const QProcessEnvironment &environment = QProcessEnvironment::systemEnvironment())
{
    QProcess process;
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(MSTS_CLI_PATH), arguments);
    CliResult r;
    if (!process.waitForStarted(10000))
        return r;
    const bool done = process.waitForFinished(timeoutMs);
    if (!done)
        process.kill();
    r.finished = done && process.exitStatus() == QProcess::NormalExit;
    r.exitCode = process.exitCode();
    r.out = QString::fromUtf8(process.readAllStandardOutput());
    r.err = QString::fromUtf8(process.readAllStandardError());
    return r;
}

inline QString describe(const CliResult &r)
{
    return QStringLiteral("exit %1\nstdout:\n%2\nstderr:\n%3").arg(r.exitCode).arg(r.out, r.err);
}

inline QString paperScenarioPath() { return QStringLiteral(MSTS_SOURCE_DIR "/scenarios/paper-2010.msts.json"); }

} // namespace msts::test
