#include "output/AtomicFolder.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

namespace msts {
namespace {

bool isEmptyDir(const QString &path)
{
    return QDir(path).isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System);
}

} // namespace

AtomicFolder::AtomicFolder(const std::string &targetDir, const QString &markerFile) : m_marker(markerFile)
{
    m_target = QDir::cleanPath(QFileInfo(QString::fromStdString(targetDir)).absoluteFilePath());
    const QFileInfo info(m_target);
    m_parent = info.absolutePath();
    m_name = info.fileName();
}

AtomicFolder::~AtomicFolder() = default; // QTemporaryDir's auto-remove takes an uncommitted folder

bool AtomicFolder::fail(const QString &message)
{
    m_error = message.toStdString();
    m_temp.reset();
    return false;
}

bool AtomicFolder::checkTarget()
{
    if (m_name.isEmpty() || m_name == QLatin1String(".") || m_name == QLatin1String(".."))
        return fail(QStringLiteral("%1: not a usable output folder name").arg(m_target));
    const QFileInfo info(m_target);
    if (!info.exists() && !info.isSymLink())
        return true;
    if (!info.isDir())
        return fail(QStringLiteral("%1: exists and is not a folder").arg(m_target));
    if (!isEmptyDir(m_target) && !QFileInfo::exists(m_target + QLatin1Char('/') + m_marker))
        return fail(QStringLiteral("%1: exists and is neither empty nor a run folder (no %2); not replacing it")
                        .arg(m_target, m_marker));
    return true;
}

bool AtomicFolder::create()
{
    if (m_temp)
        return fail(QStringLiteral("%1: already open").arg(m_target));
    if (!checkTarget())
        return false;
    if (!QDir().mkpath(m_parent))
        return fail(QStringLiteral("%1: cannot create the folder").arg(m_parent));
    m_temp = std::make_unique<QTemporaryDir>(m_parent + QStringLiteral("/.") + m_name + QStringLiteral(".tmp-XXXXXX"));
    if (!m_temp->isValid()) {
        const QString why = m_temp->errorString();
        return fail(QStringLiteral("%1: cannot create a temporary folder: %2").arg(m_parent, why));
    }
    return true;
}

bool AtomicFolder::isCreated() const { return m_temp != nullptr; }

QString AtomicFolder::filePath(const QString &name) const { return m_temp ? m_temp->filePath(name) : QString(); }

void AtomicFolder::discard() { m_temp.reset(); }

bool AtomicFolder::commit()
{
    if (!m_temp)
        return fail(QStringLiteral("%1: writer is not open").arg(m_target));
    const QString tempPath = m_temp->path();
    std::unique_ptr<QTemporaryDir> aside;
    QString asidePath;
    if (!checkTarget())
        return false;
    if (QFileInfo::exists(m_target)) {
        aside = std::make_unique<QTemporaryDir>(m_parent + QStringLiteral("/.") + m_name + QStringLiteral(".old-XXXXXX"));
        if (!aside->isValid())
            return fail(QStringLiteral("%1: cannot create a folder to move the old run aside: %2")
                            .arg(m_parent, aside->errorString()));
        asidePath = aside->path() + QStringLiteral("/old");
        if (!QDir().rename(m_target, asidePath))
            return fail(QStringLiteral("%1: cannot move the existing folder aside").arg(m_target));
    }
    if (!QDir().rename(tempPath, m_target)) {
        if (!asidePath.isEmpty())
            QDir().rename(asidePath, m_target); // put the old run back
        return fail(QStringLiteral("%1: cannot rename %2 into place").arg(m_target, tempPath));
    }
    m_temp->setAutoRemove(false); // its path is now the target's
    m_temp.reset();
    return true; // `aside` removes the old run as it goes out of scope
}

} // namespace msts
