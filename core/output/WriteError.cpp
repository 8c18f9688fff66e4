#include "output/WriteError.h"

#include <QFile>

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
