// Editing on the map canvas (ui/map): placing, dragging, turning and deleting entities with
// simulated mouse and keys, each one undo step; two-way selection sync and multi-selection; the
// context menu. Runs offscreen.
#include "MapTestSupport.h"

#include "ScenarioDocument.h"
#include "map/HeadingHandle.h"
#include "map/MapCoordinates.h"
#include "map/MapScene.h"
#include "map/MapView.h"
#include "map/PlatformItem.h"

#include <QAction>
#include <QMenu>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTest>

#include <cmath>
#include <memory>

using namespace msts;
using namespace msts::ui;
using map::toScene;
using msts::test::itemsOfType;
using msts::test::MapFixture;

namespace {

// QTest::mouseMove() carries no keyboard modifiers: a move with the left button and modifiers held.
void mouseMoveWith(QWidget *widget, const QPoint &pos, Qt::KeyboardModifiers modifiers)
{
    QMouseEvent move(QEvent::MouseMove, QPointF(pos), widget->mapToGlobal(QPointF(pos)), Qt::NoButton, Qt::LeftButton,
                     modifiers);
    QCoreApplication::sendEvent(widget, &move);
}

} // namespace

class TestUiMapEdit : public QObject {
    Q_OBJECT

private slots:
    void placeEachKind_data();
    void placeEachKind();
    void shiftClickKeepsThePlaceTool();
    void dragMovesOneUndoStep();
    void dragHeadingHandleSetsHeading();
    void shiftDragHeadingHandleSetsSpeed();
    void fixedReceiverKeepsItsSpeed();
    void deleteKeyRemovesSelection();
    void deleteRefusesTheLastTransmitter();
    void deletingASelectionNamesWhatWasDeleted();
    void selectionSyncsBothWays();
    void multiSelection();
    void contextMenuActions();
};

void TestUiMapEdit::placeEachKind_data()
{
    QTest::addColumn<int>("tool");
    QTest::addColumn<int>("kind");
    QTest::newRow("transmitter") << int(MapScene::Tool::PlaceTransmitter) << int(EntityKind::Transmitter);
    QTest::newRow("receiver") << int(MapScene::Tool::PlaceReceiver) << int(EntityKind::Receiver);
    QTest::newRow("target") << int(MapScene::Tool::PlaceTarget) << int(EntityKind::Target);
}

void TestUiMapEdit::placeEachKind()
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

void TestUiMapEdit::shiftClickKeepsThePlaceTool()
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

void TestUiMapEdit::dragMovesOneUndoStep()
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

void TestUiMapEdit::dragHeadingHandleSetsHeading()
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

void TestUiMapEdit::shiftDragHeadingHandleSetsSpeed()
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

void TestUiMapEdit::fixedReceiverKeepsItsSpeed()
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

void TestUiMapEdit::deleteKeyRemovesSelection()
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
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Delete UAV 1"));

    f.document.undoStack()->undo();
    QCOMPARE(f.document.count(EntityKind::Receiver), 2);
    QCOMPARE(f.document.nameOf({EntityKind::Receiver, 0}), QStringLiteral("UAV 1"));
    QCOMPARE(f.item(EntityKind::Receiver, 0)->pos(), QPointF(10000.0, -20000.0));
}

// The undo text is made before the selection (which removeEntities is handed) is cleared: it once
// read "Undo Delete 0 items".
void TestUiMapEdit::deletingASelectionNamesWhatWasDeleted()
{
    MapFixture f;
    f.document.addEntity(EntityKind::Target, Vec2(5000.0, 5000.0)); // a second target: one may go
    f.document.setSelection({{EntityKind::Receiver, 0}, {EntityKind::Target, 0}});
    QVERIFY(f.document.removeEntities(f.document.selection()));
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Delete 2 items"));
    QVERIFY(f.document.selection().isEmpty());
}

void TestUiMapEdit::deleteRefusesTheLastTransmitter()
{
    MapFixture f;
    QSignalSpy messages(f.scene.get(), &MapScene::statusMessage);
    f.document.setSelection({{EntityKind::Transmitter, 0}});
    QTest::keyClick(f.view.get(), Qt::Key_Delete);
    QCOMPARE(f.document.count(EntityKind::Transmitter), 1);
    QCOMPARE(messages.size(), 1);
}

void TestUiMapEdit::selectionSyncsBothWays()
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

void TestUiMapEdit::multiSelection()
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

void TestUiMapEdit::contextMenuActions()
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

QTEST_MAIN(TestUiMapEdit)
#include "tst_ui_mapedit.moc"
