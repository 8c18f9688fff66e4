// The map canvas (ui/map): its items follow the document; fit all, wheel zoom and panning; the
// run overlays fed from a RunHistory (incremental paths, rebuild on thinning, cleared on reset);
// and rendering to an image. Runs offscreen. (Editing with mouse and keys: tst_ui_mapedit; how the
// track, ellipse and marker items draw: tst_ui_mapdrawing.)
#include "MapTestSupport.h"
#include "TestSupport.h"

#include "RunHistory.h"
#include "ScenarioDocument.h"
#include "map/HeadingHandle.h"
#include "map/HorizonPlans.h"
#include "map/MapCoordinates.h"
#include "map/MapRenderer.h"
#include "map/MapScene.h"
#include "map/MapView.h"
#include "map/PlatformItem.h"
#include "map/TrackOverlay.h"
#include "sim/Simulation.h"

#include <QGraphicsPathItem>
#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace msts;
using namespace msts::ui;
using map::toScene;
using msts::test::itemsOfType;
using msts::test::MapFixture;

namespace {

// A fabricated step: one transmitter at the origin (or moving east at 1 m/s), two UAVs flying east
// and north, one target flying north-east; the estimate 20 m east and 10 m south of the truth.
StepRecord fabricatedStep(int k, bool movingBase = false)
{
    StepRecord r;
    r.step = k;
    r.timeS = k * 1.0;
    TrackRecord track;
    track.truth = Vec4(10.0 * k, 50000.0 + 5.0 * k, 10.0, 5.0);
    track.estimate = track.truth + Vec4(20.0, -10.0, 0.0, 0.0);
    track.covariance = Vec4(100.0, 400.0, 1.0, 1.0).asDiagonal();
    r.tracks = {track};
    PlatformRecord base;
    if (movingBase) {
        base.positionM = Vec2(1.0 * k, 0.0);
        base.velocityMps = Vec2(1.0, 0.0);
    }
    PlatformRecord uav1;
    uav1.positionM = Vec2(10000.0 + 100.0 * k, 20000.0);
    uav1.velocityMps = Vec2(100.0, 0.0);
    uav1.headingDeg = 0.0;
    PlatformRecord uav2 = uav1;
    uav2.positionM = Vec2(10000.0, 10000.0 + 100.0 * k);
    uav2.velocityMps = Vec2(0.0, 100.0);
    uav2.headingDeg = 90.0;
    r.platforms = {base, uav1, uav2};
    r.measurements.assign(2, MeasurementRecord{true, 1e-4, 10.0, 1e-7, 0.1, 30.0});
    return r;
}

QList<map::TrackPathItem *> tracksWithRole(QGraphicsScene *scene, map::TrackPathItem::Role role)
{
    QList<map::TrackPathItem *> found;
    for (auto *t : itemsOfType<map::TrackPathItem>(scene))
        if (t->role() == role)
            found.push_back(t);
    return found;
}

} // namespace

class TestUiMap : public QObject {
    Q_OBJECT

private slots:
    void niceNumbers_data();
    void niceNumbers();
    void kmLabels_data();
    void kmLabels();
    void itemsFollowTheDocument();
    void fitAllContainsEverything();
    void fitAllReachesAnyExtent();
    void aFittedViewStaysFittedWhenResized();
    void manoeuvresDrawThePlannedPath();
    void horizonPlansDrawWhilePaused();
    void wheelZoomKeepsThePointUnderTheCursor();
    void arrowKeysAndMiddleDragPan();
    void runOverlays();
    void runOverlaysRebuildAfterThinning();
    void covarianceSigmaScalesTheEllipse();
    void rangeEllipsesPassThroughTheTarget();
    void renderMapDrawsPixels();
};

void TestUiMap::niceNumbers_data()
{
    QTest::addColumn<double>("value");
    QTest::addColumn<double>("ceil");
    QTest::addColumn<double>("floor");
    QTest::newRow("1") << 1.0 << 1.0 << 1.0;
    QTest::newRow("1.3") << 1.3 << 2.0 << 1.0;
    QTest::newRow("3") << 3.0 << 5.0 << 2.0;
    QTest::newRow("7") << 7.0 << 10.0 << 5.0;
    QTest::newRow("2000") << 2000.0 << 2000.0 << 2000.0;
    QTest::newRow("0.03") << 0.03 << 0.05 << 0.02;
    QTest::newRow("11000") << 11000.0 << 20000.0 << 10000.0;
}

void TestUiMap::niceNumbers()
{
    QFETCH(double, value);
    QFETCH(double, ceil);
    QFETCH(double, floor);
    QCOMPARE(map::niceCeil(value), ceil);
    QCOMPARE(map::niceFloor(value), floor);
}

void TestUiMap::kmLabels_data()
{
    QTest::addColumn<double>("metres");
    QTest::addColumn<double>("step");
    QTest::addColumn<QString>("label");
    QTest::newRow("20 km") << 20000.0 << 10000.0 << QStringLiteral("20");
    QTest::newRow("-5 km") << -5000.0 << 5000.0 << QStringLiteral("\u22125");
    QTest::newRow("0.5 km") << 500.0 << 500.0 << QStringLiteral("0.5");
    QTest::newRow("zero") << -1e-9 << 200.0 << QStringLiteral("0.0");
    QTest::newRow("0.05 km") << 50.0 << 50.0 << QStringLiteral("0.05");
}

void TestUiMap::kmLabels()
{
    QFETCH(double, metres);
    QFETCH(double, step);
    QFETCH(QString, label);
    QCOMPARE(map::formatKm(metres, step), label);
    QCOMPARE(map::formatDistance(5000.0), QStringLiteral("5 km"));
    QCOMPARE(map::formatDistance(200.0), QStringLiteral("200 m"));
}

void TestUiMap::itemsFollowTheDocument()
{
    MapFixture f;
    QCOMPARE(itemsOfType<map::TransmitterItem>(f.scene.get()).size(), 1);
    QCOMPARE(itemsOfType<map::ReceiverItem>(f.scene.get()).size(), 2);
    QCOMPARE(itemsOfType<map::TargetItem>(f.scene.get()).size(), 1);
    // Scene y is -north.
    QCOMPARE(f.item(EntityKind::Receiver, 0)->pos(), QPointF(10000.0, -20000.0));
    QCOMPARE(f.item(EntityKind::Target, 0)->pos(), QPointF(0.0, -50000.0));
    QVERIFY(f.item(EntityKind::Receiver, 0)->flags() & QGraphicsItem::ItemIgnoresTransformations);
    QCOMPARE(f.item(EntityKind::Receiver, 0)->display().name, QStringLiteral("UAV 1"));
    QVERIFY(f.item(EntityKind::Transmitter, 0)->headingHandle() == nullptr);
    QVERIFY(f.item(EntityKind::Target, 0)->headingHandle() != nullptr);

    Scenario s = f.document.scenario();
    s.receivers[1].positionM = Vec2(-3000.0, 4000.0);
    s.receivers[1].headingDeg = 45.0;
    f.document.edit(s, QStringLiteral("edit"));
    QCOMPARE(f.item(EntityKind::Receiver, 1)->pos(), QPointF(-3000.0, -4000.0));
    QCOMPARE(f.item(EntityKind::Receiver, 1)->display().headingDeg, 45.0);
    f.document.undoStack()->undo();
    QCOMPARE(f.item(EntityKind::Receiver, 1)->pos(), QPointF(10000.0, -10000.0));

    Scenario big = test::paperScenario();
    big.receivers.resize(5, big.receivers.front());
    f.document.reset(big);
    QCOMPARE(itemsOfType<map::ReceiverItem>(f.scene.get()).size(), 5);
}

// The docks and toolbars settle after the first fit (and a user resizes the window): a view not
// zoomed or panned since its fit refits; one the user zoomed keeps the user's zoom.
void TestUiMap::aFittedViewStaysFittedWhenResized()
{
    MapFixture f;
    f.view->fitAll();
    const double before = f.view->pixelsPerMetre();
    f.view->resize(400, 300);
    QTRY_VERIFY(f.view->pixelsPerMetre() < 0.8 * before);
    const QRect inner = f.viewport()->rect().adjusted(10, 10, -10, -10);
    for (QGraphicsItem *i : f.scene->items())
        if (auto *p = dynamic_cast<map::PlatformItem *>(i))
            QVERIFY2(inner.contains(f.view->mapFromScene(p->pos())), qPrintable(p->display().name));
    f.view->zoomBy(2.0);
    const double zoomed = f.view->pixelsPerMetre();
    f.view->resize(900, 700);
    QTest::qWait(50);
    QCOMPARE(f.view->pixelsPerMetre(), zoomed);
}

// A target with manoeuvres shows its planned path (the noise-free truth, from the core's motion)
// before a run; one without shows none.
void TestUiMap::manoeuvresDrawThePlannedPath()
{
    MapFixture f;
    const auto planned = [&f] {
        QList<QGraphicsPathItem *> paths;
        for (QGraphicsItem *i : f.scene->items())
            if (auto *p = dynamic_cast<QGraphicsPathItem *>(i); p && p->isVisible() &&
                                                                p->pen().style() == Qt::DashLine &&
                                                                p->toolTip().contains(QStringLiteral("planned")))
                paths.append(p);
        return paths;
    };
    QVERIFY(planned().isEmpty());
    Scenario s = f.document.scenario();
    s.targets[0].processNoise = Vec4::Zero();
    s.targets[0].manoeuvres = {{100.0, 30.0, 3.0, 0.0}};
    f.document.edit(s, QStringLiteral("manoeuvre"));
    const QList<QGraphicsPathItem *> paths = planned();
    QCOMPARE(paths.size(), 1);
    const QPainterPath &path = paths.front()->path();
    QCOMPARE(path.elementCount(), s.time.steps() + 1);
    // Its end is where the core's noise-free truth ends.
    Simulation sim(s, 0, "fixed");
    Vec4 truth = sim.initialRecord().tracks[0].truth;
    while (!sim.finished())
        truth = sim.step().tracks[0].truth;
    const QPointF end = path.elementAt(path.elementCount() - 1);
    QVERIFY2(QLineF(end, toScene(positionOf(truth))).length() < 1e-6, qPrintable(QString::number(end.x())));
    f.document.undoStack()->undo();
    QVERIFY(planned().isEmpty());
}

void TestUiMap::fitAllContainsEverything()
{
    MapFixture f;
    f.document.addEntity(EntityKind::Target, Vec2(180000.0, -120000.0));
    f.document.addEntity(EntityKind::Receiver, Vec2(-60000.0, 90000.0));
    f.view->fitAll();
    const QRect inner = f.viewport()->rect().adjusted(20, 20, -20, -20);
    for (QGraphicsItem *i : f.scene->items()) {
        if (auto *p = dynamic_cast<map::PlatformItem *>(i))
            QVERIFY2(inner.contains(f.view->mapFromScene(p->pos())), qPrintable(p->display().name));
    }
    // Not absurdly zoomed out: the extent fills a good part of the view.
    const QPoint a = f.view->mapFromScene(toScene(Vec2(180000.0, -120000.0)));
    const QPoint b = f.view->mapFromScene(toScene(Vec2(-60000.0, 90000.0)));
    QVERIFY(std::abs(a.x() - b.x()) > f.viewport()->width() / 2 || std::abs(a.y() - b.y()) > f.viewport()->height() / 2);

    // With a run, the tracks count too.
    RunHistory history;
    history.reset(test::paperScenario());
    f.document.reset(test::paperScenario());
    for (int k = 0; k <= 600; ++k)
        history.append(fabricatedStep(k));
    f.scene->setRunHistory(&history);
    f.view->fitAll();
    for (const Vec2 &p : history.receiverTrack(0))
        QVERIFY(inner.contains(f.view->mapFromScene(toScene(p))));
    for (const Vec2 &p : history.trueTrack(0))
        QVERIFY(inner.contains(f.view->mapFromScene(toScene(p))));
}

// A lost track's estimate 81,000 km away (a 200000 s run) is still fitted: the zoom and the
// scene were once capped at 5 km per pixel and 10,000 km; a non-finite estimate leaves the rest
// fitted.
void TestUiMap::fitAllReachesAnyExtent()
{
    MapFixture f;
    RunHistory history;
    history.reset(test::paperScenario());
    const Vec2 far(8.18e7, -3.0e7);
    for (int k = 0; k <= 10; ++k) {
        StepRecord r = fabricatedStep(k);
        if (k == 10)
            r.tracks[0].estimate.head<2>() = far;
        history.append(r);
    }
    f.scene->setRunHistory(&history);
    f.view->fitAll();
    const QRect inner = f.viewport()->rect().adjusted(10, 10, -10, -10);
    QVERIFY2(inner.contains(f.view->mapFromScene(toScene(far))), qPrintable(QString::number(f.view->pixelsPerMetre())));
    QVERIFY(inner.contains(f.view->mapFromScene(toScene(Vec2(0.0, 0.0)))));

    StepRecord lost = fabricatedStep(11);
    lost.tracks[0].estimate.head<2>() = Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0);
    history.append(lost);
    f.scene->refreshRun();
    f.view->fitAll();
    QVERIFY(std::isfinite(f.view->pixelsPerMetre()) && f.view->pixelsPerMetre() > 0.0);
    QVERIFY(inner.contains(f.view->mapFromScene(toScene(Vec2(10000.0, 20000.0))))); // UAV 1's start
}

// A receding-horizon run's plans (MODEL.md 7.7) are drawn only when asked (the window: while
// paused), from each UAV along the plan of the step shown; a greedy run has none.
void TestUiMap::horizonPlansDrawWhilePaused()
{
    MapFixture f;
    Scenario s = test::paperScenario();
    s.policy.name = "ecm";
    s.policy.horizonSteps = 5;
    s.time.durationS = 4.0;
    f.document.reset(s);
    RunHistory history;
    history.reset(s);
    Simulation sim(s, 0);
    history.append(sim.initialRecord());
    StepRecord last;
    for (int k = 1; k <= 3; ++k)
        history.append(last = sim.step());
    f.scene->setRunHistory(&history);
    // The plan flies as UAVs do: legs of V dt, turning at most C a step (from the outcome).
    QCOMPARE(last.plannedPositionsM.size(), std::size_t(5));
    for (int i = 0; i < 2; ++i) {
        const double V = s.receivers[i].speedMps;
        for (int h = 1; h < 5; ++h) {
            const Vec2 leg = last.plannedPositionsM[h][i] - last.plannedPositionsM[h - 1][i];
            QVERIFY(std::abs(leg.norm() - V * s.time.stepS) < 1e-6);
            if (h > 1) {
                const Vec2 before = last.plannedPositionsM[h - 1][i] - last.plannedPositionsM[h - 2][i];
                const double turn = std::acos(std::clamp(leg.dot(before) / (leg.norm() * before.norm()), -1.0, 1.0));
                QVERIFY(turn <= degToRad(s.receivers[i].maxTurnDegPerStep) + 1e-9);
            }
        }
    }
    QCOMPARE(f.scene->horizonPlans().shownCount(), 0);
    QSignalSpy said(f.scene.get(), &MapScene::statusMessage);
    f.scene->setShowHorizonPlans(true);
    QCOMPARE(f.scene->horizonPlans().shownCount(), 2);
    // The status bar says where the plans are: 4 steps ahead from the UAV's position, about 4 V dt.
    QCOMPARE(said.count(), 1);
    const QString message = said.front().front().toString();
    QVERIFY2(message.contains(QStringLiteral("4 steps ahead")) &&
                 message.contains(QString::number(4 * s.receivers[0].speedMps * s.time.stepS / 1000.0, 'f', 1)),
             qPrintable(message));
    for (QGraphicsItem *item : f.scene->items()) {
        auto *p = dynamic_cast<QGraphicsPathItem *>(item);
        if (!p || !p->isVisible() || !p->toolTip().contains(QStringLiteral("plan:")))
            continue;
        const QPainterPath &path = p->path();
        QCOMPARE(path.elementCount(), 5); // where the UAV is, then the plan's steps k + 1 .. k + 4
        bool fromAUav = false, alongAPlan = false;
        for (int i = 0; i < 2; ++i) {
            fromAUav |= QLineF(path.elementAt(0), toScene(last.platforms[1 + i].positionM)).length() < 1e-9;
            alongAPlan |= QLineF(path.elementAt(4), toScene(last.plannedPositionsM[4][i])).length() < 1e-9;
        }
        QVERIFY(fromAUav && alongAPlan);
    }
    f.scene->setShowHorizonPlans(false);
    QCOMPARE(f.scene->horizonPlans().shownCount(), 0);

    s.policy.horizonSteps = 1; // greedy: nothing to draw
    f.document.reset(s);
    history.reset(s);
    Simulation greedy(s, 0);
    history.append(greedy.initialRecord());
    history.append(greedy.step());
    f.scene->setShowHorizonPlans(true);
    f.scene->refreshRun();
    QCOMPARE(f.scene->horizonPlans().shownCount(), 0);
}

void TestUiMap::wheelZoomKeepsThePointUnderTheCursor()
{
    MapFixture f;
    const QPointF cursor(200.0, 150.0);
    const QPointF before = f.view->mapToScene(cursor.toPoint());
    const double scale = f.view->pixelsPerMetre();
    QWheelEvent wheel(cursor, f.viewport()->mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QCoreApplication::sendEvent(f.viewport(), &wheel);
    QVERIFY(f.view->pixelsPerMetre() > scale * 1.1);
    const QPointF after = f.view->mapToScene(cursor.toPoint());
    QVERIFY2(QLineF(before, after).length() < 2.0 / f.view->pixelsPerMetre(),
             qPrintable(QStringLiteral("moved %1 m").arg(QLineF(before, after).length())));
    f.view->zoomBy(0.5);
    QVERIFY(std::abs(f.view->pixelsPerMetre() - scale * 1.2 * 0.5) < 1e-9);
    f.view->zoomBy(1e-9);
    QCOMPARE(f.view->pixelsPerMetre(), MapView::kMinPixelsPerMetre);
}

void TestUiMap::arrowKeysAndMiddleDragPan()
{
    MapFixture f;
    const QPoint centre = f.viewport()->rect().center();
    const QPointF before = f.view->mapToScene(centre);
    QTest::keyClick(f.view.get(), Qt::Key_Right);
    const QPointF afterKey = f.view->mapToScene(centre);
    QVERIFY(afterKey.x() > before.x()); // the view moved east
    QCOMPARE(afterKey.y(), before.y());
    QTest::keyClick(f.view.get(), Qt::Key_Up);
    QVERIFY(f.view->mapToScene(centre).y() < afterKey.y()); // north: scene y decreases

    // Middle drag: the map follows the mouse.
    const QPointF grabbed = f.view->mapToScene(QPoint(300, 300));
    QTest::mousePress(f.viewport(), Qt::MiddleButton, {}, QPoint(300, 300));
    QTest::mouseMove(f.viewport(), QPoint(350, 320));
    QTest::mouseMove(f.viewport(), QPoint(400, 340));
    QTest::mouseRelease(f.viewport(), Qt::MiddleButton, {}, QPoint(400, 340));
    QVERIFY(QLineF(f.view->mapToScene(QPoint(400, 340)), grabbed).length() < 2.0 * f.metresPerPixel());
    QVERIFY(f.document.selection().isEmpty());

    // Left drag on empty space pans too (Select mode) and edits nothing.
    const int commands = f.document.undoStack()->count();
    const QPointF grabbed2 = f.view->mapToScene(QPoint(600, 500));
    QTest::mousePress(f.viewport(), Qt::LeftButton, {}, QPoint(600, 500));
    QTest::mouseMove(f.viewport(), QPoint(580, 480));
    QTest::mouseMove(f.viewport(), QPoint(560, 460));
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, {}, QPoint(560, 460));
    QVERIFY(QLineF(f.view->mapToScene(QPoint(560, 460)), grabbed2).length() < 2.0 * f.metresPerPixel());
    QCOMPARE(f.document.undoStack()->count(), commands);
}

void TestUiMap::runOverlays()
{
    MapFixture f;
    RunHistory history;
    history.reset(f.document.scenario());
    f.scene->setRunHistory(&history); // empty: nothing yet
    QVERIFY(!f.scene->isShowingRun());
    QVERIFY(itemsOfType<map::TrackPathItem>(f.scene.get()).isEmpty());

    const int K = 400;
    for (int k = 0; k < K; ++k)
        history.append(fabricatedStep(k));
    f.scene->refreshRun();
    QVERIFY(f.scene->isShowingRun());
    using Role = map::TrackPathItem::Role;
    QCOMPARE(tracksWithRole(f.scene.get(), Role::TrueTrack).size(), 1);
    QCOMPARE(tracksWithRole(f.scene.get(), Role::EstimatedTrack).size(), 1);
    QCOMPARE(tracksWithRole(f.scene.get(), Role::ReceiverTrack).size(), 2);
    QCOMPARE(tracksWithRole(f.scene.get(), Role::TransmitterTrack).size(), 0); // the base stands still
    for (auto *t : itemsOfType<map::TrackPathItem>(f.scene.get()))
        QCOMPARE(t->path().elementCount(), K); // one moveTo, K - 1 lineTo
    map::TrackPathItem *uavTrack = tracksWithRole(f.scene.get(), Role::ReceiverTrack).front();
    const int i = uavTrack->index();
    QCOMPARE(uavTrack->path().elementAt(K - 1).x, history.receiverTrack(i).back().x());
    QCOMPARE(uavTrack->path().elementAt(K - 1).y, -history.receiverTrack(i).back().y());

    // Markers: a start cross and one at 300 s per UAV; the target's at 0 and 300 s.
    int crosses = 0;
    int dots = 0;
    for (auto *m : itemsOfType<map::MarkerItem>(f.scene.get())) {
        crosses += m->markerShape() == map::MarkerItem::Shape::Cross;
        dots += m->markerShape() == map::MarkerItem::Shape::Dot;
    }
    QCOMPARE(crosses, 2);
    QCOMPARE(dots, 2);
    QCOMPARE(itemsOfType<map::CovarianceEllipseItem>(f.scene.get()).size(), 1);

    // Platforms at their latest positions, with the latest headings, and locked.
    const StepRecord last = fabricatedStep(K - 1);
    QCOMPARE(f.item(EntityKind::Receiver, 0)->pos(), toScene(last.platforms[1].positionM));
    QCOMPARE(f.item(EntityKind::Receiver, 1)->display().headingDeg, 90.0);
    QCOMPARE(f.item(EntityKind::Target, 0)->pos(), toScene(positionOf(last.tracks[0].truth)));
    QVERIFY(!f.item(EntityKind::Receiver, 0)->isEditable());
    // A drag does nothing while the run is shown, and says why.
    QSignalSpy messages(f.scene.get(), &MapScene::statusMessage);
    const int commands = f.document.undoStack()->count();
    const QPoint p0 = f.itemPoint(EntityKind::Receiver, 0);
    QTest::mousePress(f.viewport(), Qt::LeftButton, {}, p0);
    QTest::mouseMove(f.viewport(), p0 + QPoint(30, 30));
    QTest::mouseMove(f.viewport(), p0 + QPoint(40, 30));
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, {}, p0 + QPoint(40, 30));
    QCOMPARE(f.document.undoStack()->count(), commands);
    QCOMPARE(messages.size(), 1);
    // Other edits work (the main window resets the run on them); a new target shows at its
    // scenario position, beyond the run's entities.
    f.scene->setTool(MapScene::Tool::PlaceTarget);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(30000.0, 30000.0)));
    QCOMPARE(f.document.count(EntityKind::Target), 2);
    QCOMPARE(f.item(EntityKind::Target, 1)->pos(), toScene(f.document.positionOf({EntityKind::Target, 1})));
    QCOMPARE(f.item(EntityKind::Target, 0)->pos(), toScene(positionOf(last.tracks[0].truth)));
    // Range ellipses follow the run: one per channel, through the estimate.
    f.scene->setShowRangeEllipses(true);
    QCOMPARE(itemsOfType<map::RangeEllipseItem>(f.scene.get()).size(), 2);
    f.scene->setShowRangeEllipses(false);

    // More steps: the same items, grown incrementally.
    const auto before = itemsOfType<map::TrackPathItem>(f.scene.get());
    for (int k = K; k < K + 50; ++k)
        history.append(fabricatedStep(k));
    f.scene->refreshRun();
    const auto after = itemsOfType<map::TrackPathItem>(f.scene.get());
    QCOMPARE(QSet<map::TrackPathItem *>(after.begin(), after.end()), QSet<map::TrackPathItem *>(before.begin(), before.end()));
    for (auto *t : after)
        QCOMPARE(t->path().elementCount(), K + 50);

    // Reset: overlays gone, platforms back at their scenario positions and editable. The placed
    // target undone first: the fabricated steps below have the paper scenario's one target, and
    // RunHistory refuses records of another shape than the scenario it was reset with.
    f.document.undoStack()->undo();
    QCOMPARE(f.document.count(EntityKind::Target), 1);
    history.reset(f.document.scenario());
    f.scene->refreshRun();
    QVERIFY(!f.scene->isShowingRun());
    QVERIFY(itemsOfType<map::TrackPathItem>(f.scene.get()).isEmpty());
    QVERIFY(itemsOfType<map::MarkerItem>(f.scene.get()).isEmpty());
    QVERIFY(itemsOfType<map::CovarianceEllipseItem>(f.scene.get()).isEmpty());
    QCOMPARE(f.item(EntityKind::Receiver, 0)->pos(), QPointF(10000.0, -20000.0));
    QCOMPARE(f.item(EntityKind::Receiver, 1)->display().headingDeg, 0.0);
    QVERIFY(f.item(EntityKind::Receiver, 0)->isEditable());

    // Step 0 alone (a run reset and not yet started) is the scenario as edited: no overlays.
    history.append(fabricatedStep(0));
    f.scene->refreshRun();
    QVERIFY(!f.scene->isShowingRun());
    QVERIFY(itemsOfType<map::TrackPathItem>(f.scene.get()).isEmpty());
    QVERIFY(f.item(EntityKind::Receiver, 0)->isEditable());
    // Removing the history does the same as a reset.
    history.append(fabricatedStep(1));
    f.scene->refreshRun();
    QVERIFY(!itemsOfType<map::TrackPathItem>(f.scene.get()).isEmpty());
    f.scene->setRunHistory(nullptr);
    QVERIFY(itemsOfType<map::TrackPathItem>(f.scene.get()).isEmpty());
}

void TestUiMap::runOverlaysRebuildAfterThinning()
{
    MapFixture f;
    RunHistory history;
    history.reset(f.document.scenario());
    f.scene->setRunHistory(&history);
    int k = 0;
    for (; k < RunHistory::kMaxPoints - 10; ++k)
        history.append(fabricatedStep(k, true));
    f.scene->refreshRun();
    const int generation = history.generation();
    for (; history.generation() == generation; ++k)
        history.append(fabricatedStep(k, true));
    f.scene->refreshRun();
    QVERIFY(history.pointCount() < RunHistory::kMaxPoints);
    // A moving transmitter has a track too.
    QCOMPARE(tracksWithRole(f.scene.get(), map::TrackPathItem::Role::TransmitterTrack).size(), 1);
    QCOMPARE(itemsOfType<map::TrackPathItem>(f.scene.get()).size(), 5);
    for (auto *t : itemsOfType<map::TrackPathItem>(f.scene.get())) {
        QCOMPARE(t->path().elementCount(), history.pointCount());
        QCOMPARE(t->pointCount(), history.pointCount());
    }
}

void TestUiMap::covarianceSigmaScalesTheEllipse()
{
    MapFixture f;
    RunHistory history;
    history.reset(f.document.scenario());
    history.append(fabricatedStep(0));
    history.append(fabricatedStep(1));
    f.scene->setRunHistory(&history);
    auto *ellipse = itemsOfType<map::CovarianceEllipseItem>(f.scene.get()).value(0);
    QVERIFY(ellipse);
    f.scene->setCovarianceSigma(1.0);
    QRectF r1 = ellipse->path().controlPointRect();
    // P = diag(100, 400): 1-sigma semi-axes 10 m (east) and 20 m (north), about the estimate.
    QVERIFY(std::abs(r1.width() - 20.0) < 0.1);
    QVERIFY(std::abs(r1.height() - 40.0) < 0.1);
    QVERIFY(QLineF(r1.center(), toScene(Vec2(30.0, 49995.0))).length() < 0.01); // step 1's estimate
    f.scene->setCovarianceSigma(3.0);
    QVERIFY(std::abs(ellipse->path().controlPointRect().width() - 60.0) < 0.1);
}

void TestUiMap::rangeEllipsesPassThroughTheTarget()
{
    MapFixture f;
    QVERIFY(itemsOfType<map::RangeEllipseItem>(f.scene.get()).isEmpty());
    f.scene->setShowRangeEllipses(true);
    const auto ellipses = itemsOfType<map::RangeEllipseItem>(f.scene.get());
    QCOMPARE(ellipses.size(), 2); // 1 target x 1 transmitter x 2 UAVs
    const QPointF target = toScene(f.document.positionOf({EntityKind::Target, 0}));
    for (auto *e : ellipses) {
        double nearest = 1e300;
        const QPolygonF polygon = e->path().toFillPolygon();
        for (int k = 0; k + 1 < polygon.size(); ++k) {
            // Distance from the target to each segment.
            const QPointF a = polygon[k], b = polygon[k + 1];
            const QPointF ab = b - a;
            const double t = std::clamp(QPointF::dotProduct(target - a, ab) / QPointF::dotProduct(ab, ab), 0.0, 1.0);
            nearest = std::min(nearest, QLineF(a + t * ab, target).length());
        }
        QVERIFY2(nearest < 50.0, qPrintable(QString::number(nearest)));
    }
    f.scene->setShowRangeEllipses(false);
    QVERIFY(itemsOfType<map::RangeEllipseItem>(f.scene.get()).isEmpty());
}

void TestUiMap::renderMapDrawsPixels()
{
    MapFixture f;
    RunHistory history;
    history.reset(f.document.scenario());
    for (int k = 0; k <= 900; ++k)
        history.append(fabricatedStep(k));
    f.scene->setRunHistory(&history);
    f.scene->setShowRangeEllipses(true);
    f.document.setSelection({{EntityKind::Receiver, 0}});
    f.view->fitAll();

    for (double scale : {1.0, 2.0}) {
        QImage image(f.viewport()->size() * scale, QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::transparent);
        QPainter painter(&image);
        f.view->renderMap(&painter, QRectF(QPointF(0, 0), QSizeF(image.size())));
        painter.end();
        if (qEnvironmentVariableIsSet("MSTS_MAP_SHOT"))
            image.save(QStringLiteral("%1-%2x.png").arg(qEnvironmentVariable("MSTS_MAP_SHOT")).arg(scale));

        const QRgb background = map::style::background().rgb();
        const QColor uav = map::style::receiverColor(0);
        int transparent = 0;
        int drawn = 0;
        int uavColoured = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb p = image.pixel(x, y);
                transparent += qAlpha(p) == 0;
                drawn += (p | 0xff000000) != (background | 0xff000000);
                uavColoured += std::abs(qRed(p) - uav.red()) + std::abs(qGreen(p) - uav.green()) + std::abs(qBlue(p) - uav.blue()) < 30;
            }
        QCOMPARE(transparent, 0); // the whole target is painted
        QVERIFY2(drawn > image.width() * image.height() / 50, qPrintable(QString::number(drawn)));
        QVERIFY2(uavColoured > 50 * scale * scale, qPrintable(QString::number(uavColoured)));
    }
    // Export leaves the scene as it was.
    QVERIFY(!f.scene->isExporting());
    QCOMPARE(f.item(EntityKind::Receiver, 0)->transform(), QTransform());
}

QTEST_MAIN(TestUiMap)
#include "tst_ui_map.moc"
