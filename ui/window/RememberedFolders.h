#pragma once
// The folder each kind of file dialog opened last ("scenarios", "exports"), kept in QSettings so
// that the next dialog of that kind starts there.
#include <QDir>
#include <QFileInfo>
#include <QSettings>
#include <QString>

namespace msts::ui::window {

// The folder remembered for `key`; else `fallback`, else the home folder.
inline QString lastFolder(const QString &key, const QString &fallback = {})
{
    return QSettings()
        .value(QStringLiteral("folders/") + key, fallback.isEmpty() ? QDir::homePath() : fallback)
        .toString();
}

// Remembers the folder that holds `path`.
inline void rememberFolder(const QString &key, const QString &path)
{
    QSettings().setValue(QStringLiteral("folders/") + key, QFileInfo(path).absolutePath());
}

// Where Save As starts: the open file itself (its folder and name), else `folder` with a file
// named after the scenario ("paper-2010.msts.json"; characters a file name cannot hold become
// "-"), as desktop applications do.
inline QString saveAsStartPath(const QString &openFile, const QString &folder, const QString &scenarioName)
{
    if (!openFile.isEmpty())
        return openFile;
    QString name = scenarioName.trimmed();
    for (QChar &c : name)
        if (c == QLatin1Char('/') || c == QLatin1Char('\\') || c == QChar(0))
            c = QLatin1Char('-');
    if (name.isEmpty() || name == QLatin1String(".") || name == QLatin1String(".."))
        name = QStringLiteral("untitled");
    return QDir(folder).filePath(name + QStringLiteral(".msts.json"));
}

} // namespace msts::ui::window
