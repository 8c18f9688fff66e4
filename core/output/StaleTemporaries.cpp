#include "output/StaleTemporaries.h"

#include "output/AtomicFolder.h"
#include "output/FolderInspection.h"
#include "output/OutputKinds.h"

#include <QDateTime>
#include <QFile>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <cerrno>
#include <vector>

#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace msts {
namespace {

using namespace output_detail;

const char *const kOwnerHeader = "msts temporary folder";

QString hostName()
{
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0)
        return QString();
    return QString::fromLocal8Bit(name);
}

struct Owner {
    long long pid = 0;
    QString host;
    qint64 startedMs = 0;
};

bool readOwner(const QString &path, Owner &owner)
{
    struct stat st = {};
    if (::lstat(enc(path).constData(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_size > 4096)
        return false;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return false;
    const QStringList lines = QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'));
    if (lines.size() < 4 || lines[0] != QLatin1String(kOwnerHeader) || !lines[1].startsWith(QLatin1String("pid "))
        || !lines[2].startsWith(QLatin1String("host ")) || !lines[3].startsWith(QLatin1String("started_ms ")))
        return false;
    bool pidOk = false, startOk = false;
    owner.pid = lines[1].mid(4).toLongLong(&pidOk);
    owner.host = lines[2].mid(5);
    owner.startedMs = lines[3].mid(11).toLongLong(&startOk);
    return pidOk && startOk && owner.pid > 0;
}

bool processIsGone(long long pid) { return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

} // namespace

namespace output_detail {

qint64 processStartMs()
{
    static const qint64 start = QDateTime::currentMSecsSinceEpoch();
    return start;
}

QByteArray ownerText()
{
    return QStringLiteral("%1\npid %2\nhost %3\nstarted_ms %4\n")
        .arg(QLatin1String(kOwnerHeader))
        .arg(static_cast<long long>(::getpid()))
        .arg(hostName())
        .arg(processStartMs())
        .toUtf8();
}

} // namespace output_detail

int AtomicFolder::removeStaleTemporaries(const QString &parent)
{
    static const QRegularExpression temporaryName(QStringLiteral("^\\..+\\.tmp-[A-Za-z0-9]{6}$"));
    std::vector<Entry> entries;
    int error = 0;
    if (!listEntries(parent, entries, error))
        return 0;
    const std::vector<const OutputKind *> kinds = allOutputKinds();
    const QString host = hostName();
    const qint64 startMs = processStartMs();
    int removed = 0;
    for (const Entry &e : entries) {
        if (!S_ISDIR(e.mode) || !temporaryName.match(e.name).hasMatch())
            continue;
        const QString dir = parent + QLatin1Char('/') + e.name;
        struct stat st = {};
        if (::lstat(enc(dir).constData(), &st) != 0 || !S_ISDIR(st.st_mode) || st.st_uid != ::geteuid())
            continue;
        Owner owner;
        if (!readOwner(dir + QLatin1Char('/') + QLatin1String(kOwnerFile), owner) || owner.host != host
            || owner.startedMs >= startMs || static_cast<qint64>(st.st_mtime) * 1000 >= startMs || !processIsGone(owner.pid))
            continue;
        std::vector<Entry> inside;
        if (!listEntries(dir, inside, error))
            continue;
        std::vector<QString> files;
        bool ours = true;
        for (const Entry &f : inside) {
            const bool known = f.name == QLatin1String(kOwnerFile)
                || std::any_of(kinds.begin(), kinds.end(), [&](const OutputKind *k) { return writesFile(*k, f.name); });
            ours = ours && known && S_ISREG(f.mode);
            if (f.name != QLatin1String(kOwnerFile))
                files.push_back(f.name);
        }
        if (!ours)
            continue;
        files.push_back(QLatin1String(kOwnerFile)); // last: a folder half removed stays recognisable
        if (removeFilesAndFolder(dir, files, error))
            ++removed;
    }
    return removed;
}

} // namespace msts
