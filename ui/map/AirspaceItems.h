#pragma once
// The map's zone items, one per no-fly zone and one for the keep-in area, kept in step with the
// scenario's airspace: reused by index as the platforms' items are, so that a zone being dragged
// keeps its item (and its handles) while the document reshapes it.
#include "ScenarioDocument.h"

#include <QRectF>

#include <vector>

class QGraphicsScene;

namespace msts::ui::map {

class ZoneEditor;
class ZoneItem;

class AirspaceItems {
public:
    // The items belong to the scene, which deletes those left when it goes.
    AirspaceItems(QGraphicsScene *scene, ZoneEditor *editor) : m_scene(scene), m_editor(editor) {}

    void sync(const Airspace &airspace);
    ZoneItem *item(const EntityRef &zone) const; // nullptr if none, or not a zone
    std::vector<ZoneItem *> items() const;       // the no-fly zones, then the keep-in area
    // The zones' outlines, scene coordinates (empty rect if none).
    QRectF bounds() const;

    void setMetresPerPixel(double metresPerPixel); // the view's zoom (ZoneItem::setMetresPerPixel)
    void setPixelScale(double scale);              // export

private:
    ZoneItem *make(const EntityRef &zone);

    QGraphicsScene *m_scene;
    ZoneEditor *m_editor;
    std::vector<ZoneItem *> m_noFly;
    ZoneItem *m_keepIn = nullptr;
    double m_metresPerPixel = 100.0;
    double m_pixelScale = 1.0;
};

} // namespace msts::ui::map
