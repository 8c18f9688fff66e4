#include "output/AtomicFolder.h"

#include "output/WriteError.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

#include <algorithm>
#include <cerrno>
#include <cstdio> // renameat2, RENAME_EXCHANGE, RENAME_NOREPLACE (glibc, _GNU_SOURCE)
#include <cstdlib>
#include <cstring>

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace msts {

const char *const AtomicFolder::kMarkerFile = "run.json";
const char *const AtomicFolder::kOwnerFile = ".msts-owner";

namespace {

const char *const kOwnerHeader = "msts temporary folder";
constexpr qint64 kMaxRunJsonBytes = 64 << 20; // far above any run.json msts writes
bool g_renameFallback = false;                 // useRenameFallbackForTesting()

QByteArray enc(const QString &path) { return QFile::encodeName(path); }

QString systemError(int error) { return QString::fromLocal8Bit(std::strerror(error)); }

// When this process started using AtomicFolder: a stale temporary folder must be older.
qint64 processStartMs()
{
    static const qint64 start = QDateTime::currentMSecsSinceEpoch();
    return start;
}

QString hostName()
{
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0)
        return QString();
    return QString::fromLocal8Bit(name);
}

struct Entry {
    QString name;
    mode_t mode = 0;
};

// The entries of a folder (not . and ..), not following symbolic links, sorted by name.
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

bool writesFile(const OutputKind &kind, const QString &name)
{
    return name == QLatin1String(AtomicFolder::kMarkerFile) || (kind.isFile && kind.isFile(name));
}

QString formatList(const std::vector<const OutputKind *> &kinds)
{
    QStringList names;
    for (const OutputKind *k : kinds)
        names << QStringLiteral("'%1'").arg(QLatin1String(k->format));
    return names.join(QStringLiteral(" or "));
}

enum class Verdict { Absent, Replaceable, InTheWay, Unreadable };

struct Inspection {
    Verdict verdict = Verdict::Absent;
    QString why;                // for InTheWay and Unreadable
    std::vector<QString> files; // a Replaceable folder's entries
};

// Whether `path` may be replaced by an output of one of `kinds` (AtomicFolder.h has the rules).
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

// mkdir -p with the reason on failure; folders get 0777 & ~umask, as mkdir(2) gives them.
bool makePath(const QString &dir, QString &why)
{
    struct stat st = {};
    if (::stat(enc(dir).constData(), &st) == 0) {
        if (S_ISDIR(st.st_mode))
            return true;
        why = QStringLiteral("%1: not a folder").arg(dir);
        return false;
    }
    if (errno != ENOENT) {
        why = QStringLiteral("%1: %2").arg(dir, systemError(errno));
        return false;
    }
    const QString parent = QFileInfo(dir).path();
    if (parent != dir && !makePath(parent, why))
        return false;
    if (::mkdir(enc(dir).constData(), 0777) != 0 && errno != EEXIST) {
        why = QStringLiteral("%1: cannot create the folder: %2").arg(dir, systemError(errno));
        return false;
    }
    return true;
}

// A fresh folder "PREFIX" + "XXXXXX" with mode 0777 & ~umask; empty (errno set) on failure.
QString makeUniqueFolder(const QString &prefix)
{
    QByteArray templ = enc(prefix + QStringLiteral("XXXXXX"));
    if (!::mkdtemp(templ.data()))
        return QString();
    // mkdtemp makes it 0700 whatever the umask; the published folder must look like any other.
    ::chmod(templ.constData(), 0777 & ~static_cast<mode_t>(AtomicFolder::currentUmask()));
    return QFile::decodeName(templ);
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

struct Owner {
    long long pid = 0;
    QString host;
    qint64 startedMs = 0;
};

QByteArray ownerText()
{
    return QStringLiteral("%1\npid %2\nhost %3\nstarted_ms %4\n")
        .arg(QLatin1String(kOwnerHeader))
        .arg(static_cast<long long>(::getpid()))
        .arg(hostName())
        .arg(processStartMs())
        .toUtf8();
}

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

void AtomicFolder::useRenameFallbackForTesting(bool on) { g_renameFallback = on; }

unsigned AtomicFolder::currentUmask()
{
    // umask() can only be read by setting it, which races with threads creating files.
    QFile status(QStringLiteral("/proc/self/status"));
    if (status.open(QIODevice::ReadOnly)) {
        const QList<QByteArray> lines = status.readAll().split('\n');
        for (const QByteArray &line : lines)
            if (line.startsWith("Umask:")) {
                bool ok = false;
                const unsigned mask = line.mid(6).trimmed().toUInt(&ok, 8);
                if (ok)
                    return mask & 0777;
            }
    }
    const mode_t mask = ::umask(022);
    ::umask(mask);
    return mask & 0777;
}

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

AtomicFolder::AtomicFolder(const std::string &targetDir, std::vector<const OutputKind *> replaceable)
    : m_kinds(std::move(replaceable))
{
    processStartMs();
    m_target = QDir::cleanPath(QFileInfo(QString::fromStdString(targetDir)).absoluteFilePath());
    const QFileInfo info(m_target);
    m_parent = info.absolutePath();
    m_name = info.fileName();
}

AtomicFolder::~AtomicFolder() { discard(); }

bool AtomicFolder::fail(const QString &message, bool inTheWay)
{
    m_error = message.toStdString();
    m_inTheWay = inTheWay;
    discard();
    return false;
}

QString AtomicFolder::filePath(const QString &name) const
{
    return m_temp.isEmpty() ? QString() : m_temp + QLatin1Char('/') + name;
}

void AtomicFolder::discard()
{
    if (m_temp.isEmpty())
        return;
    QDir(m_temp).removeRecursively(); // ours: made by makeTemporary(), filled by our writer
    m_temp.clear();
}

bool AtomicFolder::checkTarget()
{
    m_inTheWay = false;
    if (m_name.isEmpty() || m_name == QLatin1String(".") || m_name == QLatin1String(".."))
        return fail(QStringLiteral("%1: not a usable output folder name").arg(m_target), true);
    const Inspection in = inspect(m_target, m_kinds);
    switch (in.verdict) {
    case Verdict::Absent:
    case Verdict::Replaceable:
        return true;
    case Verdict::InTheWay:
        return fail(QStringLiteral("%1: not replacing it: %2").arg(m_target, in.why), true);
    case Verdict::Unreadable:
        break;
    }
    return fail(QStringLiteral("%1: %2").arg(m_target, in.why));
}

bool AtomicFolder::makeTemporary()
{
    m_temp = makeUniqueFolder(m_parent + QStringLiteral("/.") + m_name + QStringLiteral(".tmp-"));
    if (m_temp.isEmpty())
        return fail(QStringLiteral("%1: cannot create a temporary folder here: %2").arg(m_parent, systemError(errno)));
    QString error;
    if (!writeWholeFile(filePath(QLatin1String(kOwnerFile)), ownerText(), error))
        return fail(error);
    return true;
}

bool AtomicFolder::preflight()
{
    if (isCreated())
        return true;
    if (!checkTarget())
        return false;
    struct stat st = {};
    if (::stat(enc(m_parent).constData(), &st) == 0) {
        if (!S_ISDIR(st.st_mode))
            return fail(QStringLiteral("%1: cannot create the folder: %2 is not a folder").arg(m_target, m_parent));
        removeStaleTemporaries(m_parent);
        if (!makeTemporary())
            return false;
        discard();
        return true;
    }
    // The parent is created later: its nearest existing ancestor must let us.
    QString ancestor = m_parent;
    while (::stat(enc(ancestor).constData(), &st) != 0) {
        const QString up = QFileInfo(ancestor).path();
        if (up == ancestor)
            return fail(QStringLiteral("%1: cannot create the folder: %2").arg(m_parent, systemError(errno)));
        ancestor = up;
    }
    if (!S_ISDIR(st.st_mode))
        return fail(QStringLiteral("%1: cannot create the folder: %2 is not a folder").arg(m_parent, ancestor));
    if (::access(enc(ancestor).constData(), W_OK | X_OK) != 0)
        return fail(QStringLiteral("%1: cannot create the folder in %2: %3").arg(m_parent, ancestor, systemError(errno)));
    return true;
}

bool AtomicFolder::create()
{
    if (isCreated())
        return fail(QStringLiteral("%1: already open").arg(m_target));
    m_published = false;
    m_warning.clear();
    if (!checkTarget())
        return false;
    QString why;
    if (!makePath(m_parent, why))
        return fail(why);
    removeStaleTemporaries(m_parent);
    return makeTemporary();
}

bool AtomicFolder::commit()
{
    if (!isCreated())
        return fail(QStringLiteral("%1: writer is not open").arg(m_target));
    if (!checkTarget()) // it may have changed during the computation
        return false;
    // The owner file marks an unpublished folder; the published one holds only the output.
    if (::unlink(enc(filePath(QLatin1String(kOwnerFile))).constData()) != 0 && errno != ENOENT)
        return fail(QStringLiteral("%1: cannot remove %2: %3").arg(m_temp, QLatin1String(kOwnerFile), systemError(errno)));
    return exchangeInto();
}

bool AtomicFolder::exchangeInto()
{
#if defined(__linux__) && defined(RENAME_EXCHANGE) && defined(RENAME_NOREPLACE)
    const QByteArray temp = enc(m_temp);
    const QByteArray target = enc(m_target);
    struct stat st = {};
    bool exists = ::lstat(target.constData(), &st) == 0;
    for (int attempt = 0; attempt < 3 && !g_renameFallback; ++attempt) { // the target may come or go meanwhile
        const unsigned flags = exists ? RENAME_EXCHANGE : RENAME_NOREPLACE;
        if (::renameat2(AT_FDCWD, temp.constData(), AT_FDCWD, target.constData(), flags) == 0) {
            const QString old = m_temp; // after an exchange: the earlier contents
            m_temp.clear();
            m_published = true;
            if (exists)
                deleteOldContents(old);
            return true;
        }
        const int error = errno;
        if (error == EINVAL || error == ENOSYS || error == EOPNOTSUPP)
            break; // not supported here (kernel or file system): the two-rename scheme
        if (!exists && error == EEXIST) {
            if (!checkTarget())
                return false;
            exists = true;
            continue;
        }
        if (exists && error == ENOENT && ::lstat(temp.constData(), &st) == 0) {
            exists = false;
            continue;
        }
        return fail(QStringLiteral("%1: cannot rename %2 into place: %3").arg(m_target, m_temp, systemError(error)));
    }
#endif
    return renameAside();
}

bool AtomicFolder::renameAside()
{
    const QByteArray temp = enc(m_temp);
    const QByteArray target = enc(m_target);
    struct stat st = {};
    if (::lstat(target.constData(), &st) != 0) {
        if (::rename(temp.constData(), target.constData()) != 0)
            return fail(QStringLiteral("%1: cannot rename %2 into place: %3").arg(m_target, m_temp, systemError(errno)));
        m_temp.clear();
        m_published = true;
        return true;
    }
    const QString aside = makeUniqueFolder(m_parent + QStringLiteral("/.") + m_name + QStringLiteral(".old-"));
    if (aside.isEmpty())
        return fail(QStringLiteral("%1: cannot create a folder to move the old output aside: %2")
                        .arg(m_parent, systemError(errno)));
    const QString old = aside + QStringLiteral("/old");
    if (::rename(target.constData(), enc(old).constData()) != 0) {
        const int error = errno;
        ::rmdir(enc(aside).constData());
        return fail(QStringLiteral("%1: cannot move the existing folder aside: %2").arg(m_target, systemError(error)));
    }
    if (::rename(temp.constData(), target.constData()) != 0) {
        const int error = errno;
        if (::rename(enc(old).constData(), target.constData()) == 0) {
            ::rmdir(enc(aside).constData());
            return fail(QStringLiteral("%1: cannot rename %2 into place: %3").arg(m_target, m_temp, systemError(error)));
        }
        return fail(QStringLiteral("%1: cannot rename %2 into place (%3), nor put the old folder back: it is %4")
                        .arg(m_target, m_temp, systemError(error), old));
    }
    m_temp.clear();
    m_published = true;
    deleteOldContents(old);
    if (m_warning.empty() && ::rmdir(enc(aside).constData()) != 0)
        m_warning = QStringLiteral("%1: published, but %2 could not be removed: %3")
                        .arg(m_target, aside, systemError(errno))
                        .toStdString();
    return true;
}

void AtomicFolder::deleteOldContents(const QString &path)
{
    // Checked again: something may have been added between the check and the exchange.
    const Inspection in = inspect(path, m_kinds);
    int error = 0;
    if (in.verdict == Verdict::Replaceable && removeFilesAndFolder(path, in.files, error))
        return;
    const QString why = in.verdict == Verdict::Replaceable ? systemError(error) : in.why;
    m_warning = QStringLiteral("%1: published; its earlier contents were kept in %2: %3")
                    .arg(m_target, path, why)
                    .toStdString();
}

} // namespace msts
