// The temporary folder and its publication (renameat2, or two renames where that is unsupported).
// What an existing folder holds is FolderInspection's; the owner file and the stale temporary
// folders of dead processes are StaleTemporaries'.
#include "output/AtomicFolder.h"

#include "model/WriteError.h"
#include "output/FolderInspection.h"
#include "output/StaleTemporaries.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cerrno>
#include <cstdio> // renameat2, RENAME_EXCHANGE, RENAME_NOREPLACE (glibc, _GNU_SOURCE)
#include <cstdlib>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

namespace msts {

const char *const AtomicFolder::kMarkerFile = "run.json";
const char *const AtomicFolder::kOwnerFile = ".msts-owner";

namespace {

using namespace output_detail;

bool g_renameFallback = false; // useRenameFallbackForTesting()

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
