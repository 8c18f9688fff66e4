#pragma once
// Helpers shared by the map canvas tests (tst_ui_map, tst_ui_mapedit): a scene and a view on the
// paper scenario, and the scene's items of one type.
#include "ScenarioDocument.h"
#include "TestSupport.h"
#include "map/MapCoordinates.h"
#include "map/MapScene.h"
#include "map/MapView.h"
#include "map/PlatformItem.h"

#include <QCoreApplication>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QList>
#include <QPoint>
#include <QTest>
#include <QWidget>

#include <memory>

namespace msts::test {

// A scene and a view on the paper scenario (Base, UAV 1, UAV 2, Target), shown offscreen at a
// fixed zoom of 100 m per pixel centred on (10 km, 25 km).
struct MapFixture {
    ui::ScenarioDocument document;
    std::unique_ptr<ui::MapScene> scene;
    std::unique_ptr<ui::MapView> view;

    MapFixture()
    {
        document.reset(test::paperScenario());
        scene = std::make_unique<ui::MapScene>(&document);
        view = std::make_unique<ui::MapView>(scene.get());
        view->resize(900, 700);
        view->show();
        QVERIFY(QTest::qWaitForWindowExposed(view.get()));
        QCoreApplication::processEvents(); // the first show's deferred fit
        view->zoomBy(0.01 / view->pixelsPerMetre()); // 0.01 px/m
        view->centerOn(ui::map::toScene(Vec2(10000.0, 25000.0)));
    }

    double metresPerPixel() const { return 1.0 / view->pixelsPerMetre(); }
    QPoint viewportPoint(const Vec2 &eastNorthM) const { return view->mapFromScene(ui::map::toScene(eastNorthM)); }
    QWidget *viewport() const { return view->viewport(); }
    ui::map::PlatformItem *item(ui::EntityKind kind, int index) const { return scene->platformItem({kind, index}); }
    QPoint itemPoint(ui::EntityKind kind, int index) const { return view->mapFromScene(item(kind, index)->pos()); }
};

template <typename Item>
QList<Item *> itemsOfType(QGraphicsScene *scene)
{
    QList<Item *> found;
    for (QGraphicsItem *i : scene->items())
        if (auto *cast = qgraphicsitem_cast<Item *>(i))
            found.push_back(cast);
    return found;
}

} // namespace msts::test
