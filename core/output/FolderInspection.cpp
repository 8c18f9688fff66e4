#include "output/FolderInspection.h"

#include "output/AtomicFolder.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QStringList>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace msts::output_detail {
namespace {

constexpr qint64 kMaxRunJsonBytes = 64 << 20; // far above any run.json msts writes

QString describe(const Entry &e)
{
    if (S_ISREG(e.mode))
        return e.name;
    if (S_ISDIR(e.mode))
        return QStringLiteral("the folder %1").arg(e.name);
    if (S_ISLNK(e.mode))
        return QStringLiteral("the symbolic link %1").arg(e.name);
    return QStringLiteral("the special file %1").arg(e.name);
}

// "it holds thesis.tex, which msts did not write", "it holds the folder data and 2 more entries
// msts did not write" (clause: "msts did not write").
QString foreign(const std::vector<Entry> &offenders, const QString &clause)
{
    if (offenders.size() == 1)
        return QStringLiteral("it holds %1, which %2").arg(describe(offenders.front()), clause);
    return QStringLiteral("it holds %1 and %2 more %3 %4")
        .arg(describe(offenders.front()))
        .arg(offenders.size() - 1)
        .arg(offenders.size() == 2 ? QStringLiteral("entry") : QStringLiteral("entries"), clause);
}

QString formatList(const std::vector<const OutputKind *> &kinds)
{
    QStringList names;
    for (const OutputKind *k : kinds)
        names << QStringLiteral("'%1'").arg(QLatin1String(k->format));
    return names.join(QStringLiteral(" or "));
}

} // namespace

QByteArray enc(const QString &path) { return QFile::encodeName(path); }

QString systemError(int error) { return QString::fromLocal8Bit(std::strerror(error)); }

bool listEntries(const QString &path, std::vector<Entry> &entries, int &error)
{
    DIR *dir = ::opendir(enc(path).constData());
    if (!dir) {
        error = errno;
        return false;
    }
    const int fd = ::dirfd(dir);
    while (const dirent *e = ::readdir(dir)) {
        if (std::strcmp(e->d_name, ".") == 0 || std::strcmp(e->d_name, "..") == 0)
            continue;
        struct stat st = {};
        Entry entry;
        entry.name = QFile::decodeName(e->d_name);
        if (::fstatat(fd, e->d_name, &st, AT_SYMLINK_NOFOLLOW) == 0)
            entry.mode = st.st_mode;
        entries.push_back(entry);
    }
    ::closedir(dir);
    std::sort(entries.begin(), entries.end(), [](const Entry &a, const Entry &b) { return a.name < b.name; });
    return true;
}

bool writesFile(const OutputKind &kind, const QString &name)
{
    return name == QLatin1String(AtomicFolder::kMarkerFile) || (kind.isFile && kind.isFile(name));
}

Inspection inspect(const QString &path, const std::vector<const OutputKind *> &kinds)
{
    const auto inTheWay = [](const QString &why) { return Inspection{Verdict::InTheWay, why, {}}; };
    const auto unreadable = [](const QString &what, int error) {
        return Inspection{Verdict::Unreadable, QStringLiteral("%1: %2").arg(what, systemError(error)), {}};
    };
    struct stat st = {};
    if (::lstat(enc(path).constData(), &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR) // ENOTDIR: an ancestor is a file (create() says so)
            return {};
        return unreadable(QStringLiteral("cannot examine it"), errno);
    }
    if (S_ISLNK(st.st_mode))
        return inTheWay(QStringLiteral("it is a symbolic link (msts replaces only a real folder)"));
    if (S_ISREG(st.st_mode))
        return inTheWay(QStringLiteral("it is a file, not a folder"));
    if (!S_ISDIR(st.st_mode))
        return inTheWay(QStringLiteral("it is not a folder"));

    std::vector<Entry> entries;
    int error = 0;
    if (!listEntries(path, entries, error))
        return unreadable(QStringLiteral("cannot read it"), error);
    if (entries.empty())
        return {Verdict::Replaceable, QString(), {}};

    // First anything msts never writes, by name or by type: that names the user's own file.
    const std::vector<const OutputKind *> all = allOutputKinds();
    std::vector<Entry> offenders;
    const Entry *marker = nullptr;
    for (const Entry &e : entries) {
        if (e.name == QLatin1String(AtomicFolder::kMarkerFile))
            marker = &e;
        const bool known = std::any_of(all.begin(), all.end(), [&](const OutputKind *k) { return writesFile(*k, e.name); });
        if (!known || !S_ISREG(e.mode))
            offenders.push_back(e);
    }
    if (!offenders.empty())
        return inTheWay(foreign(offenders, QStringLiteral("msts did not write")));
    if (!marker)
        return inTheWay(QStringLiteral("it holds %1 but no run.json, so it is not a complete msts output").arg(entries.front().name));

    QFile file(path + QLatin1Char('/') + QLatin1String(AtomicFolder::kMarkerFile));
    if (!file.open(QIODevice::ReadOnly))
        return Inspection{Verdict::Unreadable, QStringLiteral("cannot read its run.json: %1").arg(file.errorString()), {}};
    if (file.size() > kMaxRunJsonBytes)
        return inTheWay(QStringLiteral("its run.json is larger than any msts writes"));
    QJsonParseError parse;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parse);
    if (parse.error != QJsonParseError::NoError || !doc.isObject())
        return inTheWay(QStringLiteral("its run.json is not a JSON object, so msts did not write it"));
    const QJsonObject run = doc.object();
    const QJsonValue format = run.value(QStringLiteral("format"));
    if (!format.isString())
        return inTheWay(QStringLiteral("its run.json names no format, so msts did not write it"));
    const auto kind = std::find_if(kinds.begin(), kinds.end(),
                                   [&](const OutputKind *k) { return format.toString() == QLatin1String(k->format); });
    if (kind == kinds.end())
        return inTheWay(QStringLiteral("its run.json has format '%1'; this command replaces only %2 folders")
                            .arg(format.toString(), formatList(kinds)));
    const QJsonValue version = run.value(QStringLiteral("version"));
    if (!version.isDouble())
        return inTheWay(QStringLiteral("its run.json has format '%1' but no version number").arg(format.toString()));
    if (version.toDouble() != (*kind)->version)
        return inTheWay(QStringLiteral("its run.json has format '%1' version %2; this msts writes version %3")
                            .arg(format.toString(), QString::number(version.toDouble()), QString::number((*kind)->version)));

    // Every entry must be one this folder's own kind writes (a run folder holding summary.csv is not one).
    for (const Entry &e : entries)
        if (!writesFile(**kind, e.name))
            offenders.push_back(e);
    if (!offenders.empty())
        return inTheWay(foreign(offenders, QStringLiteral("a '%1' folder does not hold").arg(format.toString())));

    Inspection ok{Verdict::Replaceable, QString(), {}};
    for (const Entry &e : entries)
        ok.files.push_back(e.name);
    return ok;
}

bool removeFilesAndFolder(const QString &dir, const std::vector<QString> &files, int &error)
{
    for (const QString &f : files)
        if (::unlink(enc(dir + QLatin1Char('/') + f).constData()) != 0 && errno != ENOENT) {
            error = errno;
            return false;
        }
    if (::rmdir(enc(dir).constData()) != 0) {
        error = errno;
        return false;
    }
    return true;
}

} // namespace msts::output_detail
