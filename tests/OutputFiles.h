#pragma once
// Reading output files back in tests that compare them byte for byte.
#include <QByteArray>
#include <QFile>
#include <QString>

namespace msts::test {

// The whole file; empty when it cannot be read.
inline QByteArray readAll(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return f.readAll();
}

// The CSV without its last column (summary.csv's mean_compute_us, which measures the machine).
inline QByteArray withoutLastColumn(const QByteArray &csv)
{
    QByteArray out;
    for (const QByteArray &line : csv.split('\n'))
        if (!line.isEmpty())
            out += line.left(line.lastIndexOf(',')) + '\n';
    return out;
}

} // namespace msts::test
