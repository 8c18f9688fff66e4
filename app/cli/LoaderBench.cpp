#include "LoaderBench.h"

#include "CommandLine.h"
#include "policy/PolicyRegistry.h"

#include "scenario/ScenarioIo.h"

#include <QByteArray>
#include <QFile>
#include <QTemporaryDir>

#include <chrono>
#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

namespace msts::cli {
namespace {

constexpr qsizetype kMiB = 1024 * 1024;
// A child that exceeds these is stopped (and reported as such) rather than allowed to take the
// machine (4 GiB of address space): the unbounded loader grew past 4.8 GB on /dev/zero.
constexpr rlim_t kChildMemoryLimit = rlim_t(4) * 1024 * 1024 * 1024;
constexpr unsigned kChildTimeLimitS = 120;

const char *const kHead = "{\n  \"format\": \"msts-scenario\",\n  \"version\": 1,\n";
const char *const kBody = "  \"transmitters\": [ { \"name\": \"Base\", \"position_m\": [0, 0] } ],\n"
                          "  \"receivers\": [ { \"name\": \"UAV 1\", \"position_m\": [10000, 20000] } ],\n"
                          "  \"targets\": [ { \"name\": \"Target\", \"position_m\": [0, 50000] } ]\n}\n";

struct LoaderCase {
    std::string name;
    std::string path;                            // the file loaded
    std::function<QByteArray()> generate;        // its content; none for a device
};

QByteArray unknownKey(qsizetype bytes)
{
    return QByteArray(kHead) + "  \"" + QByteArray(bytes, 'k') + "\": 1,\n" + kBody;
}

QByteArray hugeArray(qsizetype bytes)
{
    QByteArray text = QByteArray(kHead) + "  \"seed\": [";
    text.reserve(bytes + 1024);
    while (text.size() < bytes)
        text += "0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,";
    return text + "0],\n" + kBody;
}

QByteArray validButHuge(qsizetype bytes)
{
    QByteArray text = QByteArray(kHead) + "  \"description\": \"";
    text += QByteArray(bytes - 1024 - text.size(), 'd');
    return text + "\",\n" + kBody;
}

QByteArray manyUnknownKeys(qsizetype bytes)
{
    QByteArray text = QByteArray(kHead);
    text.reserve(bytes + 1024);
    for (int i = 0; text.size() < bytes; ++i)
        text += "  \"k" + QByteArray::number(i) + "\": 0,\n";
    return text + kBody;
}

// Arrays of a million elements (the most the loader reads) under unknown keys, up to bytes.
QByteArray millionElementArrays(qsizetype bytes)
{
    QByteArray array = "[0";
    array.reserve(2 * 1000000 + 2);
    for (int i = 1; i < 1000000; ++i)
        array += ",0";
    array += "]";
    QByteArray text = QByteArray(kHead);
    text.reserve(bytes + array.size() + 1024);
    for (int i = 0; text.size() < bytes; ++i)
        text += "  \"a" + QByteArray::number(i) + "\": " + array + ",\n";
    return text + kBody;
}

struct Measured {
    double wallS = 0.0;
    double cpuS = 0.0; // user + system: less disturbed than the wall time on a busy machine
    long maxRssKiB = 0;
    std::string outcome;
};

// Runs one case in a child: loads the file, reports the first message's length through the exit
// status (0 valid, 1 invalid), and exits without tearing anything down.
Measured measure(const LoaderCase &c)
{
    Measured m;
    int pipeFds[2];
    if (::pipe(pipeFds) != 0) {
        m.outcome = "pipe() failed";
        return m;
    }
    const auto started = std::chrono::steady_clock::now();
    const pid_t child = ::fork();
    if (child == 0) {
        ::close(pipeFds[0]);
        const rlimit memory{kChildMemoryLimit, kChildMemoryLimit};
        ::setrlimit(RLIMIT_AS, &memory);
        ::alarm(kChildTimeLimitS);
        std::string summary;
        try {
            const ScenarioLoadResult r = loadScenarioFile(c.path, policyNames());
            if (r.ok()) {
                summary = "valid";
            } else {
                const std::string &first = r.errors.front().message;
                summary = std::to_string(r.errors.size()) + " error(s), first " + std::to_string(first.size())
                          + " chars: " + first.substr(0, 70);
            }
        } catch (const std::bad_alloc &) {
            summary = "out of memory (std::bad_alloc)";
        }
        for (char &ch : summary)
            if (ch == '\n')
                ch = ' ';
        [[maybe_unused]] const auto written = ::write(pipeFds[1], summary.data(), summary.size());
        ::_exit(0);
    }
    ::close(pipeFds[1]);
    if (child < 0) {
        ::close(pipeFds[0]);
        m.outcome = "fork() failed";
        return m;
    }
    std::string text;
    char buffer[512];
    for (ssize_t n; (n = ::read(pipeFds[0], buffer, sizeof buffer)) > 0;)
        text.append(buffer, static_cast<std::size_t>(n));
    ::close(pipeFds[0]);
    int status = 0;
    rusage usage{};
    ::wait4(child, &status, 0, &usage);
    m.wallS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    m.maxRssKiB = usage.ru_maxrss;
    m.cpuS = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec)
             + static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
    if (WIFSIGNALED(status))
        m.outcome = std::string("killed by signal ") + std::to_string(WTERMSIG(status))
                    + (WTERMSIG(status) == SIGALRM ? " (time limit)" : "");
    else
        m.outcome = text.empty() ? "no result (out of memory?)" : text;
    return m;
}

} // namespace

int runLoaderBench()
{
    QTemporaryDir dir;
    if (!dir.isValid()) {
        printErr("msts bench: cannot create a temporary folder for the loader inputs\n");
        return kExitFailure;
    }
    std::vector<LoaderCase> cases{
        {"16 MB unknown key", dir.filePath("unknown-key.msts.json").toStdString(), [] { return unknownKey(16 * kMiB); }},
        {"60 MB array", dir.filePath("array.msts.json").toStdString(), [] { return hugeArray(60 * kMiB); }},
        {"63 MB valid document", dir.filePath("valid.msts.json").toStdString(), [] { return validButHuge(63 * kMiB); }},
        {"60 MB of unknown keys", dir.filePath("keys.msts.json").toStdString(), [] { return manyUnknownKeys(60 * kMiB); }},
        {"60 MB of 1M-element arrays", dir.filePath("arrays.msts.json").toStdString(),
         [] { return millionElementArrays(60 * kMiB); }},
        {"/dev/zero", "/dev/zero", {}},
    };
    printOut(versionText() + " bench --loader: loadScenarioFile on large inputs, each in a child process\n");
    printOut(format("%-26s %10s %9s %9s %12s %9s  %s\n", "input", "size MB", "wall s", "cpu s", "peak RSS MB",
                    "RSS/size", "outcome"));
    for (const LoaderCase &c : cases) {
        qsizetype size = 0;
        if (c.generate) {
            const QByteArray content = c.generate();
            size = content.size();
            QFile file(QString::fromStdString(c.path));
            if (!file.open(QIODevice::WriteOnly) || file.write(content) != content.size()) {
                printErr("msts bench: cannot write " + c.path + "\n");
                return kExitFailure;
            }
        }
        const Measured m = measure(c);
        const double sizeMb = static_cast<double>(size) / 1e6;
        const double rssMb = static_cast<double>(m.maxRssKiB) * 1024.0 / 1e6;
        printOut(format("%-26s %10s %9.2f %9.2f %12.1f %9s  %s\n", c.name.c_str(),
                        size > 0 ? format("%.1f", sizeMb).c_str() : "-", m.wallS, m.cpuS, rssMb,
                        size > 0 ? format("%.1fx", rssMb / sizeMb).c_str() : "-", m.outcome.c_str()));
        if (c.generate)
            QFile::remove(QString::fromStdString(c.path));
    }
    return kExitOk;
}

} // namespace msts::cli
