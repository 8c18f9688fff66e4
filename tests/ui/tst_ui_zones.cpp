// The airspace in the app (issue 11): drawing no-fly zones and the keep-in area on the map with
// simulated mouse and keys, dragging zones, vertices and radii, deleting, undo and redo; the zones
// in the scenario tree and in the property editor; the zones in an exported map. Every outcome is
// read from the document's Scenario, and expected positions from the view's pixel -> plane
// mapping. Runs offscreen.
#include "ZoneTestSupport.h"
#include "MainWindow.h"
#include "MapTestSupport.h"
#include "MatrixCompare.h"

#include "ScenarioDocument.h"
#include "map/MapCoordinates.h"
#include "map/MapScene.h"
#include "map/MapStyle.h"
#include "map/MapView.h"
#include "map/ZoneDrawing.h"
#include "map/ZoneItems.h"
#include "panels/PropertyEditor.h"
#include "panels/ScenarioTreePanel.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QImage>
#include <QMenu>
#include <QPainter>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>
#include <QToolBar>
#include <QToolButton>
#include <QTreeWidget>

#include <cmath>

using namespace msts;
using namespace msts::ui;
using msts::test::MapFixture;
using msts::test::circleZone;
using msts::test::polygonZone;

namespace {

// The plane point (East-North metres) under a viewport pixel: what a click there means.
Vec2 planeAt(const MapFixture &f, const QPoint &pixel) { return map::toEastNorth(f.view->mapToScene(pixel)); }

// The plane displacement of a drag by `pixels`: east and north per pixel.
Vec2 planeDelta(const MapFixture &f, const QPoint &from, const QPoint &pixels)
{
    return planeAt(f, from + pixels) - planeAt(f, from);
}

// A press, moves in `steps` and a release: a drag as a user makes it.
void drag(QWidget *viewport, const QPoint &from, const QPoint &by, int steps = 4)
{
    QTest::mousePress(viewport, Qt::LeftButton, {}, from);
    for (int k = 1; k <= steps; ++k)
        QTest::mouseMove(viewport, from + by * k / steps);
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, from + by);
}

// The paper scenario with a no-fly circle at (30, 30) km, a no-fly square east of it and a
// keep-in area round everything, clear of every UAV.
Scenario scenarioWithZones()
{
    Scenario s = test::paperScenario();
    s.airspace.noFly = {
        circleZone("No-fly 1", {30000.0, 30000.0}, 4000.0),
        polygonZone("No-fly 2", {{38000.0, 20000.0}, {46000.0, 20000.0}, {46000.0, 28000.0}, {38000.0, 28000.0}})};
    s.airspace.keepIn = circleZone("Keep-in", {10000.0, 25000.0}, 40000.0); // its east edge in view
    return s;
}

} // namespace

class TestUiZones : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); } // no user settings read or written
    void circleToolMakesTheDraggedCircle();
    void polygonToolCloses_data();
    void polygonToolCloses();
    void polygonNeedsThreeVertices();
    void escapeCancelsTheZoneBeingDrawn();
    void backspaceForgetsTheLastVertex();
    void keepInToolReplacesTheKeepInArea();
    void draggingAZoneMovesItByTheDragsPlaneDelta();
    void draggingAVertexMovesThatVertexAlone();
    void draggingTheRadiusHandleSetsTheRadius();
    void deleteKeyRemovesTheSelectedZone();
    void zonesLieUnderThePlatforms();
    void zoneOverAUavIsRefusedInWords();
    void treeListsTheZonesAndSelectsThemOnTheMap();
    void propertiesEditTheRadius();
    void propertiesEditAVertexAndAddOne();
    void exportedMapShowsTheZones();
    void drawnZonesSurviveSaveAndLoad();
    void zoneToolsShareOneToolbarButton();
};

void TestUiZones::circleToolMakesTheDraggedCircle()
{
    MapFixture f;
    const Scenario before = f.document.scenario();
    const int commands = f.document.undoStack()->count();
    const QPoint centre = f.viewportPoint(Vec2(30000.0, 30000.0));
    const QPoint edge(50, 0);
    f.scene->setTool(MapScene::Tool::DrawNoFlyCircle);
    drag(f.viewport(), centre, edge);

    const Airspace &a = f.document.scenario().airspace;
    QCOMPARE(int(a.noFly.size()), 1);
    QVERIFY(a.noFly[0].circle);
    QCOMPARE(a.noFly[0].name, std::string("No-fly 1"));
    const double mpp = f.metresPerPixel();
    MSTS_COMPARE_MATRIX(a.noFly[0].circle->centreM, planeAt(f, centre), 0.0, mpp);
    QCOMPARE(a.noFly[0].circle->radiusM, std::round(planeDelta(f, centre, edge).norm() / 100.0) * 100.0);
    QVERIFY2(std::abs(a.noFly[0].circle->radiusM - 50 * mpp) <= mpp,
             qPrintable(QStringLiteral("radius %1 m, 50 px = %2 m").arg(a.noFly[0].circle->radiusM).arg(50 * mpp)));
    QCOMPARE(f.document.undoStack()->count(), commands + 1);
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Add no-fly zone"));
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::NoFlyZone, 0}}));
    QVERIFY(f.scene->zoneItem({EntityKind::NoFlyZone, 0})->isSelected());
    QCOMPARE(f.scene->tool(), MapScene::Tool::Select);

    const Scenario after = f.document.scenario();
    f.document.undoStack()->undo();
    QVERIFY(f.document.scenario() == before);
    QVERIFY(f.scene->zoneItem({EntityKind::NoFlyZone, 0}) == nullptr);
    f.document.undoStack()->redo();
    QVERIFY(f.document.scenario() == after);
    QCOMPARE(f.scene->zoneItems().size(), std::size_t(1));
}

void TestUiZones::polygonToolCloses_data()
{
    QTest::addColumn<bool>("doubleClick");
    QTest::newRow("Enter") << false;
    QTest::newRow("double-click") << true;
}

void TestUiZones::polygonToolCloses()
{
    QFETCH(bool, doubleClick);
    MapFixture f;
    const int commands = f.document.undoStack()->count();
    const QList<QPoint> clicks{f.viewportPoint(Vec2(25000.0, 30000.0)), f.viewportPoint(Vec2(35000.0, 30000.0)),
                               f.viewportPoint(Vec2(35000.0, 38000.0)), f.viewportPoint(Vec2(27000.0, 40000.0))};
    f.scene->setTool(MapScene::Tool::DrawNoFlyPolygon);
    for (int i = 0; i < clicks.size(); ++i) {
        // A double-click is a click and then the double-click event, at the same place: one vertex.
        QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, clicks[i]);
        if (doubleClick && i == clicks.size() - 1)
            QTest::mouseDClick(f.viewport(), Qt::LeftButton, {}, clicks[i]);
        // The rubber band follows the cursor between clicks; it adds no vertex.
        QTest::mouseMove(f.viewport(), clicks[i] + QPoint(7, 9));
    }
    if (!doubleClick) {
        QCOMPARE(f.document.scenario().airspace.noFly.size(), std::size_t(0)); // open until closed
        QCOMPARE(f.scene->zoneDrawing().vertexCount(), 4);
        QTest::keyClick(f.view.get(), Qt::Key_Return);
    }

    const Airspace &a = f.document.scenario().airspace;
    QCOMPARE(int(a.noFly.size()), 1);
    QVERIFY(!a.noFly[0].circle);
    QCOMPARE(int(a.noFly[0].polygonM.size()), clicks.size());
    for (int i = 0; i < clicks.size(); ++i)
        MSTS_COMPARE_MATRIX(a.noFly[0].polygonM[std::size_t(i)], planeAt(f, clicks[i]), 0.0, f.metresPerPixel());
    QCOMPARE(f.document.undoStack()->count(), commands + 1);
    QVERIFY(!f.scene->isDrawingZone());
    QCOMPARE(f.scene->tool(), MapScene::Tool::Select);
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::NoFlyZone, 0}}));

    f.document.undoStack()->undo();
    QVERIFY(f.document.scenario().airspace.noFly.empty());
}

void TestUiZones::polygonNeedsThreeVertices()
{
    MapFixture f;
    QSignalSpy messages(f.scene.get(), &MapScene::statusMessage);
    f.scene->setTool(MapScene::Tool::DrawNoFlyPolygon);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(25000.0, 30000.0)));
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(35000.0, 30000.0)));
    QTest::keyClick(f.view.get(), Qt::Key_Return);
    QVERIFY(f.document.scenario().airspace.noFly.empty());
    QVERIFY(f.scene->isDrawingZone()); // still drawing: one more vertex closes it
    QVERIFY(!messages.isEmpty());
    QVERIFY2(messages.last().first().toString().contains(QStringLiteral("3 vertices")),
             qPrintable(messages.last().first().toString()));
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(30000.0, 38000.0)));
    QTest::keyClick(f.view.get(), Qt::Key_Return);
    QCOMPARE(f.document.scenario().airspace.noFly.size(), std::size_t(1));
}

void TestUiZones::escapeCancelsTheZoneBeingDrawn()
{
    MapFixture f;
    const Scenario before = f.document.scenario();
    const int commands = f.document.undoStack()->count();
    f.scene->setTool(MapScene::Tool::DrawKeepInPolygon);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(25000.0, 30000.0)));
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(35000.0, 30000.0)));
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(35000.0, 38000.0)));
    QVERIFY(f.scene->isDrawingZone());
    QTest::keyClick(f.view.get(), Qt::Key_Escape);
    QVERIFY(!f.scene->isDrawingZone());
    QCOMPARE(f.scene->tool(), MapScene::Tool::Select);
    QVERIFY(f.document.scenario() == before);
    QCOMPARE(f.document.undoStack()->count(), commands);
    // A circle pressed and then cancelled by another tool leaves nothing either.
    f.scene->setTool(MapScene::Tool::DrawNoFlyCircle);
    QTest::mousePress(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(30000.0, 30000.0)));
    QTest::mouseMove(f.viewport(), f.viewportPoint(Vec2(34000.0, 30000.0)));
    f.scene->setTool(MapScene::Tool::Select);
    QTest::mouseRelease(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(34000.0, 30000.0)));
    QVERIFY(f.document.scenario() == before);
}

void TestUiZones::backspaceForgetsTheLastVertex()
{
    MapFixture f;
    const QList<QPoint> clicks{f.viewportPoint(Vec2(25000.0, 30000.0)), f.viewportPoint(Vec2(35000.0, 30000.0)),
                               f.viewportPoint(Vec2(60000.0, 55000.0)), f.viewportPoint(Vec2(30000.0, 38000.0))};
    f.scene->setTool(MapScene::Tool::DrawNoFlyPolygon);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, clicks[0]);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, clicks[1]);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, clicks[2]); // a slip
    QTest::keyClick(f.view.get(), Qt::Key_Backspace);
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, clicks[3]);
    QTest::keyClick(f.view.get(), Qt::Key_Enter);
    const std::vector<Vec2> &v = f.document.scenario().airspace.noFly.at(0).polygonM;
    QCOMPARE(int(v.size()), 3);
    MSTS_COMPARE_MATRIX(v[2], planeAt(f, clicks[3]), 0.0, f.metresPerPixel());
    QCOMPARE(f.document.count(EntityKind::Receiver), 2); // Backspace deleted nothing else
}

void TestUiZones::keepInToolReplacesTheKeepInArea()
{
    MapFixture f;
    f.scene->setTool(MapScene::Tool::DrawKeepInCircle);
    drag(f.viewport(), f.viewportPoint(Vec2(10000.0, 25000.0)), QPoint(300, 0));
    QVERIFY(f.document.scenario().airspace.keepIn);
    const Scenario first = f.document.scenario();
    QCOMPARE(first.airspace.keepIn->name, std::string("Keep-in"));
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Add keep-in area"));

    QSignalSpy messages(f.scene.get(), &MapScene::statusMessage);
    f.scene->setTool(MapScene::Tool::DrawKeepInCircle);
    const QPoint centre = f.viewportPoint(Vec2(12000.0, 26000.0));
    drag(f.viewport(), centre, QPoint(320, 0));
    const Airspace &a = f.document.scenario().airspace;
    QVERIFY(a.keepIn);
    QCOMPARE(a.keepIn->name, std::string("Keep-in")); // the one keep-in area, replaced
    MSTS_COMPARE_MATRIX(a.keepIn->circle->centreM, planeAt(f, centre), 0.0, f.metresPerPixel());
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Replace keep-in area"));
    QVERIFY(!messages.isEmpty());
    QVERIFY(messages.last().first().toString().contains(QStringLiteral("replaced")));
    QCOMPARE(f.scene->zoneItems().size(), std::size_t(1));

    f.document.undoStack()->undo(); // one step back to the first
    QVERIFY(f.document.scenario() == first);
}

void TestUiZones::draggingAZoneMovesItByTheDragsPlaneDelta()
{
    MapFixture f;
    f.document.reset(scenarioWithZones());
    const Scenario before = f.document.scenario();
    const int commands = f.document.undoStack()->count();
    const QPoint by(60, -40); // 60 px east, 40 px north

    const QPoint circle = f.viewportPoint(Vec2(30000.0, 30000.0));
    drag(f.viewport(), circle, by);
    const Vec2 delta = planeDelta(f, circle, by);
    MSTS_COMPARE_MATRIX(f.document.scenario().airspace.noFly[0].circle->centreM,
                        before.airspace.noFly[0].circle->centreM + delta, 0.0, 1e-6);
    QCOMPARE(f.document.scenario().airspace.noFly[0].circle->radiusM, 4000.0);
    QVERIFY(f.document.scenario().airspace.noFly[1] == before.airspace.noFly[1]);
    QCOMPARE(f.document.undoStack()->count(), commands + 1);
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Move No-fly 1"));

    // A polygon moves every vertex by the same delta.
    const QPoint square = f.viewportPoint(Vec2(42000.0, 24000.0));
    drag(f.viewport(), square, by);
    const std::vector<Vec2> &moved = f.document.scenario().airspace.noFly[1].polygonM;
    for (std::size_t i = 0; i < moved.size(); ++i)
        MSTS_COMPARE_MATRIX(moved[i], before.airspace.noFly[1].polygonM[i] + planeDelta(f, square, by), 0.0, 1e-6);
    QCOMPARE(f.document.undoStack()->count(), commands + 2);

    f.document.undoStack()->undo();
    f.document.undoStack()->undo();
    QVERIFY(f.document.scenario() == before);
    QCOMPARE(f.scene->zoneItem({EntityKind::NoFlyZone, 0})->zone(), before.airspace.noFly[0]);
}

void TestUiZones::draggingAVertexMovesThatVertexAlone()
{
    MapFixture f;
    f.document.reset(scenarioWithZones());
    const Scenario before = f.document.scenario();
    f.document.setSelection({{EntityKind::NoFlyZone, 1}});
    map::ZoneItem *item = f.scene->zoneItem({EntityKind::NoFlyZone, 1});
    QCOMPARE(item->handles().size(), std::size_t(4));
    QVERIFY(item->handles()[2]->isVisible()); // shown on the selected zone
    QVERIFY(!f.scene->zoneItem({EntityKind::NoFlyZone, 0})->handles()[0]->isVisible());
    const QPoint vertex = f.view->mapFromScene(item->handles()[2]->scenePos());
    QCOMPARE(vertex, f.viewportPoint(Vec2(46000.0, 28000.0)));
    const QPoint by(30, -20);
    const int commands = f.document.undoStack()->count();
    drag(f.viewport(), vertex, by);

    std::vector<Vec2> expected = before.airspace.noFly[1].polygonM;
    expected[2] += planeDelta(f, vertex, by);
    const std::vector<Vec2> &v = f.document.scenario().airspace.noFly[1].polygonM;
    QCOMPARE(v.size(), expected.size());
    for (std::size_t i = 0; i < v.size(); ++i)
        MSTS_COMPARE_MATRIX(v[i], expected[i], 0.0, 1e-6);
    QCOMPARE(f.document.undoStack()->count(), commands + 1);
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Reshape No-fly 2"));
    f.document.undoStack()->undo();
    QVERIFY(f.document.scenario() == before);
}

void TestUiZones::draggingTheRadiusHandleSetsTheRadius()
{
    MapFixture f;
    f.document.reset(scenarioWithZones());
    const Scenario before = f.document.scenario();
    f.document.setSelection({{EntityKind::NoFlyZone, 0}});
    map::ZoneItem *item = f.scene->zoneItem({EntityKind::NoFlyZone, 0});
    QCOMPARE(item->handles().size(), std::size_t(1));
    const QPoint knob = f.view->mapFromScene(item->handles()[0]->scenePos());
    QCOMPARE(knob, f.viewportPoint(Vec2(34000.0, 30000.0))); // on the circle, due east
    const QPoint by(40, 0);
    drag(f.viewport(), knob, by);
    const ZoneCircle &c = *f.document.scenario().airspace.noFly[0].circle;
    QCOMPARE(c.centreM, before.airspace.noFly[0].circle->centreM);
    const Vec2 knobM = Vec2(34000.0, 30000.0) + planeDelta(f, knob, by);
    QCOMPARE(c.radiusM, (knobM - c.centreM).norm());
    f.document.undoStack()->undo();
    QVERIFY(f.document.scenario() == before);
    f.document.undoStack()->redo();
    QCOMPARE(f.document.scenario().airspace.noFly[0].circle->radiusM, (knobM - c.centreM).norm());
}

void TestUiZones::deleteKeyRemovesTheSelectedZone()
{
    MapFixture f;
    f.document.reset(scenarioWithZones());
    const Scenario before = f.document.scenario();
    // A click inside the circle selects it (a click inside the keep-in area would not: only its
    // outline takes clicks).
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(30500.0, 29000.0)));
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::NoFlyZone, 0}}));
    QTest::keyClick(f.view.get(), Qt::Key_Delete);
    const Airspace &a = f.document.scenario().airspace;
    QCOMPARE(int(a.noFly.size()), 1);
    QCOMPARE(a.noFly[0].name, std::string("No-fly 2"));
    QVERIFY(a.keepIn);
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Delete No-fly 1"));
    QCOMPARE(f.scene->zoneItems().size(), std::size_t(2));
    QCOMPARE(f.scene->zoneItem({EntityKind::NoFlyZone, 0})->zone().name, std::string("No-fly 2"));

    // The keep-in area, selected from its outline.
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(10000.0, 25000.0)));
    QVERIFY(f.document.selection().isEmpty());
    QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(Vec2(50000.0 - 150.0, 25000.0)));
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::KeepIn, 0}}));
    QTest::keyClick(f.view.get(), Qt::Key_Delete);
    QVERIFY(!f.document.scenario().airspace.keepIn);

    f.document.undoStack()->undo();
    f.document.undoStack()->undo();
    QVERIFY(f.document.scenario() == before);
    QCOMPARE(f.scene->zoneItems().size(), std::size_t(3));
}

void TestUiZones::zonesLieUnderThePlatforms()
{
    MapFixture f;
    f.document.reset(scenarioWithZones());
    for (const map::ZoneItem *zone : f.scene->zoneItems())
        for (const map::PlatformItem *platform : f.scene->platformItems())
            QVERIFY(zone->zValue() < platform->zValue());
    QVERIFY(map::zorder::SelectedZone < map::zorder::RangeEllipse); // and under the run's tracks
    QVERIFY(map::zorder::SelectedZone < map::zorder::Track);
}

void TestUiZones::zoneOverAUavIsRefusedInWords()
{
    Scenario covered = test::paperScenario();
    covered.airspace.noFly = {circleZone("No-fly 1", {10000.0, 20000.0}, 3000.0)};
    if (validateScenario(covered, policyNames()).empty())
        QSKIP("the core does not validate the airspace yet: a no-fly zone over a UAV's start is accepted");
    MapFixture f;
    const Scenario before = f.document.scenario();
    QSignalSpy messages(f.scene.get(), &MapScene::statusMessage);
    f.scene->setTool(MapScene::Tool::DrawNoFlyCircle);
    drag(f.viewport(), f.viewportPoint(Vec2(10000.0, 20000.0)), QPoint(30, 0));
    QVERIFY(f.document.scenario() == before);
    QVERIFY(!messages.isEmpty());
    const QString said = messages.last().first().toString();
    QVERIFY2(said.contains(QStringLiteral("not applied")) && said.contains(QStringLiteral("UAV 1")), qPrintable(said));

    QCOMPARE(f.scene->tool(), MapScene::Tool::DrawNoFlyCircle); // to draw it again elsewhere

    // A zone dragged onto a UAV stops short of it: each refused step is retried, none applied.
    f.scene->setTool(MapScene::Tool::Select);
    f.document.reset(scenarioWithZones());
    const Vec2 start = f.document.scenario().airspace.noFly[0].circle->centreM;
    const QPoint from = f.viewportPoint(start);
    drag(f.viewport(), from, f.viewportPoint(Vec2(10000.0, 20000.0)) - from, 20);
    const Vec2 stopped = f.document.scenario().airspace.noFly[0].circle->centreM;
    QVERIFY2(stopped != start, "the drag moved the zone part of the way");
    QVERIFY2((stopped - Vec2(10000.0, 20000.0)).norm() > 4000.0,
             qPrintable(QStringLiteral("stopped at %1, %2").arg(stopped.x()).arg(stopped.y())));
    QVERIFY(validateScenario(f.document.scenario(), policyNames()).empty());
    QCOMPARE(f.document.undoStack()->count(), 1);
}

void TestUiZones::treeListsTheZonesAndSelectsThemOnTheMap()
{
    MapFixture f;
    ScenarioTreePanel panel(&f.document);
    auto *tree = panel.findChild<QTreeWidget *>(QStringLiteral("scenarioTree"));
    QVERIFY(tree);
    QTreeWidgetItem *airspace = tree->topLevelItem(3);
    QCOMPARE(airspace->text(0), QStringLiteral("Airspace (0)"));
    QVERIFY(!(airspace->child(0)->flags() & Qt::ItemIsSelectable)); // the hint, not a zone

    f.document.reset(scenarioWithZones());
    QCOMPARE(airspace->text(0), QStringLiteral("Airspace (3)"));
    QCOMPARE(airspace->childCount(), 3);
    QCOMPARE(airspace->child(0)->text(0), QStringLiteral("No-fly 1"));
    QCOMPARE(airspace->child(1)->text(0), QStringLiteral("No-fly 2"));
    QCOMPARE(airspace->child(2)->text(0), QStringLiteral("Keep-in"));

    airspace->child(1)->setSelected(true);
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::NoFlyZone, 1}}));
    QVERIFY(f.scene->zoneItem({EntityKind::NoFlyZone, 1})->isSelected());
    QVERIFY(!f.scene->zoneItem({EntityKind::NoFlyZone, 0})->isSelected());
    airspace->child(2)->setSelected(true);
    QCOMPARE(f.document.selection(), (QList<EntityRef>{{EntityKind::NoFlyZone, 1}, {EntityKind::KeepIn, 0}}));
    QVERIFY(f.scene->zoneItem({EntityKind::KeepIn, 0})->isSelected());

    // And back: a zone drawn on the map is listed and selected in the tree.
    tree->clearSelection();
    f.scene->setTool(MapScene::Tool::DrawNoFlyCircle);
    drag(f.viewport(), f.viewportPoint(Vec2(-20000.0, 30000.0)), QPoint(20, 0));
    QCOMPARE(airspace->childCount(), 4);
    QCOMPARE(airspace->child(2)->text(0), QStringLiteral("No-fly 3"));
    QVERIFY(airspace->child(2)->isSelected());
}

void TestUiZones::propertiesEditTheRadius()
{
    ScenarioDocument document;
    document.reset(scenarioWithZones());
    PropertyEditor editor(&document);
    editor.show();
    document.setSelection({{EntityKind::NoFlyZone, 0}});
    auto *radius = editor.findChild<QDoubleSpinBox *>(QStringLiteral("zone.circle.radius_m"));
    QVERIFY(radius);
    QVERIFY(radius->isVisible());
    QCOMPARE(radius->value(), 4.0); // km
    QVERIFY(!editor.findChild<QTableWidget *>(QStringLiteral("zone.polygon_m"))->isVisible());
    const Scenario before = document.scenario();
    const int commands = document.undoStack()->count();

    radius->setValue(7.25);
    QCOMPARE(document.scenario().airspace.noFly[0].circle->radiusM, 7250.0);
    QCOMPARE(document.undoStack()->count(), commands + 1);
    QCOMPARE(document.undoStack()->undoText(), QStringLiteral("Set radius of No-fly 1"));
    document.undoStack()->undo();
    QVERIFY(document.scenario() == before);
    QCOMPARE(radius->value(), 4.0);

    auto *separation = editor.findChild<QDoubleSpinBox *>(QStringLiteral("airspace.min_separation_m"));
    QVERIFY(separation);
    separation->setValue(500.0);
    QCOMPARE(document.scenario().airspace.minSeparationM, 500.0);

    // The shape: the circle becomes the 12-gon inscribed in it, its vertex table shown.
    auto *shape = editor.findChild<QComboBox *>(QStringLiteral("zone.shape"));
    QVERIFY(shape);
    shape->setCurrentIndex(shape->findData(QStringLiteral("polygon")));
    const Zone &polygon = document.scenario().airspace.noFly[0];
    QVERIFY(!polygon.circle);
    QCOMPARE(int(polygon.polygonM.size()), 12);
    for (const Vec2 &p : polygon.polygonM)
        QVERIFY2(std::abs((p - Vec2(30000.0, 30000.0)).norm() - 4000.0) <= 1.0,
                 qPrintable(QStringLiteral("vertex %1, %2").arg(p.x()).arg(p.y())));
    QVERIFY(editor.findChild<QTableWidget *>(QStringLiteral("zone.polygon_m"))->isVisible());
    QVERIFY(!radius->isVisible());
    document.undoStack()->undo();
    QVERIFY(document.scenario().airspace.noFly[0].circle);
}

void TestUiZones::propertiesEditAVertexAndAddOne()
{
    ScenarioDocument document;
    document.reset(scenarioWithZones());
    PropertyEditor editor(&document);
    editor.show();
    document.setSelection({{EntityKind::NoFlyZone, 1}});
    auto *table = editor.findChild<QTableWidget *>(QStringLiteral("zone.polygon_m"));
    QVERIFY(table);
    QVERIFY(table->isVisible());
    QCOMPARE(table->rowCount(), 4);
    QCOMPARE(table->item(1, 0)->data(Qt::EditRole).toDouble(), 46.0); // km
    const Scenario before = document.scenario();

    table->item(1, 1)->setData(Qt::EditRole, 19.5);
    QCOMPARE(document.scenario().airspace.noFly[1].polygonM[1], Vec2(46000.0, 19500.0));
    QCOMPARE(document.undoStack()->undoText(), QStringLiteral("Set vertex of No-fly 2"));

    table->setCurrentCell(0, 0);
    QPushButton *add = editor.findChild<QPushButton *>(QStringLiteral("zone.addVertex"));
    QVERIFY(add);
    add->click();
    const std::vector<Vec2> &v = document.scenario().airspace.noFly[1].polygonM;
    QCOMPARE(int(v.size()), 5);
    QCOMPARE(v[1], Vec2(42000.0, 19750.0)); // halfway along the edge after vertex 0, as edited
    QCOMPARE(table->rowCount(), 5);

    document.undoStack()->undo();
    document.undoStack()->undo();
    QVERIFY(document.scenario() == before);
}

void TestUiZones::exportedMapShowsTheZones()
{
    MapFixture f;
    f.document.reset(scenarioWithZones());
    f.document.setSelection({{EntityKind::NoFlyZone, 0}}); // its handles stay out of the export
    const QSize size = f.viewport()->size() * 2;
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        f.view->renderMap(&painter, QRectF(QPointF(0, 0), QSizeF(size)));
    }
    // Inside the no-fly circle (off its label and its hatching's lines) the map is tinted red;
    // outside it, not.
    auto pixel = [&](const Vec2 &p) { return image.pixelColor(f.viewportPoint(p) * 2); };
    const QColor background = pixel(Vec2(-20000.0, 40000.0));
    bool tinted = false;
    for (int dx = 0; dx < 10 && !tinted; ++dx) { // one of ten neighbours is between the diagonals
        const QColor inside = pixel(Vec2(30000.0 + 100.0 * dx, 28000.0));
        tinted = inside.red() > inside.green() + 8 && inside != background;
    }
    QVERIFY2(tinted, qPrintable(QStringLiteral("background %1").arg(background.name())));
    QVERIFY(background.red() <= background.green() + 8);
    // The radius handle of the selected circle is not drawn: its pixel is the zone's outline or tint.
    const QColor knob = pixel(Vec2(34000.0, 30000.0));
    QVERIFY2(knob != QColor(Qt::white), qPrintable(knob.name()));
}

// What the map draws is what the file keeps: zones drawn with the tools, saved as the app saves
// (serializeScenario) and read back, are the same zones.
void TestUiZones::drawnZonesSurviveSaveAndLoad()
{
    MapFixture f;
    f.scene->setTool(MapScene::Tool::DrawNoFlyCircle);
    drag(f.viewport(), f.viewportPoint(Vec2(30000.0, 30000.0)), QPoint(40, 0));
    f.scene->setTool(MapScene::Tool::DrawNoFlyPolygon);
    for (const Vec2 &p : {Vec2(-30000.0, 30000.0), Vec2(-15000.0, 35000.0), Vec2(-12000.0, 20000.0)})
        QTest::mouseClick(f.viewport(), Qt::LeftButton, {}, f.viewportPoint(p));
    QTest::keyClick(f.view.get(), Qt::Key_Return);
    f.scene->setTool(MapScene::Tool::DrawKeepInCircle);
    drag(f.viewport(), f.viewportPoint(Vec2(10000.0, 25000.0)), QPoint(400, 0));
    const Airspace drawn = f.document.scenario().airspace;
    QCOMPARE(int(drawn.noFly.size()), 2);
    QVERIFY(drawn.keepIn);

    const ScenarioLoadResult read =
        parseScenario(serializeScenario(f.document.scenario()), "drawn.msts.json", policyNames());
    QVERIFY2(read.ok(), read.errors.empty() ? "no scenario" : read.errors.front().message.c_str());
    QVERIFY(read.scenario->airspace == drawn);
}

// The four zone tools sit on one toolbar button showing the last one chosen (by its menu or its
// shortcut), and the map toolbar still fits a 900 px window.
void TestUiZones::zoneToolsShareOneToolbarButton()
{
    MainWindow window;
    window.resize(900, 560);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCoreApplication::processEvents();
    auto *scene = window.findChild<MapScene *>();
    auto *bar = window.findChild<QToolBar *>(QStringLiteral("mapToolBar"));
    auto *button = window.findChild<QToolButton *>(QStringLiteral("zoneToolButton"));
    QVERIFY(scene && bar && button);
    QVERIFY2(bar->width() >= bar->sizeHint().width() - 1,
             qPrintable(QStringLiteral("%1 px of %2").arg(bar->width()).arg(bar->sizeHint().width())));
    QVERIFY(button->isVisible());
    QCOMPARE(button->menu()->actions().size(), 4);

    QAction *keepInPolygon = button->menu()->actions().at(3);
    QCOMPARE(keepInPolygon->text(), QStringLiteral("Draw Keep-in Polygon"));
    keepInPolygon->trigger();
    QCOMPARE(scene->tool(), MapScene::Tool::DrawKeepInPolygon);
    QCOMPARE(button->defaultAction(), keepInPolygon);
    QVERIFY(button->isChecked());
    scene->setTool(MapScene::Tool::DrawNoFlyCircle); // as the C key does
    QCOMPARE(button->defaultAction(), button->menu()->actions().at(0));
    scene->setTool(MapScene::Tool::Select);
    QVERIFY(!button->isChecked());
}

QTEST_MAIN(TestUiZones)
#include "tst_ui_zones.moc"
