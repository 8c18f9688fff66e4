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

// The CSV without its column `name` (summary.csv's mean_compute_us, which measures the machine).
// The cells must not hold quoted commas (the tests' policy and target names have none).
inline QByteArray withoutColumn(const QByteArray &csv, const QByteArray &name)
{
    QByteArray out;
    qsizetype column = -1;
    for (const QByteArray &line : csv.split('\n')) {
        if (line.isEmpty())
            continue;
        QList<QByteArray> cells = line.split(',');
        if (column < 0)
            column = cells.indexOf(name);
        if (column >= 0 && column < cells.size())
            cells.removeAt(column);
        out += cells.join(',') + '\n';
    }
    return out;
}

} // namespace msts::test
