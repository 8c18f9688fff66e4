// `msts run`'s summary names the values written as empty cells because they were not finite: the
// total and the count per column, as run.json's counters record them (nonfinite_cells,
// nonfinite_by_column); a run without any prints no warning.
#include "CliProcess.h"
#include "OutputFiles.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

using namespace msts::test;

class TestCliNonFinite : public QObject {
    Q_OBJECT

private slots:
    void summaryCountsTheEmptiedCellsByColumn();
    void aFiniteRunPrintsNoWarning();
};

void TestCliNonFinite::summaryCountsTheEmptiedCellsByColumn()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("run"));
    // Two receivers at one spot: the MIA policy's ln det is -inf at most steps.
    const CliResult r = runMsts({QStringLiteral("run"), paperScenarioPath(), QStringLiteral("--out"), dir,
                                 QStringLiteral("--duration-s"), QStringLiteral("60"), QStringLiteral("--set"),
                                 QStringLiteral("receivers[1].position_m=[10000,20000]")});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));

    const QJsonObject counters = QJsonDocument::fromJson(readAll(dir + "/run.json")).object()["counters"].toObject();
    const qint64 total = counters["nonfinite_cells"].toInteger();
    const QJsonObject byColumn = counters["nonfinite_by_column"].toObject();
    QVERIFY(byColumn["decisions.cost"].toInteger() > 0);

    const QRegularExpression warning(QStringLiteral("^warning: (\\d+) non-finite values written as empty cells \\((.*)\\)$"),
                                     QRegularExpression::MultilineOption);
    const QRegularExpressionMatch m = warning.match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(describe(r)));
    QCOMPARE(m.captured(1).toLongLong(), total);
    // "decisions.cost 57, tracks.nees 3": each column with its count, the ones run.json has.
    QJsonObject printed;
    for (const QString &item : m.captured(2).split(QStringLiteral(", "))) {
        const QStringList parts = item.split(' ');
        QCOMPARE(parts.size(), 2);
        printed[parts[0]] = parts[1].toLongLong();
    }
    QCOMPARE(printed, byColumn);
}

void TestCliNonFinite::aFiniteRunPrintsNoWarning()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("run"));
    const CliResult r = runMsts({QStringLiteral("run"), paperScenarioPath(), QStringLiteral("--out"), dir,
                                 QStringLiteral("--duration-s"), QStringLiteral("20")});
    QVERIFY2(r.finished && r.exitCode == 0, qPrintable(describe(r)));
    QCOMPARE(QJsonDocument::fromJson(readAll(dir + "/run.json")).object()["counters"].toObject()["nonfinite_cells"].toInteger(),
             qint64(0));
    QVERIFY2(!r.out.contains(QStringLiteral("non-finite")), qPrintable(r.out));
}

QTEST_GUILESS_MAIN(TestCliNonFinite)
#include "tst_cli_nonfinite.moc"
