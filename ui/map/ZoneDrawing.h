#pragma once
// A zone being drawn on the map, before it is a zone of the scenario: a circle from its centre
// (pressed) to the cursor (dragged, released), or a polygon's vertices (clicked) with a rubber
// band to the cursor, closed by a double-click or Enter. Shown as a dashed draft over everything.
// The MapScene feeds it the mouse and keys and turns each finished shape into one undoable edit.
// Clicked positions and the radius are rounded within a pixel (MapCoordinates.h roundToPixel).
#include "model/Airspace.h"

#include <QString>

#include <optional>
#include <vector>

class QGraphicsPathItem;
class QGraphicsScene;

namespace msts::ui::map {

enum class DrawShape { Circle, Polygon };

// What a step of the gesture asks of the map: a finished shape to add, and words for the status
// bar (why nothing was made, or the radius being dragged).
struct DrawStep {
    std::optional<Zone> shape;
    QString message;
};

class ZoneDrawing {
public:
    explicit ZoneDrawing(QGraphicsScene *scene);
    ~ZoneDrawing();
    ZoneDrawing(const ZoneDrawing &) = delete;
    ZoneDrawing &operator=(const ZoneDrawing &) = delete;

    // The mouse, in East-North metres, with the view's metres per pixel.
    DrawStep press(DrawShape shape, const Vec2 &atM, double metresPerPixel);
    DrawStep move(const Vec2 &atM, bool leftButtonHeld);
    DrawStep release(DrawShape shape, const Vec2 &atM, double metresPerPixel);
    DrawStep doubleClick(DrawShape shape, const Vec2 &atM, double metresPerPixel);
    // Enter: the polygon of the clicked vertices, or why not (fewer than 3).
    DrawStep close() const;
    // Backspace: forgets the polygon's last vertex; false when there was none.
    bool removeLastVertex();

    // A circle ends at its release; a polygon stays drawn until cancel() (after the map added it,
    // or on Esc), so that a refused polygon can be corrected.
    void cancel();
    bool isActive() const { return m_circleCentre.has_value() || !m_vertices.empty(); }
    int vertexCount() const { return static_cast<int>(m_vertices.size()); }
    const std::vector<Vec2> &vertices() const { return m_vertices; }

private:
    void addVertex(const Vec2 &vertexM, double metresPerPixel);
    void updateDraft();

    QGraphicsScene *m_scene;
    QGraphicsPathItem *m_draft = nullptr; // owned by the scene once added
    std::optional<Vec2> m_circleCentre;
    double m_radiusM = 0.0;
    std::vector<Vec2> m_vertices;
    std::optional<Vec2> m_cursor;
};

} // namespace msts::ui::map
