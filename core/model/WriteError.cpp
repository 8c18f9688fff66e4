#include "model/WriteError.h"

#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

#include <cerrno>
#include <cstring>

namespace msts {

QString writeErrorText(const QFileDevice &file, int savedErrno)
{
    if (file.error() != QFileDevice::NoError) {
        const QString qt = file.errorString();
        if (!qt.isEmpty() && qt != QLatin1String("Unknown error"))
            return qt;
    }
    if (savedErrno != 0)
        return QString::fromLocal8Bit(std::strerror(savedErrno));
    return QStringLiteral("write incomplete");
}

bool saveFileAtomically(const QString &path, const QByteArray &data, QString &reason)
{
    if (const QFileInfo info(path); info.exists() && !info.isFile()) {
        reason = info.isDir() ? QStringLiteral("a folder is in the way") : QStringLiteral("not a regular file");
        return false;
    }
    // errno is read right after each call: a short write (a full disk) leaves QSaveFile without an
    // error of its own.
    QSaveFile file(path);
    errno = 0;
    if (!file.open(QIODevice::WriteOnly)) {
        reason = writeErrorText(file, errno);
        return false;
    }
    errno = 0;
    if (file.write(data) != data.size()) {
        reason = writeErrorText(file, errno);
        file.cancelWriting();
        return false;
    }
    errno = 0;
    if (!file.commit()) {
        reason = writeErrorText(file, errno);
        return false;
    }
    return true;
}

bool writeWholeFile(const QString &path, const QByteArray &data, QString &error)
{
    QFile file(path);
    const auto fail = [&](const char *what) {
        const int saved = errno;
        error = QStringLiteral("%1: %2: %3").arg(path, QLatin1String(what), writeErrorText(file, saved));
        file.close();
        return false;
    };
    errno = 0;
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return fail("cannot create");
    errno = 0;
    if (file.write(data) != data.size())
        return fail("cannot write");
    errno = 0;
    if (!file.flush())
        return fail("cannot write");
    file.close();
    if (file.error() != QFileDevice::NoError)
        return fail("cannot write");
    return true;
}

} // namespace msts
