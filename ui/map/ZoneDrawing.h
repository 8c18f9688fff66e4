#pragma once
// A zone being drawn on the map, before it is a zone of the scenario: a circle from its centre
// (pressed) to the cursor (dragged), or a polygon's vertices (clicked) with a rubber band to the
// cursor. Shown as a dashed draft over everything; the MapScene feeds it the mouse and turns the
// finished shape into one undoable edit.
#include "model/Airspace.h"

#include <optional>
#include <vector>

class QGraphicsPathItem;
class QGraphicsScene;

namespace msts::ui::map {

class ZoneDrawing {
public:
    explicit ZoneDrawing(QGraphicsScene *scene);
    ~ZoneDrawing();
    ZoneDrawing(const ZoneDrawing &) = delete;
    ZoneDrawing &operator=(const ZoneDrawing &) = delete;

    bool isActive() const { return m_circleCentre.has_value() || !m_vertices.empty(); }
    void cancel();

    // A circle: pressed at its centre, the cursor on its edge.
    void startCircle(const Vec2 &centreM);
    void dragCircle(const Vec2 &edgeM);
    bool isDrawingCircle() const { return m_circleCentre.has_value(); }
    double circleRadiusM() const { return m_radiusM; }
    // The circle (nullopt unless one was started); the drawing ends either way.
    std::optional<Zone> finishCircle();

    // A polygon: each click a vertex (nothing within minSpacingM of the last one), the cursor
    // drawn as the next one.
    void addVertex(const Vec2 &vertexM, double minSpacingM);
    void moveCursor(const Vec2 &cursorM);
    bool removeLastVertex();
    int vertexCount() const { return static_cast<int>(m_vertices.size()); }
    const std::vector<Vec2> &vertices() const { return m_vertices; }
    // The polygon of the clicked vertices (nullopt with fewer than 3); the drawing goes on until
    // cancel(), so that a refused polygon can be corrected.
    std::optional<Zone> polygon() const;

private:
    void updateDraft();

    QGraphicsScene *m_scene;
    QGraphicsPathItem *m_draft = nullptr; // owned by the scene once added
    std::optional<Vec2> m_circleCentre;
    double m_radiusM = 0.0;
    std::vector<Vec2> m_vertices;
    std::optional<Vec2> m_cursor;
};

} // namespace msts::ui::map
