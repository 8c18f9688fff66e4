#pragma once
// What the airspace's items may ask of the map they sit on: a drag of the selection, a new shape
// for a zone (a vertex or the radius dragged), the end of a drag, a double-click and a context
// menu. The MapScene implements it beside PlatformEditor, so that no zone item reaches back into
// its scene. Edits return false when the document refused them (the scene says why).
#include "ScenarioDocument.h"

class QPoint;

namespace msts::ui::map {

class ZoneEditor {
public:
    virtual ~ZoneEditor() = default;

    // Export rendering: the items hide their handles and hover and selection marks.
    virtual bool isExporting() const = 0;
    virtual bool moveSelectionBy(const Vec2 &deltaM) = 0;
    // One step of a handle drag (merged into one undo step with the next).
    virtual bool reshapeZone(const EntityRef &zone, const Zone &shape) = 0;
    virtual void endEditBurst() = 0;                    // mouse release: the drag is one undo step
    virtual void activate(const EntityRef &entity) = 0; // double-click
    virtual void showZoneMenu(const EntityRef &zone, const QPoint &screenPos) = 0;

protected:
    ZoneEditor() = default;
    ZoneEditor(const ZoneEditor &) = default;
    ZoneEditor &operator=(const ZoneEditor &) = default;
};

} // namespace msts::ui::map
