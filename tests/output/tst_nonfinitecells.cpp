// Values that are not finite in a run folder (FORMATS.md "Run output", run.json counters): a
// decision cost that is not finite is an empty cost cell beside its cost_kind, and every cell
// written empty because its value was not finite is counted, in all (nonfinite_cells) and by
// column (nonfinite_by_column), through runToFolder as `msts run` and the app's export use it.
#include "OutputFiles.h"
#include "output/MonteCarloWriter.h"
#include "output/RunToFolder.h"
#include "sim/Simulation.h"
#include "TestSupport.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <map>

using namespace msts;
using msts::test::readAll;

namespace {

using Table = std::vector<QList<QByteArray>>; // rows of cells, the header first

// The run's files hold no quoted field (the scenario's names have no comma or quote), so a split
// at the commas reads them.
Table readCsv(const QString &path)
{
    Table table;
    const QByteArray text = readAll(path);
    for (const QByteArray &line : text.split('\n'))
        if (!line.isEmpty())
            table.push_back(line.split(','));
    return table;
}

int columnOf(const Table &table, const QByteArray &name)
{
    return table.empty() ? -1 : static_cast<int>(table.front().indexOf(name));
}

// The paper scenario, shortened, broken as the issue found it.
Scenario brokenScenario(const QString &breakage)
{
    Scenario s = test::paperScenario();
    s.time.durationS = 60.0;
    if (breakage == QLatin1String("two receivers at one spot"))
        s.receivers[1].positionM = s.receivers[0].positionM; // Phi singular: ln det = -inf
    else if (breakage == QLatin1String("huge initial covariance")) {
        s.filter.initialCovariance = Vec4::Constant(1e308); // P overflows: ECM's trace is +inf
        s.policy.name = "ecm";
    }
    return s;
}

} // namespace

class TestNonFiniteCells : public QObject {
    Q_OBJECT

private slots:
    void everyEmptiedCellIsCountedByColumn_data();
    void everyEmptiedCellIsCountedByColumn();
    void aFiniteRunCountsNothing();
    void aMonteCarloStudyCountsItsEmptiedStatistics();
};

void TestNonFiniteCells::everyEmptiedCellIsCountedByColumn_data()
{
    QTest::addColumn<QString>("breakage");
    QTest::addColumn<QByteArrayList>("kinds"); // the cost_kind every row has
    QTest::addColumn<bool>("everyCostEmpty");
    QTest::newRow("two receivers at one spot")
        << QStringLiteral("two receivers at one spot") << QByteArrayList{"logdet", "logdet_prior"} << false;
    QTest::newRow("huge initial covariance") << QStringLiteral("huge initial covariance") << QByteArrayList{"trace"}
                                             << true;
}

void TestNonFiniteCells::everyEmptiedCellIsCountedByColumn()
{
    QFETCH(QString, breakage);
    QFETCH(QByteArrayList, kinds);
    QFETCH(bool, everyCostEmpty);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("run"));
    Simulation sim(brokenScenario(breakage));
    const RunOutcome outcome = runToFolder(sim, dir.toStdString());
    QVERIFY2(outcome.ok, outcome.error.c_str());

    // decisions.csv: the kind on every row, the cost empty where it was not finite.
    const Table decisions = readCsv(dir + "/decisions.csv");
    QCOMPARE(static_cast<int>(decisions.size()), 1 + sim.stepCount());
    const int kindColumn = columnOf(decisions, "cost_kind");
    const int costColumn = columnOf(decisions, "cost");
    QVERIFY(kindColumn >= 0 && costColumn >= 0);
    qint64 emptyCosts = 0;
    for (std::size_t r = 1; r < decisions.size(); ++r) {
        const QByteArray &kind = decisions[r][kindColumn];
        QVERIFY2(kinds.contains(kind), qPrintable(QStringLiteral("row %1: '%2'").arg(r).arg(kind)));
        emptyCosts += decisions[r][costColumn].isEmpty() ? 1 : 0;
    }
    QVERIFY(emptyCosts > 0);
    if (everyCostEmpty)
        QCOMPARE(emptyCosts, static_cast<qint64>(sim.stepCount()));

    // run.json: the per-column counts, their sum the total, the decisions' one the empty costs.
    QJsonParseError error;
    const QJsonObject run = QJsonDocument::fromJson(readAll(dir + "/run.json"), &error).object();
    QCOMPARE(error.error, QJsonParseError::NoError);
    const QJsonObject counters = run["counters"].toObject();
    QVERIFY(counters["nonfinite_by_column"].isObject());
    const QJsonObject byColumn = counters["nonfinite_by_column"].toObject();
    QCOMPARE(byColumn["decisions.cost"].toInteger(), emptyCosts);
    qint64 sum = 0;
    std::map<QString, Table> files;
    for (auto it = byColumn.begin(); it != byColumn.end(); ++it) {
        const qint64 cells = it.value().toInteger();
        QVERIFY2(cells > 0, qPrintable(it.key())); // only the columns with a count
        sum += cells;
        // Each key names a column of a file, which holds at least that many empty cells.
        const QStringList parts = it.key().split('.');
        QCOMPARE(parts.size(), 2);
        if (!files.count(parts[0]))
            files[parts[0]] = readCsv(dir + '/' + parts[0] + ".csv");
        const Table &table = files[parts[0]];
        const int column = columnOf(table, parts[1].toUtf8());
        QVERIFY2(column >= 0, qPrintable(it.key()));
        qint64 empty = 0;
        for (std::size_t r = 1; r < table.size(); ++r)
            empty += table[r].value(column).isEmpty() ? 1 : 0;
        QVERIFY2(empty >= cells, qPrintable(it.key()));
    }
    QCOMPARE(counters["nonfinite_cells"].toInteger(), sum);

    // What runToFolder reports (the command line's summary) is what run.json says.
    QCOMPARE(static_cast<qint64>(outcome.nonFiniteCells), sum);
    QCOMPARE(static_cast<qsizetype>(outcome.nonFiniteByColumn.size()), byColumn.size());
    for (const NonFiniteColumn &c : outcome.nonFiniteByColumn)
        QCOMPARE(byColumn[QString::fromStdString(c.column)].toInteger(), static_cast<qint64>(c.cells));

    // And no file holds a number that is not finite.
    for (const char *file : {"tracks.csv", "platforms.csv", "measurements.csv", "decisions.csv"}) {
        const QByteArray text = readAll(dir + '/' + file).toLower();
        QVERIFY2(!text.contains("nan") && !text.contains("inf"), file);
    }
}

void TestNonFiniteCells::aFiniteRunCountsNothing()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("run"));
    Scenario s = test::paperScenario();
    s.time.durationS = 20.0;
    Simulation sim(s);
    const RunOutcome outcome = runToFolder(sim, dir.toStdString());
    QVERIFY2(outcome.ok, outcome.error.c_str());
    const QJsonObject counters = QJsonDocument::fromJson(readAll(dir + "/run.json")).object()["counters"].toObject();
    QCOMPARE(counters["nonfinite_cells"].toInteger(), qint64(0));
    QVERIFY(counters["nonfinite_by_column"].isObject());
    QVERIFY(counters["nonfinite_by_column"].toObject().isEmpty());
    QCOMPARE(outcome.nonFiniteCells, std::int64_t(0));
    QVERIFY(outcome.nonFiniteByColumn.empty());
    const Table decisions = readCsv(dir + "/decisions.csv");
    QCOMPARE(static_cast<int>(decisions.size()), 1 + sim.stepCount());
    for (std::size_t r = 1; r < decisions.size(); ++r)
        QVERIFY(!decisions[r][columnOf(decisions, "cost")].isEmpty());
}

// A study of the run whose covariance overflows: its NEES statistics are not finite, written as
// empty cells of summary.csv and per_step.csv, and run.json counts them by column as a run's does.
void TestNonFiniteCells::aMonteCarloStudyCountsItsEmptiedStatistics()
{
    const Scenario scenario = brokenScenario(QStringLiteral("huge initial covariance"));
    MonteCarloOptions options;
    options.policies = {"ecm"};
    options.runs = 3;
    options.threads = 1;
    const MonteCarloOutcome outcome = runMonteCarlo(scenario, options);
    QVERIFY2(outcome.ok, outcome.error.c_str());
    const MonteCarloSummary summary = summarizeMonteCarlo(outcome.data);
    MonteCarloProvenance provenance;
    provenance.scenario = scenario;
    provenance.policies = options.policies;
    provenance.runs = options.runs;
    provenance.threads = 1;
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("study"));
    std::string error;
    std::vector<NonFiniteColumn> reported;
    QVERIFY2(writeMonteCarloStudy(dir.toStdString(), outcome.data, summary, provenance, error, nullptr, nullptr,
                                  nullptr, &reported),
             error.c_str());

    const QJsonObject byColumn =
        QJsonDocument::fromJson(readAll(dir + "/run.json")).object()["nonfinite_by_column"].toObject();
    QVERIFY(byColumn.contains("summary.mean_nees"));
    QVERIFY(byColumn.contains("per_step.mean_nees"));
    QCOMPARE(static_cast<qsizetype>(reported.size()), byColumn.size());
    for (const NonFiniteColumn &c : reported)
        QCOMPARE(byColumn[QString::fromStdString(c.column)].toInteger(), static_cast<qint64>(c.cells));
    // Every empty cell of a statistic is counted, and nothing else (three runs: every interval
    // exists, so no cell is empty by design).
    for (const QString &file : {QStringLiteral("summary"), QStringLiteral("per_step")}) {
        const Table table = readCsv(dir + '/' + file + ".csv");
        QVERIFY(table.size() > 1);
        for (int column = 0; column < table.front().size(); ++column) {
            qint64 empty = 0;
            for (std::size_t r = 1; r < table.size(); ++r)
                empty += table[r].value(column).isEmpty() ? 1 : 0;
            const QString key = file + '.' + QString::fromUtf8(table.front()[column]);
            QCOMPARE(byColumn.value(key).toInteger(0), empty);
        }
        const QByteArray text = readAll(dir + '/' + file + ".csv").toLower();
        QVERIFY(!text.contains("nan") && !text.contains("inf"));
    }
}

QTEST_GUILESS_MAIN(TestNonFiniteCells)
#include "tst_nonfinitecells.moc"
