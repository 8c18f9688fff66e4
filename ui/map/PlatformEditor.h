#pragma once
// What the map's items may ask of the map they sit on: the edits a drag, a double-click or a
// right-click makes, and whether the map is being drawn for export. The MapScene implements it
// and hands itself to every PlatformItem it creates (a HeadingHandle asks its platform's), so
// that no item reaches back into its scene or includes MapScene.h.
#include "ScenarioDocument.h"

#include <optional>

class QPoint;
class QPointF;

namespace msts::ui::map {

class PlatformItem;

class PlatformEditor {
public:
    virtual ~PlatformEditor() = default;

    // Export rendering: items hide their hover and selection marks and the handles' knobs.
    virtual bool isExporting() const = 0;
    // One step of a drag of the selection (merged into one undo step with the next).
    // False when the step was refused (say, it would put a UAV in a no-fly zone): the item retries
    // from where the document is at the next mouse move.
    virtual bool moveSelectionBy(const Vec2 &deltaM) = 0;
    // One step of a heading-handle drag; no speed: keep the entity's.
    virtual void setCourseOf(const EntityRef &entity, double headingDeg, std::optional<double> speedMps) = 0;
    virtual void endEditBurst() = 0; // mouse release: the drag is one undo step
    virtual void refuseDrag() = 0;   // a platform dragged while a run is shown
    virtual void showContextMenu(PlatformItem *item, const QPointF &scenePos, const QPoint &screenPos) = 0;
    virtual void activate(const EntityRef &entity) = 0; // double-click

protected:
    PlatformEditor() = default;
    PlatformEditor(const PlatformEditor &) = default;
    PlatformEditor &operator=(const PlatformEditor &) = default;
};

} // namespace msts::ui::map
