#pragma once
// The folder each kind of file dialog opened last ("scenarios", "exports"), kept in QSettings so
// that the next dialog of that kind starts there.
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QString>

namespace msts::ui::window {

inline QString lastFolder(const QString &key)
{
    return QSettings().value(QStringLiteral("folders/") + key, QDir::homePath()).toString();
}

// Remembers the folder that holds `path`.
inline void rememberFolder(const QString &key, const QString &path)
{
    QSettings().setValue(QStringLiteral("folders/") + key, QFileInfo(path).absolutePath());
}

} // namespace msts::ui::window
