// The map canvas (ui/map): placing, dragging, turning and deleting entities with simulated mouse
// and keys, each one undo step; two-way selection sync and multi-selection; fit all; the run
// overlays fed from a RunHistory (incremental paths, rebuild on thinning, cleared on reset); and
// rendering to an image. Runs offscreen.
#include "TestSupport.h"

#include "RunHistory.h"
#include "ScenarioDocument.h"
#include "map/HeadingHandle.h"
#include "map/MapCoordinates.h"
#include "map/MapRenderer.h"
#include "map/MapScene.h"
#include "map/MapView.h"
#include "map/PlatformItem.h"
#include "map/TrackOverlay.h"

#include <QAction>
#include <QElapsedTimer>
#include <QImage>
#include <QMouseEvent>
#include <QMenu>
#include <QPainter>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStyleOptionGraphicsItem>
#include <QTest>
#include <QWheelEvent>

#include <cmath>
#include <memory>

using namespace msts;
using namespace msts::ui;
using map::toScene;

namespace {

// A scene and a view on the paper scenario (Base, UAV 1, UAV 2, Target), shown offscreen at a
// fixed zoom of 100 m per pixel centred on (10 km, 25 km).
struct MapFixture {
    ScenarioDocument document;
    std::unique_ptr<MapScene> scene;
    std::unique_ptr<MapView> view;

    MapFixture()
    {
        document.reset(test::paperScenario());
        scene = std::make_unique<MapScene>(&document);
        view = std::make_unique<MapView>(scene.get());
        view->resize(900, 700);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        QCoreApplication::processEvents(); // the first show's deferred fit
        view->zoomBy(0.01 / view->pixelsPerMetre()); // 0.01 px/m
        view->centerOn(toScene(Vec2(10000.0, 25000.0)));
    }

    double metresPerPixel() const { return 1.0 / view->pixelsPerMetre(); }
    QPoint viewportPoint(const Vec2 &eastNorthM) const { return view->mapFromScene(toScene(eastNorthM)); }
    QWidget *viewport() const { return view->viewport(); }
    map::PlatformItem *item(EntityKind kind, int index) const { return scene->platformItem({kind, index}); }
    QPoint itemPoint(EntityKind kind, int index) const { return view->mapFromScene(item(kind, index)->pos()); }
};

// QTest::mouseMove() carries no keyboard modifiers: a move with the left button and modifiers held.
void mouseMoveWith(QWidget *widget, const QPoint &pos, Qt::KeyboardModifiers modifiers)
{
    QMouseEvent move(QEvent::MouseMove, QPointF(pos), widget->mapToGlobal(QPointF(pos)), Qt::NoButton, Qt::LeftButton,
                     modifiers);
    QCoreApplication::sendEvent(widget, &move);
}

template <typename Item>
QList<Item *> itemsOfType(QGraphicsScene *scene)
{
    QList<Item *> found;
    for (QGraphicsItem *i : scene->items())
        if (auto *cast = qgraphicsitem_cast<Item *>(i))
            found.push_back(cast);
    return found;
}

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

// The drawing the track items must look like, as the map drew them before the simplification:
// the path mapped to the device, thinned to steps of half a pixel, stroked in one polyline (or
// polygon) with the item's pen.
QImage drawReference(const QPainterPath &path, const QPen &pen, const QBrush &brush, const QTransform &world,
                     const QSize &size)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    QPolygonF device;
    const int n = path.elementCount();
    for (int k = 0; k < n; ++k) {
        const QPointF q = world.map(QPointF(path.elementAt(k).x, path.elementAt(k).y));
        if (device.isEmpty() || k == n - 1 || (q - device.constLast()).manhattanLength() >= 0.5)
            device.push_back(q);
    }
    painter.setPen(pen);
    painter.setBrush(brush);
    if (brush.style() == Qt::NoBrush)
        painter.drawPolyline(device);
    else
        painter.drawPolygon(device);
    return image;
}

QImage drawItem(QGraphicsItem &item, const QTransform &world, const QSize &size)
{
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setWorldTransform(world);
    QStyleOptionGraphicsItem option;
    item.paint(&painter, &option, nullptr);
    return image;
}

// Pixels that differ by more than `threshold` (of 255) in any channel, and the pixels that are
// not white in either image (what was drawn).
struct ImageDifference {
    int differing = 0;
    int drawn = 0;
};

ImageDifference compareImages(const QImage &a, const QImage &b, int threshold)
{
    ImageDifference d;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y);
            const QRgb q = b.pixel(x, y);
            d.drawn += p != 0xffffffff || q != 0xffffffff;
            d.differing += std::abs(qRed(p) - qRed(q)) > threshold || std::abs(qGreen(p) - qGreen(q)) > threshold
                || std::abs(qBlue(p) - qBlue(q)) > threshold;
        }
    return d;
}

QPen trackPen(Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(QColor(200, 40, 40), style == Qt::SolidLine ? 2.0 : 1.3, Qt::SolidLine, Qt::FlatCap, Qt::BevelJoin);
    if (style != Qt::SolidLine)
        pen.setDashPattern({4.0 / 1.3, 3.0 / 1.3});
    pen.setCosmetic(true);
    return pen;
}

// The fraction of 16 x 16 tiles with ink in either image whose ink (darkness summed) differs by
// more than a third: how dashes compare, which may start a little earlier or later along the line.
double tileInkDifference(const QImage &a, const QImage &b)
{
    constexpr int tile = 16;
    int inked = 0;
    int differing = 0;
    for (int ty = 0; ty < a.height(); ty += tile)
        for (int tx = 0; tx < a.width(); tx += tile) {
            double inkA = 0.0;
            double inkB = 0.0;
            for (int y = ty; y < std::min(ty + tile, a.height()); ++y)
                for (int x = tx; x < std::min(tx + tile, a.width()); ++x) {
                    inkA += 255 - qGray(a.pixel(x, y));
                    inkB += 255 - qGray(b.pixel(x, y));
                }
            if (std::max(inkA, inkB) < 255.0)
                continue; // less than a pixel's worth
            ++inked;
            differing += std::abs(inkA - inkB) > std::max(inkA, inkB) / 3.0;
        }
    return inked > 0 ? static_cast<double>(differing) / inked : 0.0;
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
    void placeEachKind_data();
    void placeEachKind();
    void shiftClickKeepsThePlaceTool();
    void dragMovesOneUndoStep();
    void dragHeadingHandleSetsHeading();
    void shiftDragHeadingHandleSetsSpeed();
    void fixedReceiverKeepsItsSpeed();
    void deleteKeyRemovesSelection();
    void deleteRefusesTheLastTransmitter();
    void selectionSyncsBothWays();
    void multiSelection();
    void contextMenuActions();
    void fitAllContainsEverything();
    void wheelZoomKeepsThePointUnderTheCursor();
    void arrowKeysAndMiddleDragPan();
    void runOverlays();
    void runOverlaysRebuildAfterThinning();
    void covarianceSigmaScalesTheEllipse();
    void rangeEllipsesPassThroughTheTarget();
    void renderMapDrawsPixels();
    void simplifiedTrackLooksLikeTheFullPath_data();
    void simplifiedTrackLooksLikeTheFullPath();
    void appendingMatchesDrawingAtOnce();
    void hugeEllipseIsClippedNotDropped();
    void markerSpriteMatchesTheVectorMarker();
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

void TestUiMap::placeEachKind_data()
{
    QTest::addColumn<int>("tool");
    QTest::addColumn<int>("kind");
    QTest::newRow("transmitter") << int(MapScene::Tool::PlaceTransmitter) << int(EntityKind::Transmitter);
    QTest::newRow("receiver") << int(MapScene::Tool::PlaceReceiver) << int(EntityKind::Receiver);
    QTest::newRow("target") << int(MapScene::Tool::PlaceTarget) << int(EntityKind::Target);
}

void TestUiMap::placeEachKind()
{
    QFETCH(int, tool);
    QFETCH(int, kind);
    MapFixture f;
    const auto entityKind = static_cast<EntityKind>(kind);
    const int before = f.document.count(entityKind);
    const Vec2 wantedM(23456.0, 31234.0);
    QSignalSpy toolSpy(f.scene.get(), &MapScene::toolChanged);
    f.scene->setTool(static_cast<MapScene::Tool>(tool));
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(wantedM));

    QCOMPARE(f.document.count(entityKind), before + 1);
    const EntityRef added{entityKind, before};
    const Vec2 placed = f.document.positionOf(added);
    QVERIFY2((placed - wantedM).cwiseAbs().maxCoeff() <= f.metresPerPixel(),
             qPrintable(QStringLiteral("placed at %1, %2").arg(placed.x()).arg(placed.y())));
    QCOMPARE(f.document.selection(), QList<EntityRef>{added});
    QVERIFY(f.scene->platformItem(added)->isSelected());
    QCOMPARE(f.scene->tool(), MapScene::Tool::Select); // one click, one entity
    QCOMPARE(toolSpy.size(), 2);

    f.document.undoStack()->undo();
    QCOMPARE(f.document.count(entityKind), before);
    QVERIFY(f.scene->platformItem(added) == nullptr);
}

void TestUiMap::shiftClickKeepsThePlaceTool()
{
    MapFixture f;
    f.scene->setTool(MapScene::Tool::PlaceTarget);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, Qt::ShiftModifier, f.viewportPoint(Vec2(30000.0, 30000.0)));
    QTest::mouseClick(f.viewport(), Qt::LeftButton, Qt::ShiftModifier, f.viewportPoint(Vec2(35000.0, 30000.0)));
    QCOMPARE(f.document.count(EntityKind::Target), 3);
    QCOMPARE(f.scene->tool(), MapScene::Tool::PlaceTarget);
    QTest::keyClick(f.view.get(), Qt::Key_Escape);
    QCOMPARE(f.scene->tool(), MapScene::Tool::Select);
}

void TestUiMap::dragMovesOneUndoStep()
{
    MapFixture f;
    QUndoStack *undo = f.document.undoStack();
    const int commands = undo->count();
    const Vec2 start = f.document.positionOf({EntityKind::Receiver, 0});
    const QPoint p0 = f.itemPoint(EntityKind::Receiver, 0);
    const QPoint delta(60, -40); // 60 px east, 40 px north
    QTest::mousePress(f.viewport(), Qt::LeftButton, {}, p0);
    for (int k = 1; k <= 4; ++k)
        QTest::mouseMove(f.viewport(), p0 + delta * k / 4);
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, {}, p0 + delta);

    const Vec2 moved = f.document.positionOf({EntityKind::Receiver, 0});
    const Vec2 expected = start + Vec2(60.0, 40.0) * f.metresPerPixel();
    QVERIFY2((moved - expected).norm() < 1.5 * f.metresPerPixel(),
             qPrintable(QStringLiteral("moved to %1, %2").arg(moved.x()).arg(moved.y())));
    QCOMPARE(undo->count(), commands + 1);
    QCOMPARE(f.item(EntityKind::Receiver, 0)->pos(), toScene(moved));
    // The other UAV did not move.
    QCOMPARE(f.document.positionOf({EntityKind::Receiver, 1}), Vec2(10000.0, 10000.0));

    undo->undo();
    QCOMPARE(f.document.positionOf({EntityKind::Receiver, 0}), start);

    // A second drag is a second undo step (the burst ended on release).
    undo->redo();
    QTest::mousePress(f.viewport(), Qt::LeftButton, {}, f.itemPoint(EntityKind::Receiver, 0));
    QTest::mouseMove(f.viewport(), f.itemPoint(EntityKind::Receiver, 0) + QPoint(20, 0));
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, {}, f.itemPoint(EntityKind::Receiver, 0));
    QCOMPARE(undo->count(), commands + 2);
}

void TestUiMap::dragHeadingHandleSetsHeading()
{
    MapFixture f;
    const EntityRef uav{EntityKind::Receiver, 0};
    QCOMPARE(f.document.scenario().receivers[0].headingDeg, 0.0);
    const double speed = f.document.scenario().receivers[0].speedMps;
    map::HeadingHandle *handle = f.item(EntityKind::Receiver, 0)->headingHandle();
    QVERIFY(handle);
    const QPoint centre = f.itemPoint(EntityKind::Receiver, 0);
    const QPoint tip = centre + handle->tipPosition().toPoint(); // items are in pixels
    const int commands = f.document.undoStack()->count();

    QTest::mousePress(f.viewport(), Qt::LeftButton, {}, tip);
    QTest::mouseMove(f.viewport(), centre + QPoint(40, -40));
    QTest::mouseMove(f.viewport(), centre + QPoint(0, -50)); // straight up: north
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, {}, centre + QPoint(0, -50));

    QCOMPARE(f.document.scenario().receivers[0].headingDeg, 90.0);
    QCOMPARE(f.document.scenario().receivers[0].speedMps, speed); // only Shift changes the speed
    QCOMPARE(f.document.positionOf(uav), Vec2(10000.0, 20000.0)); // the UAV did not move
    QCOMPARE(f.document.undoStack()->count(), commands + 1);
    QCOMPARE(f.item(EntityKind::Receiver, 0)->display().headingDeg, 90.0);
    // The handle now points north on screen.
    QVERIFY(std::abs(handle->tipPosition().x()) < 1e-9 && handle->tipPosition().y() < 0.0);

    f.document.undoStack()->undo();
    QCOMPARE(f.document.scenario().receivers[0].headingDeg, 0.0);
}

void TestUiMap::shiftDragHeadingHandleSetsSpeed()
{
    MapFixture f;
    map::HeadingHandle *handle = f.item(EntityKind::Target, 0)->headingHandle();
    const QPoint centre = f.itemPoint(EntityKind::Target, 0);
    const QPoint tip = centre + handle->tipPosition().toPoint();
    const int lengthPx = 70;
    QTest::mousePress(f.viewport(), Qt::LeftButton, Qt::ShiftModifier, tip);
    mouseMoveWith(f.viewport(), centre + QPoint(-lengthPx, 0), Qt::ShiftModifier); // west
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, Qt::ShiftModifier, centre + QPoint(-lengthPx, 0));
    const Target &target = f.document.scenario().targets[0];
    QCOMPARE(target.headingDeg, 180.0);
    QCOMPARE(target.speedMps, std::round(lengthPx / map::style::kHandlePxPerMps));
    QCOMPARE(handle->tipPosition().x(), -double(lengthPx));
}

void TestUiMap::fixedReceiverKeepsItsSpeed()
{
    MapFixture f;
    Scenario s = f.document.scenario();
    s.receivers[1].mobile = false;
    f.document.edit(s, QStringLiteral("fix"));
    const double speed = s.receivers[1].speedMps;
    map::HeadingHandle *handle = f.item(EntityKind::Receiver, 1)->headingHandle();
    const QPoint centre = f.itemPoint(EntityKind::Receiver, 1);
    QTest::mousePress(f.viewport(), Qt::LeftButton, {}, centre + handle->tipPosition().toPoint());
    QTest::mouseMove(f.viewport(), centre + QPoint(0, 30)); // south
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, {}, centre + QPoint(0, 30));
    QCOMPARE(f.document.scenario().receivers[1].headingDeg, -90.0);
    QCOMPARE(f.document.scenario().receivers[1].speedMps, speed); // drawn short, but not changed
}

void TestUiMap::deleteKeyRemovesSelection()
{
    MapFixture f;
    f.document.setSelection({{EntityKind::Receiver, 0}});
    QVERIFY(f.item(EntityKind::Receiver, 0)->isSelected());
    f.view->setFocus();
    QTest::keyClick(f.view.get(), Qt::Key_Delete);
    QCOMPARE(f.document.count(EntityKind::Receiver), 1);
    QCOMPARE(f.document.nameOf({EntityKind::Receiver, 0}), QStringLiteral("UAV 2"));
    QCOMPARE(itemsOfType<map::ReceiverItem>(f.scene.get()).size(), 1);
    QCOMPARE(f.item(EntityKind::Receiver, 0)->display().name, QStringLiteral("UAV 2"));
    QVERIFY(f.document.selection().isEmpty());
    QVERIFY(f.scene->selectedItems().isEmpty()); // the remaining item is not left selected

    f.document.undoStack()->undo();
    QCOMPARE(f.document.count(EntityKind::Receiver), 2);
    QCOMPARE(f.document.nameOf({EntityKind::Receiver, 0}), QStringLiteral("UAV 1"));
    QCOMPARE(f.item(EntityKind::Receiver, 0)->pos(), QPointF(10000.0, -20000.0));
}

void TestUiMap::deleteRefusesTheLastTransmitter()
{
    MapFixture f;
    QSignalSpy messages(f.scene.get(), &MapScene::statusMessage);
    f.document.setSelection({{EntityKind::Transmitter, 0}});
    QTest::keyClick(f.view.get(), Qt::Key_Delete);
    QCOMPARE(f.document.count(EntityKind::Transmitter), 1);
    QCOMPARE(messages.size(), 1);
}

void TestUiMap::selectionSyncsBothWays()
{
    MapFixture f;
    // Document to map.
    f.document.setSelection({{EntityKind::Receiver, 1}, {EntityKind::Target, 0}});
    QCOMPARE(f.scene->selectedItems().size(), 2);
    QVERIFY(f.item(EntityKind::Receiver, 1)->isSelected());
    QVERIFY(f.item(EntityKind::Target, 0)->isSelected());
    // Map to document: a click selects that item alone.
    QSignalSpy spy(&f.document, &ScenarioDocument::selectionChanged);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.itemPoint(EntityKind::Transmitter, 0));
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::Transmitter, 0}}));
    QVERIFY(spy.size() >= 1);
    // A click on empty space clears it.
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(40000.0, 5000.0)));
    QVERIFY(f.document.selection().isEmpty());
    QVERIFY(f.scene->selectedItems().isEmpty());
    // Undo of an addition prunes the document's selection, and the map follows.
    f.document.addEntity(EntityKind::Target, Vec2(1000.0, 1000.0));
    QCOMPARE(f.scene->selectedItems().size(), 1);
    f.document.undoStack()->undo();
    QVERIFY(f.scene->selectedItems().isEmpty());
}

void TestUiMap::multiSelection()
{
    MapFixture f;
    // Ctrl-click adds.
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.itemPoint(EntityKind::Receiver, 0));
    QTest::mouseClick(f.viewport(), Qt::LeftButton, Qt::ControlModifier, f.itemPoint(EntityKind::Receiver, 1));
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::Receiver, 0}, {EntityKind::Receiver, 1}}));
    // Ctrl-click again removes.
    QTest::mouseClick(f.viewport(), Qt::LeftButton, Qt::ControlModifier, f.itemPoint(EntityKind::Receiver, 1));
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::Receiver, 0}}));
    QTest::mouseClick(f.viewport(), Qt::LeftButton, Qt::ControlModifier, f.itemPoint(EntityKind::Receiver, 1));
    // A right-click on one of them keeps both for the context menu, which acts on both.
    QTest::mouseClick(f.viewport(), Qt::RightButton, {}, f.itemPoint(EntityKind::Receiver, 0));
    QCOMPARE(f.document.selection().size(), 2);
    std::unique_ptr<QMenu> menu(f.scene->createContextMenu(QPointF(), f.item(EntityKind::Receiver, 0)));
    QCOMPARE(menu->actions().value(0)->text(), QStringLiteral("Delete 2 items"));

    // Dragging one of the selected items moves both, as one undo step.
    const int commands = f.document.undoStack()->count();
    const QPoint p0 = f.itemPoint(EntityKind::Receiver, 1);
    QTest::mousePress(f.viewport(), Qt::LeftButton, {}, p0);
    QTest::mouseMove(f.viewport(), p0 + QPoint(15, 0));
    QTest::mouseMove(f.viewport(), p0 + QPoint(30, 0));
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, {}, p0 + QPoint(30, 0));
    QCOMPARE(f.document.undoStack()->count(), commands + 1);
    const double dx = 30.0 * f.metresPerPixel();
    QVERIFY(std::abs(f.document.positionOf({EntityKind::Receiver, 0}).x() - (10000.0 + dx)) < f.metresPerPixel());
    QVERIFY(std::abs(f.document.positionOf({EntityKind::Receiver, 1}).x() - (10000.0 + dx)) < f.metresPerPixel());
    QCOMPARE(f.document.selection().size(), 2);

    // Shift + drag on empty space: a rubber band around the UAVs and the base (not the target).
    const QPoint corner1 = f.viewportPoint(Vec2(-5000.0, 30000.0));
    const QPoint corner2 = f.viewportPoint(Vec2(20000.0, -5000.0));
    QTest::mousePress(f.viewport(), Qt::LeftButton, Qt::ShiftModifier, corner1);
    QTest::mouseMove(f.viewport(), (corner1 + corner2) / 2);
    QTest::mouseMove(f.viewport(), corner2);
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, Qt::ShiftModifier, corner2);
    QCOMPARE(f.document.selection(),
             (QList<EntityRef>{{EntityKind::Transmitter, 0}, {EntityKind::Receiver, 0}, {EntityKind::Receiver, 1}}));
    QCOMPARE(f.view->dragMode(), QGraphicsView::ScrollHandDrag); // back to panning

    // Delete removes all three? Refused (the last transmitter), nothing removed.
    QTest::keyClick(f.view.get(), Qt::Key_Delete);
    QCOMPARE(f.document.count(EntityKind::Receiver), 2);
}

void TestUiMap::contextMenuActions()
{
    MapFixture f;
    auto find = [](QMenu *menu, const QString &prefix) -> QAction * {
        QList<QAction *> all = menu->actions();
        for (QAction *a : menu->actions())
            if (a->menu())
                all += a->menu()->actions();
        for (QAction *a : all)
            if (a->text().startsWith(prefix))
                return a;
        return nullptr;
    };
    // On a UAV: heading presets, then Delete.
    std::unique_ptr<QMenu> menu(f.scene->createContextMenu(QPointF(), f.item(EntityKind::Receiver, 1)));
    QAction *north = find(menu.get(), QStringLiteral("North"));
    QVERIFY(north);
    north->trigger();
    QCOMPARE(f.document.scenario().receivers[1].headingDeg, 90.0);
    QAction *remove = find(menu.get(), QStringLiteral("Delete"));
    QVERIFY(remove);
    QCOMPARE(remove->text(), QStringLiteral("Delete UAV 2"));
    remove->trigger();
    QCOMPARE(f.document.count(EntityKind::Receiver), 1);
    // A transmitter has no heading.
    menu.reset(f.scene->createContextMenu(QPointF(), f.item(EntityKind::Transmitter, 0)));
    QVERIFY(!find(menu.get(), QStringLiteral("North")));
    // On empty space: add here, fit all.
    const Vec2 here(-7000.0, 12000.0);
    menu.reset(f.scene->createContextMenu(toScene(here), nullptr));
    QAction *add = find(menu.get(), QStringLiteral("Add UAV here"));
    QVERIFY(add);
    add->trigger();
    QCOMPARE(f.document.count(EntityKind::Receiver), 2);
    QVERIFY((f.document.positionOf({EntityKind::Receiver, 1}) - here).norm() < 1.0);
    QSignalSpy fit(f.scene.get(), &MapScene::fitAllRequested);
    QAction *fitAll = find(menu.get(), QStringLiteral("Fit all"));
    QVERIFY(fitAll);
    fitAll->trigger();
    QCOMPARE(fit.size(), 1);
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


void TestUiMap::simplifiedTrackLooksLikeTheFullPath_data()
{
    QTest::addColumn<QString>("shape");
    QTest::addColumn<double>("pixelsPerMetre");
    QTest::addColumn<bool>("dashed");
    for (const char *shape : {"spiral", "random walk", "zigzag"})
        for (double ppm : {1.0 / 2000.0, 1.0 / 100.0, 0.2})
            for (bool dashed : {false, true})
                QTest::addRow("%s, %g px/m%s", shape, ppm, dashed ? ", dashed" : "")
                    << QString::fromLatin1(shape) << ppm << dashed;
}

void TestUiMap::simplifiedTrackLooksLikeTheFullPath()
{
    // 8192 points (RunHistory::kMaxPoints) of a track: a widening spiral (a UAV circling), a
    // random walk (a jittery estimate) and a zigzag of sharp turns. Zoomed out, in and far in
    // (most of the track off the image): the simplified, clipped drawing is the full one to the eye.
    QFETCH(QString, shape);
    QFETCH(double, pixelsPerMetre);
    QFETCH(bool, dashed);
    QRandomGenerator random(7);
    std::vector<Vec2> points;
    Vec2 walk(0.0, 0.0);
    for (int k = 0; k < RunHistory::kMaxPoints; ++k) {
        const double t = k / 8192.0;
        if (shape == QLatin1String("spiral"))
            points.emplace_back((2000.0 + 60000.0 * t) * std::cos(60.0 * t), (2000.0 + 60000.0 * t) * std::sin(60.0 * t));
        else if (shape == QLatin1String("random walk"))
            points.push_back(walk += Vec2(random.bounded(40.0) - 15.0, random.bounded(40.0) - 20.0));
        else
            points.emplace_back(10.0 * k, (k / 64) % 2 ? 3000.0 * (k % 64) / 64.0 : 3000.0 * (1.0 - (k % 64) / 64.0));
    }
    map::TrackPathItem item(map::TrackPathItem::Role::TrueTrack, 0);
    const QPen pen = trackPen(dashed ? Qt::CustomDashLine : Qt::SolidLine);
    item.setBasePen(pen);
    item.appendFrom(points);
    const QSize size(480, 360);
    const QPointF centre = toScene(points[points.size() / 2]);
    const QTransform world = QTransform::fromTranslate(-centre.x(), -centre.y())
        * QTransform::fromScale(pixelsPerMetre, pixelsPerMetre) * QTransform::fromTranslate(240.3, 180.6);

    const QImage reference = drawReference(item.path(), pen, Qt::NoBrush, world, size);
    const QImage drawn = drawItem(item, world, size);
    if (qEnvironmentVariableIsSet("MSTS_MAP_SHOT")) {
        const QString name = QStringLiteral("%1-track-%2").arg(qEnvironmentVariable("MSTS_MAP_SHOT"),
                                                               QString::fromLatin1(QTest::currentDataTag()).replace(QRegularExpression(QStringLiteral("[^a-z0-9.]+")), QStringLiteral("_")));
        reference.save(name + QStringLiteral("-reference.png"));
        drawn.save(name + QStringLiteral("-drawn.png"));
    }
    const ImageDifference d = compareImages(reference, drawn, 96);
    QVERIFY2(d.drawn > 30, qPrintable(QString::number(d.drawn)));
    if (dashed) { // the dashes fall a little earlier or later along the line: compare the ink
        const double tiles = tileInkDifference(reference, drawn);
        QVERIFY2(tiles <= 0.1, qPrintable(QStringLiteral("%1 of the tiles differ").arg(tiles)));
    } else {
        QVERIFY2(d.differing <= 0.02 * d.drawn,
                 qPrintable(QStringLiteral("%1 of %2 pixels differ").arg(d.differing).arg(d.drawn)));
    }
    QVERIFY(item.simplifiedVertexCount() > 1);
    if (shape == QLatin1String("spiral") && pixelsPerMetre < 0.01)
        QVERIFY2(item.simplifiedVertexCount() < RunHistory::kMaxPoints / 4, qPrintable(QString::number(item.simplifiedVertexCount())));
}

void TestUiMap::appendingMatchesDrawingAtOnce()
{
    // Frame by frame, the cache is extended; the result is the one of all the points at once.
    std::vector<Vec2> points;
    for (int k = 0; k < 3000; ++k)
        points.emplace_back(50.0 * k * std::cos(k / 300.0), 50.0 * k * std::sin(k / 200.0));
    const QTransform world = QTransform::fromScale(1.0 / 400.0, 1.0 / 400.0) * QTransform::fromTranslate(200.5, 150.5);
    const QSize size(400, 300);
    map::TrackPathItem atOnce(map::TrackPathItem::Role::ReceiverTrack, 0);
    atOnce.setBasePen(trackPen());
    atOnce.appendFrom(points);
    const QImage once = drawItem(atOnce, world, size);

    map::TrackPathItem growing(map::TrackPathItem::Role::ReceiverTrack, 0);
    growing.setBasePen(trackPen());
    std::vector<Vec2> part;
    for (const Vec2 &p : points) {
        part.push_back(p);
        if (part.size() % 97 == 0) {
            growing.appendFrom(part);
            drawItem(growing, world, size);
        }
    }
    growing.appendFrom(part);
    QCOMPARE(drawItem(growing, world, size), once);
    QCOMPARE(growing.simplifiedVertexCount(), atOnce.simplifiedVertexCount());
    // A pan (translation only) keeps the cache; a zoom recomputes it.
    drawItem(growing, world * QTransform::fromTranslate(-37.0, 12.0), size);
    QCOMPARE(growing.simplifiedVertexCount(), atOnce.simplifiedVertexCount());
    drawItem(growing, world * QTransform::fromScale(8.0, 8.0), size);
    QVERIFY(growing.simplifiedVertexCount() > atOnce.simplifiedVertexCount());
}

void TestUiMap::hugeEllipseIsClippedNotDropped()
{
    // A diverged filter's 3-sigma ellipse, thousands of km across, seen at 100 m per pixel: only its
    // visible part is filled and stroked, and it looks as the whole one does.
    map::CovarianceEllipseItem ellipse(0);
    QPen edge(QColor(200, 40, 40, 190), 1.2, Qt::SolidLine, Qt::FlatCap, Qt::BevelJoin);
    edge.setCosmetic(true);
    ellipse.setBasePen(edge);
    ellipse.setBrush(QColor(200, 40, 40, 38));
    ellipse.setEllipse(Vec2(0.0, 0.0), Vec2(1e12, 4e11).asDiagonal(), 3.0);
    const QSize size(400, 300);
    // The image straddles the ellipse's east end (at 3e6 m): part of it inside, part outside.
    const QTransform world = QTransform::fromTranslate(-3.0e6, 0.0) * QTransform::fromScale(0.01, 0.01)
        * QTransform::fromTranslate(200.0, 150.0);
    QElapsedTimer clock;
    clock.start();
    const QImage drawn = drawItem(ellipse, world, size);
    const qint64 ms = clock.elapsed();
    const QImage reference = drawReference(ellipse.path(), ellipse.pen(), ellipse.brush(), world, size);
    const ImageDifference d = compareImages(reference, drawn, 24);
    QVERIFY2(d.drawn > size.width() * size.height() / 4, qPrintable(QString::number(d.drawn)));
    QVERIFY2(d.differing <= d.drawn / 200, qPrintable(QStringLiteral("%1 of %2 pixels differ").arg(d.differing).arg(d.drawn)));
    QVERIFY2(ms < 50, qPrintable(QString::number(ms)));
}

void TestUiMap::markerSpriteMatchesTheVectorMarker()
{
    // On screen a marker is blitted from a sprite; at any other scale (export) it is drawn as
    // vectors. At the same place the two agree.
    const QSize size(40, 40);
    for (auto shape : {map::MarkerItem::Shape::Dot, map::MarkerItem::Shape::SmallDot, map::MarkerItem::Shape::Cross,
                       map::MarkerItem::Shape::Ring}) {
        map::MarkerItem marker(shape, QColor(30, 110, 200));
        const QImage sprite = drawItem(marker, QTransform::fromTranslate(20.0, 20.0), size);
        // A scale of 1 + 1e-9 is not a translation: the vector path, at the same pixels.
        const QImage vector = drawItem(marker, QTransform::fromScale(1.0 + 1e-9, 1.0 + 1e-9) * QTransform::fromTranslate(20.0, 20.0), size);
        const ImageDifference d = compareImages(sprite, vector, 8);
        QVERIFY(d.drawn > 20);
        QCOMPARE(d.differing, 0);
    }
}

QTEST_MAIN(TestUiMap)
#include "tst_ui_map.moc"
