// The run charts: the series hold exactly the values the core produced
// (chart points = RunHistory values = a direct Simulation's records), incremental refresh, heading
// wraps broken at +-180 deg, gaps, the log scale, tooltips, PNG/SVG export.
#include "RunHistory.h"
#include "sim/Simulation.h"
#include "UiTestSupport.h"
#include "charts/ErrorChart.h"
#include "charts/HeadingChart.h"
#include "charts/Palette.h"
#include "charts/SnrChart.h"

#include <QChart>
#include <QFile>
#include <QFileInfo>
#include <QGraphicsObject>
#include <QGraphicsScene>
#include <QImage>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QLogValueAxis>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QValueAxis>
#include <QXmlStreamReader>

#include <cmath>
#include <vector>

using msts::Scenario;
using msts::Simulation;
using msts::StepRecord;
using namespace msts::ui;

namespace {

using msts::test::shortPaperScenario;

struct DirectRun {
    std::vector<StepRecord> records; // steps 0..K
    RunHistory history;
};

DirectRun runDirect(const Scenario &s, const std::string &policy = {})
{
    DirectRun run;
    Simulation sim(s, 0, policy);
    run.history.reset(s);
    run.records.push_back(sim.initialRecord());
    run.history.append(sim.initialRecord());
    while (!sim.finished()) {
        run.records.push_back(sim.step());
        run.history.append(run.records.back());
    }
    return run;
}

// A one-transmitter, one-UAV, one-target record with the given UAV heading and errors.
StepRecord fabricated(int step, double headingDeg, double positionErrorM = 10.0, double snrDb = 20.0)
{
    StepRecord r;
    r.step = step;
    r.timeS = step;
    r.tracks.resize(1);
    r.tracks[0].positionErrorM = positionErrorM;
    r.tracks[0].velocityErrorMps = 1.0;
    r.tracks[0].pcrlbPositionM = 5.0;
    r.platforms.resize(2);
    r.platforms[1].headingDeg = headingDeg;
    r.measurements.resize(1);
    r.measurements[0].ok = std::isfinite(snrDb);
    r.measurements[0].snrDb = snrDb;
    return r;
}

Scenario oneUavScenario(double durationS)
{
    Scenario s = shortPaperScenario(durationS);
    s.receivers.resize(1);
    return s;
}

QList<QPointF> historyPoints(const RunHistory &h, const std::vector<double> &values)
{
    QList<QPointF> points;
    for (int k = 0; k < h.pointCount(); ++k)
        if (std::isfinite(values[k]))
            points.append(QPointF(h.timesS()[k], values[k]));
    return points;
}

// Pieces of a line that do not start where the previous one ended.
int gapCount(const ChartView &chart, int line)
{
    int gaps = 0;
    const QList<QLineSeries *> pieces = chart.lineSeries(line);
    for (int p = 1; p < pieces.size(); ++p)
        gaps += pieces[p]->points().isEmpty() || pieces[p - 1]->points().isEmpty()
            || pieces[p]->points().front() != pieces[p - 1]->points().back();
    return gaps;
}

bool samePoints(const QList<QPointF> &a, const QList<QPointF> &b)
{
    if (a.size() != b.size())
        return false;
    for (int i = 0; i < a.size(); ++i)
        if (a[i].x() != b[i].x() || a[i].y() != b[i].y()) // exact: nothing may be recomputed
            return false;
    return true;
}

} // namespace

class TestUiCharts : public QObject {
    Q_OBJECT

private slots:
    void headingChartHoldsTheCoreValues()
    {
        const Scenario s = shortPaperScenario(200);
        const DirectRun run = runDirect(s);
        HeadingChart chart;
        chart.setScenario(s);
        chart.setHistory(&run.history);
        QCOMPARE(chart.lineCount(), 2);
        QCOMPARE(chart.lineName(0), QStringLiteral("UAV 1"));
        QCOMPARE(chart.lineSeries(0).front()->pen().color(), receiverColor(0));
        const int M = static_cast<int>(s.transmitters.size());
        for (int i = 0; i < 2; ++i) {
            const QList<QPointF> points = chart.linePoints(i);
            // Every step, in order, with the core's heading; other points only at a wrap's edges.
            int next = 0;
            for (const QPointF &p : points) {
                if (next < static_cast<int>(run.records.size()) && p.x() == run.records[next].timeS
                    && p.y() == *run.records[next].platforms[M + i].headingDeg) {
                    ++next;
                    continue;
                }
                QVERIFY2(std::abs(p.y()) == 180.0, qPrintable(QStringLiteral("stray point (%1, %2)").arg(p.x()).arg(p.y())));
            }
            QCOMPARE(next, static_cast<int>(run.records.size()));
            // No stroke across the chart.
            for (QLineSeries *piece : chart.lineSeries(i)) {
                const QList<QPointF> pp = piece->points();
                for (int k = 1; k < pp.size(); ++k)
                    QVERIFY(std::abs(pp[k].y() - pp[k - 1].y()) <= 180.0);
            }
        }
        // UAV 2 of the paper turns from 0 through -180 to +180: its line is broken once (other
        // pieces continue the previous one: long lines are cut for cheap appending).
        QCOMPARE(gapCount(chart, 1), 1);
        QCOMPARE(gapCount(chart, 0), 0);
        auto *axis = qobject_cast<QValueAxis *>(chart.valueAxis());
        QVERIFY(axis);
        QCOMPARE(axis->min(), -180.0);
        QCOMPARE(axis->max(), 180.0);
        QCOMPARE(axis->tickInterval(), 90.0);
        QCOMPARE(chart.timeAxis()->max(), 200.0);
    }

    void headingWrapBreaksTheLine()
    {
        // A UAV turning left 15 deg a step from 170 deg: wraps +180 -> -180 every 24 steps.
        const Scenario s = oneUavScenario(100);
        RunHistory h;
        h.reset(s);
        int wraps = 0;
        double previous = 0.0;
        for (int k = 0; k <= 100; ++k) {
            const double heading = std::remainder(170.0 + 15.0 * k, 360.0);
            if (k > 0 && heading < previous)
                ++wraps;
            previous = heading;
            h.append(fabricated(k, heading));
        }
        HeadingChart chart;
        chart.setScenario(s);
        chart.setHistory(&h);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        QCOMPARE(chart.linePieceCount(0), wraps + 1);
        const QList<QLineSeries *> pieces = chart.lineSeries(0);
        for (int p = 0; p < pieces.size(); ++p) {
            const QList<QPointF> points = pieces[p]->points();
            QVERIFY(points.size() >= 2);
            if (p > 0)
                QCOMPARE(points.front().y(), -180.0); // starts again at the bottom edge...
            if (p + 1 < pieces.size())
                QCOMPARE(points.back().y(), 180.0); // ...where the previous one left the top
            for (int k = 1; k < points.size(); ++k)
                QVERIFY(points[k].y() > points[k - 1].y()); // never a stroke down across the chart
        }
        // The first crossing: 170 at t = 0, 185 = -175 at t = 1: the edge at t = 10/15.
        QCOMPARE(pieces[0]->points().back(), QPointF(10.0 / 15.0, 180.0));
        QCOMPARE(pieces[1]->points().front(), QPointF(10.0 / 15.0, -180.0));
        // Only the first piece is in the legend.
        QCOMPARE(chart.chart()->legend()->markers(pieces[0]).front()->isVisible(), true);
        QCOMPARE(chart.chart()->legend()->markers(pieces[1]).front()->isVisible(), false);
    }

    void errorChartsHoldTheCoreValues()
    {
        const Scenario s = shortPaperScenario(200);
        const DirectRun run = runDirect(s);
        ErrorChart errors;
        errors.setScenario(s);
        errors.setHistory(&run.history);
        ErrorNormChart *position = errors.positionChart();
        ErrorNormChart *velocity = errors.velocityChart();
        QCOMPARE(position->lineCount(), 2); // error, PCRLB
        QCOMPARE(velocity->lineCount(), 2); // error, PCRLB
        QList<QPointF> fromCore, boundFromCore, velocityFromCore, velocityBoundFromCore;
        for (const StepRecord &r : run.records) {
            fromCore.append(QPointF(r.timeS, r.tracks[0].positionErrorM));
            boundFromCore.append(QPointF(r.timeS, r.tracks[0].pcrlbPositionM));
            velocityFromCore.append(QPointF(r.timeS, r.tracks[0].velocityErrorMps));
            velocityBoundFromCore.append(QPointF(r.timeS, r.tracks[0].pcrlbVelocityMps));
        }
        QVERIFY(samePoints(position->linePoints(position->errorLine(0)), fromCore));
        QVERIFY(samePoints(position->linePoints(position->boundLine(0)), boundFromCore));
        QVERIFY(samePoints(velocity->linePoints(velocity->errorLine(0)), velocityFromCore));
        QVERIFY(samePoints(fromCore, historyPoints(run.history, run.history.positionErrorM(0))));
        QCOMPARE(position->lineSeries(position->boundLine(0)).front()->pen().style(), Qt::DashLine);
        QVERIFY(samePoints(velocity->linePoints(velocity->boundLine(0)), velocityBoundFromCore));
        QCOMPARE(velocity->lineSeries(velocity->boundLine(0)).front()->pen().style(), Qt::DashLine);
        QVERIFY(velocityBoundFromCore.back().y() > 0.0);
        // The value axis covers the data from zero.
        auto *axis = qobject_cast<QValueAxis *>(position->valueAxis());
        QVERIFY(axis);
        QCOMPARE(axis->min(), 0.0);
        double maxError = 0.0;
        for (const QPointF &p : fromCore)
            maxError = std::max(maxError, p.y());
        QVERIFY(axis->max() >= maxError);
        QVERIFY(axis->max() < 2.0 * maxError + 10.0);
    }

    void logScaleKeepsTheData()
    {
        const Scenario s = shortPaperScenario(200);
        const DirectRun run = runDirect(s);
        ErrorChart errors;
        errors.setScenario(s);
        errors.setHistory(&run.history);
        ErrorNormChart *position = errors.positionChart();
        const QList<QPointF> linear = position->linePoints(0);
        QVERIFY(!position->logScale());

        errors.setLogScale(true);
        QVERIFY(errors.logScale());
        QVERIFY(errors.velocityChart()->logScale());
        auto *logAxis = qobject_cast<QLogValueAxis *>(position->valueAxis());
        QVERIFY(logAxis);
        const QList<QPointF> logarithmic = position->linePoints(0);
        QCOMPARE(logarithmic.size(), linear.size());
        int clamped = 0;
        for (int k = 0; k < linear.size(); ++k) {
            QCOMPARE(logarithmic[k].x(), linear[k].x());
            QVERIFY(logarithmic[k].y() > 0.0); // a log axis cannot show 0: all drawn
            if (linear[k].y() > 0.0) {
                QCOMPARE(logarithmic[k].y(), linear[k].y());
            } else {
                ++clamped; // the exact initial estimate (error 0), drawn at the axis floor
                QVERIFY(logarithmic[k].y() >= logAxis->min());
                QVERIFY(logarithmic[k].y() <= logAxis->min() * 1.001);
            }
        }
        QCOMPARE(clamped, 1); // step 0
        QVERIFY(logAxis->max() >= run.history.positionErrorM(0).back());
        // Every series is on the new axis.
        for (QLineSeries *series : position->lineSeries(0))
            QVERIFY(series->attachedAxes().contains(logAxis));

        errors.setLogScale(false);
        QVERIFY(qobject_cast<QValueAxis *>(position->valueAxis()));
        QVERIFY(samePoints(position->linePoints(0), linear));
    }

    void snrChartHoldsTheCoreValues()
    {
        const Scenario s = shortPaperScenario(200);
        const DirectRun run = runDirect(s);
        SnrChart chart;
        chart.setScenario(s);
        chart.setHistory(&run.history);
        QCOMPARE(chart.lineCount(), 2);
        QCOMPARE(chart.lineName(0), QStringLiteral("Base \u2192 UAV 1"));
        QCOMPARE(chart.lineName(1), QStringLiteral("Base \u2192 UAV 2"));
        for (int c = 0; c < 2; ++c) {
            QList<QPointF> fromCore;
            for (const StepRecord &r : run.records)
                if (r.step > 0 && r.measurements[c].ok) // step 0 has no measurement
                    fromCore.append(QPointF(r.timeS, r.measurements[c].snrDb));
            QVERIFY(samePoints(chart.linePoints(c), fromCore));
        }
        // Several targets: the target is named too.
        Scenario two = s;
        two.targets.push_back(two.targets.front());
        two.targets.back().name = "Second";
        const DirectRun twoRun = runDirect(two);
        chart.setScenario(two);
        chart.setHistory(&twoRun.history);
        QCOMPARE(chart.lineCount(), 4);
        QCOMPARE(chart.lineName(3), QStringLiteral("Base \u2192 Second \u2192 UAV 2"));
    }

    void excludedChannelLeavesAGap()
    {
        const Scenario s = oneUavScenario(60);
        RunHistory h;
        h.reset(s);
        for (int k = 0; k <= 60; ++k)
            h.append(fabricated(k, 0.0, 10.0, k >= 20 && k < 30 ? std::nan("") : 20.0 + 0.1 * k));
        SnrChart chart;
        chart.setScenario(s);
        chart.setHistory(&h);
        QCOMPARE(chart.linePieceCount(0), 2);
        const QList<QLineSeries *> pieces = chart.lineSeries(0);
        QCOMPARE(pieces[0]->points().back().x(), 19.0);
        QCOMPARE(pieces[1]->points().front().x(), 30.0);
        QCOMPARE(chart.linePoints(0).size(), 61 - 10);
    }

    void refreshAppendsIncrementally()
    {
        const Scenario s = shortPaperScenario(3000, "fixed");
        Simulation sim(s);
        RunHistory h;
        h.reset(s);
        h.append(sim.initialRecord());
        HeadingChart heading;
        ErrorChart errors;
        SnrChart snr;
        const std::vector<RunChartView *> charts{&heading, &errors, &snr};
        for (RunChartView *c : charts) {
            c->setScenario(s);
            c->setHistory(&h);
        }
        const int headingRebuilds = heading.rebuildCount();
        const int positionRebuilds = errors.positionChart()->rebuildCount();
        while (!sim.finished()) {
            for (int i = 0; i < 37 && !sim.finished(); ++i)
                h.append(sim.step());
            for (RunChartView *c : charts)
                c->refresh();
        }
        QCOMPARE(h.generation(), 1); // never thinned: 3001 points
        QCOMPARE(heading.rebuildCount(), headingRebuilds);
        QCOMPARE(errors.positionChart()->rebuildCount(), positionRebuilds);
        // The same as a chart drawn in one go.
        HeadingChart once;
        once.setScenario(s);
        once.setHistory(&h);
        QVERIFY(samePoints(heading.linePoints(0), once.linePoints(0)));
        ErrorChart errorsOnce;
        errorsOnce.setScenario(s);
        errorsOnce.setHistory(&h);
        QVERIFY(samePoints(errors.positionChart()->linePoints(0), errorsOnce.positionChart()->linePoints(0)));
        // Long lines are cut into pieces, so that appending re-lays out only the last.
        QVERIFY(errors.positionChart()->linePieceCount(0) > 1);
    }

    void thinningContinuesResetRebuilds()
    {
        // 10 000 steps fed 100 at a time: the history thins once (at 8192 points); the chart goes
        // on without redrawing, and still shows only values the core produced.
        const Scenario s = shortPaperScenario(10000, "fixed");
        Simulation sim(s);
        RunHistory h;
        h.reset(s);
        h.append(sim.initialRecord());
        std::vector<StepRecord> records{sim.initialRecord()};
        ErrorChart errors;
        errors.setScenario(s);
        errors.setHistory(&h);
        ErrorNormChart *position = errors.positionChart();
        const int rebuilds = position->rebuildCount();
        while (!sim.finished()) {
            for (int i = 0; i < 100 && !sim.finished(); ++i) {
                records.push_back(sim.step());
                h.append(records.back());
            }
            errors.refresh();
        }
        QCOMPARE(h.stride(), 2);
        QCOMPARE(position->rebuildCount(), rebuilds);
        const QList<QPointF> points = position->linePoints(0);
        int k = 0;
        for (const QPointF &p : points) { // a subsequence of the core's records, in order
            while (k < static_cast<int>(records.size())
                   && !(records[k].timeS == p.x() && records[k].tracks[0].positionErrorM == p.y()))
                ++k;
            QVERIFY2(k < static_cast<int>(records.size()), qPrintable(QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y())));
        }
        QCOMPARE(points.back().x(), 10000.0);

        // A reset is not a thinning: everything is drawn again, from the new run only.
        h.reset(s);
        Simulation again(s);
        h.append(again.initialRecord());
        for (int i = 0; i < 10; ++i)
            h.append(again.step());
        errors.refresh();
        QCOMPARE(position->rebuildCount(), rebuilds + 1);
        const QList<QPointF> fresh = position->linePoints(0);
        QVERIFY(!fresh.isEmpty() && fresh.size() <= 4); // 0..10 s: two display buckets of 9.8 s
        for (const QPointF &p : fresh)
            QVERIFY(p.x() <= 10.0);

        // Nor is a reset followed by a thinning before the next refresh.
        h.reset(s);
        Simulation third(s);
        h.append(third.initialRecord());
        while (h.stride() < 2)
            h.append(third.step());
        errors.refresh();
        QCOMPARE(position->rebuildCount(), rebuilds + 2);
        QCOMPARE(position->linePoints(0).front().x(), 0.0);
    }

    void longRunsAreDecimatedForDisplay()
    {
        // 12 000 steps: the history thins to every 2nd step; the chart keeps the lowest and the
        // highest point of every 1/1024 of the time axis, all of them points of the history.
        const Scenario s = shortPaperScenario(12000, "fixed");
        const DirectRun run = runDirect(s);
        QCOMPARE(run.history.stride(), 2);
        ErrorChart errors;
        errors.setScenario(s);
        errors.setHistory(&run.history);
        const QList<QPointF> points = errors.positionChart()->linePoints(0);
        const QList<QPointF> all = historyPoints(run.history, run.history.positionErrorM(0));
        QVERIFY2(points.size() <= 2 * (ChartView::kBuckets + 1), qPrintable(QString::number(points.size())));
        QVERIFY(points.size() >= ChartView::kBuckets);
        int j = 0;
        for (const QPointF &p : points) { // a subsequence of the history's points
            while (j < all.size() && all[j] != p)
                ++j;
            QVERIFY2(j < all.size(), qPrintable(QStringLiteral("(%1, %2) not in the history").arg(p.x()).arg(p.y())));
        }
        double maxAll = 0.0, maxShown = 0.0;
        for (const QPointF &p : all)
            maxAll = std::max(maxAll, p.y());
        for (const QPointF &p : points)
            maxShown = std::max(maxShown, p.y());
        QCOMPARE(maxShown, maxAll); // spikes survive
    }

    void longRunsAxesLabelWholeNumbers()
    {
        // A 2 000 000 s run with a 80 000 km error: ticks read "500000" and "80000000", never
        // "%g"'s "5e+05"; fractions keep %g. A narrow chart gets fewer time ticks, each readable.
        struct Axes : ChartView {
            using ChartView::fitValueAxis;
            using ChartView::setTimeRange;
            using ChartView::setTitles;
        } chart;
        chart.setTitles(QStringLiteral("Position error"), QStringLiteral("position error (m)"));
        chart.setTimeRange(2e6);
        const auto label = [](const QValueAxis *axis, double v) {
            return QString::asprintf(axis->labelFormat().toLatin1().constData(), v);
        };
        const double interval = chart.timeAxis()->tickInterval(); // 2 to 6 ticks, as the width allows
        QVERIFY(interval >= 2e6 / 6.0 && interval <= 1e6);
        QCOMPARE(label(chart.timeAxis(), interval), QString::number(interval, 'f', 0));
        QCOMPARE(label(chart.timeAxis(), chart.timeAxis()->max()), QStringLiteral("2000000"));
        ValueExtent errors;
        errors.include(0.0);
        errors.include(8.2e7);
        chart.fitValueAxis(errors, ValueFit::FromZero);
        auto *value = qobject_cast<QValueAxis *>(chart.valueAxis());
        QVERIFY(value);
        QVERIFY2(!label(value, value->max()).contains(QLatin1Char('e')), qPrintable(label(value, value->max())));
        ValueExtent small;
        small.include(0.0);
        small.include(0.3);
        chart.fitValueAxis(small, ValueFit::FromZero);
        QCOMPARE(label(value, 0.25), QStringLiteral("0.25"));
        // A 2.5 step (0 to 9 m, with headroom) keeps its decimal: 7.5 is not "8".
        ValueExtent nine;
        nine.include(0.0);
        nine.include(9.0);
        chart.fitValueAxis(nine, ValueFit::FromZero);
        QCOMPARE(value->tickInterval(), 2.5);
        QCOMPARE(label(value, 7.5), QStringLiteral("7.5"));
        QCOMPARE(label(value, 10.0), QStringLiteral("10.0"));

        chart.resize(260, 200);
        chart.show();
        QVERIFY(QTest::qWaitForWindowExposed(&chart));
        QTRY_VERIFY(chart.chart()->plotArea().width() > 0.0);
        QVERIFY2(chart.timeAxis()->tickInterval() >= 1e6,
                 qPrintable(QString::number(chart.timeAxis()->tickInterval())));
        // ... and a short one the unit alone as the value axis's title.
        QCOMPARE(chart.valueAxis()->titleText(), QStringLiteral("m"));
        chart.resize(700, 600);
        QTRY_COMPARE(chart.valueAxis()->titleText(), QStringLiteral("position error (m)"));
    }

    void toolTipShowsTheValue()
    {
        const Scenario s = shortPaperScenario(100);
        const DirectRun run = runDirect(s);
        ErrorChart errors;
        errors.setScenario(s);
        errors.setHistory(&run.history);
        ErrorNormChart *position = errors.positionChart();
        QLineSeries *series = position->lineSeries(0).front();
        const QString text = position->toolTipText(series, QPointF(10.2, 0.0));
        QVERIFY2(text.contains(QStringLiteral("position error")), qPrintable(text));
        QVERIFY2(text.contains(QStringLiteral("t = 10 s")), qPrintable(text));
        QVERIFY2(text.contains(QString::number(run.records[10].tracks[0].positionErrorM, 'f', 2) + QStringLiteral(" m")),
                 qPrintable(text));
        HeadingChart heading;
        heading.setScenario(s);
        heading.setHistory(&run.history);
        const QString h = heading.toolTipText(heading.lineSeries(0).front(), QPointF(50.0, 0.0));
        QVERIFY2(h.startsWith(QStringLiteral("UAV 1\n")) && h.contains(QStringLiteral("t = 50 s"))
                     && h.contains(QString::number(*run.records[50].platforms[1].headingDeg, 'f', 1) + QStringLiteral("\u00B0")),
                 qPrintable(h));
        QVERIFY(heading.toolTipText(series, QPointF()).isEmpty()); // not one of its series
    }

    void exportPngAtTheRequestedSize()
    {
        const Scenario s = shortPaperScenario(300);
        const DirectRun run = runDirect(s);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        HeadingChart heading;
        heading.resize(400, 300);
        heading.setScenario(s);
        heading.setHistory(&run.history);
        heading.show();
        QVERIFY(QTest::qWaitForWindowExposed(&heading));
        const QSizeF before = heading.chart()->size();
        QString error;
        const QString path = dir.filePath(QStringLiteral("heading.png"));
        QVERIFY2(heading.exportPng(path, QSize(1000, 560), &error), qPrintable(error));
        QImage image;
        QVERIFY(image.load(path, "PNG"));
        QCOMPARE(image.size(), QSize(1000, 560));
        QCOMPARE(heading.chart()->size(), before); // the view is left as it was
        // Not blank: the UAV colours are in the picture.
        const QColor uav = receiverColor(0);
        bool found = false;
        for (int y = 0; y < image.height() && !found; ++y)
            for (int x = 0; x < image.width() && !found; ++x) {
                const QColor c = image.pixelColor(x, y);
                found = std::abs(c.red() - uav.red()) + std::abs(c.green() - uav.green()) + std::abs(c.blue() - uav.blue()) < 40;
            }
        QVERIFY(found);

        ErrorChart errors;
        errors.setScenario(s);
        errors.setHistory(&run.history);
        const QString both = dir.filePath(QStringLiteral("errors.png"));
        QVERIFY2(errors.exportPng(both, QSize(800, 900), &error), qPrintable(error));
        QVERIFY(image.load(both, "PNG"));
        QCOMPARE(image.size(), QSize(800, 900));

        // Failures name the file and leave nothing behind.
        const QString bad = dir.filePath(QStringLiteral("no/such/folder/x.png"));
        QVERIFY(!heading.exportPng(bad, QSize(100, 100), &error));
        QVERIFY2(error.contains(bad), qPrintable(error));
        QVERIFY(!heading.exportPng(dir.filePath(QStringLiteral("empty.png")), QSize(0, 10), &error));
        QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("empty.png"))));
    }

    void exportSvgLoads()
    {
        const Scenario s = shortPaperScenario(300);
        const DirectRun run = runDirect(s);
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        SnrChart snr;
        snr.setScenario(s);
        snr.setHistory(&run.history);
        ErrorChart errors;
        errors.setScenario(s);
        errors.setHistory(&run.history);
        const std::vector<std::pair<RunChartView *, QString>> charts{{&snr, QStringLiteral("snr.svg")},
                                                                 {&errors, QStringLiteral("errors.svg")}};
        for (const auto &[chart, name] : charts) {
            const QString path = dir.filePath(name);
            QString error;
            QVERIFY2(chart->exportSvg(path, QSize(900, 500), &error), qPrintable(error));
            QSvgRenderer renderer(path);
            QVERIFY(renderer.isValid());
            QCOMPARE(renderer.viewBoxF(), QRectF(0, 0, 900, 500));
            QFile file(path);
            QVERIFY(file.open(QIODevice::ReadOnly));
            QXmlStreamReader xml(&file);
            int paths = 0;
            while (!xml.atEnd())
                if (xml.readNext() == QXmlStreamReader::StartElement
                    && (xml.name() == QStringLiteral("polyline") || xml.name() == QStringLiteral("path")))
                    ++paths;
            QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
            QVERIFY(paths > 0);
        }
    }

    void piecesPaintFromCachesExportsAsVectors()
    {
        // On screen every piece is drawn from a cached pixmap of itself (a frame strokes only the
        // pieces that changed); an export paints them afresh, as vectors, and leaves the caches on.
        const Scenario s = shortPaperScenario(300);
        const DirectRun run = runDirect(s);
        ErrorChart errors;
        errors.setScenario(s);
        errors.setHistory(&run.history);
        ErrorNormChart *position = errors.positionChart();
        const auto lineItems = [position] {
            QList<QGraphicsItem *> found;
            for (QGraphicsItem *item : position->scene()->items())
                if (item->toGraphicsObject() && item->toGraphicsObject()->inherits("LineChartItem"))
                    found << item;
            return found;
        };
        const auto cached = [&lineItems] {
            int n = 0;
            for (QGraphicsItem *item : lineItems())
                n += item->cacheMode() == QGraphicsItem::DeviceCoordinateCache;
            return n;
        };
        QVERIFY(!lineItems().isEmpty());
        QCOMPARE(cached(), lineItems().size());
        QCOMPARE(lineItems().size(), position->chart()->series().size());

        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("errors.svg"));
        QString error;
        QVERIFY2(errors.exportSvg(path, QSize(900, 500), &error), qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&file);
        int images = 0;
        while (!xml.atEnd())
            if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QStringLiteral("image"))
                ++images;
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QCOMPARE(images, 0);
        QCOMPARE(cached(), lineItems().size());
    }
};

QTEST_MAIN(TestUiCharts)
#include "tst_ui_charts.moc"
