#pragma once
// The airspace on the map: a no-fly zone as a tinted, hatched red area, the keep-in area as a
// bold dashed green outline, each with its name. A ZoneItem lies in scene metres (it scales with
// the zoom); its label and its handles are children that keep their pixel size
// (ItemIgnoresTransformations), like the platforms. The selected zone shows a handle at each
// polygon vertex or on its circle's east point (the radius). Items never change the scenario:
// drags ask the ZoneEditor (the MapScene), and the document's scenarioChanged reshapes them.
#include "MapStyle.h"
#include "ScenarioDocument.h"

#include <QGraphicsItem>
#include <QPainterPath>

#include <vector>

namespace msts::ui::map {

class ZoneEditor;
class ZoneHandle;
class ZoneLabel;

// The zone's outline in scene coordinates (a circle, or the closed polygon).
QPainterPath zonePath(const Zone &zone);

class ZoneItem final : public QGraphicsItem {
public:
    enum { Type = itemtype::Zone };
    explicit ZoneItem(const EntityRef &entity); // a NoFlyZone or the KeepIn
    int type() const override { return Type; }

    EntityRef entity() const { return m_entity; }
    bool isKeepIn() const { return m_entity.kind == EntityKind::KeepIn; }
    const Zone &zone() const { return m_zone; }
    void setZone(const Zone &zone);

    void setEditor(ZoneEditor *editor) { m_editor = editor; }
    ZoneEditor *editor() const { return m_editor; }
    // The view's scale: the outline takes clicks this many metres either side (about 5 px), and
    // it is the keep-in area's only part that does, so that a click inside it still pans the map.
    void setMetresPerPixel(double metresPerPixel);
    // Export: the pen widths, the hatching, the label by this factor.
    void setPixelScale(double scale);

    const std::vector<ZoneHandle *> &handles() const { return m_handles; }
    ZoneLabel *label() const { return m_label; }

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

protected:
    QVariant itemChange(GraphicsItemChange change, const QVariant &value) override;
    void mousePressEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent *event) override;
    void contextMenuEvent(QGraphicsSceneContextMenuEvent *event) override;
    void hoverEnterEvent(QGraphicsSceneHoverEvent *event) override;
    void hoverLeaveEvent(QGraphicsSceneHoverEvent *event) override;

private:
    void updateGeometry();
    void updateHandles();
    void paintHatching(QPainter *painter) const;

    EntityRef m_entity;
    Zone m_zone;
    ZoneEditor *m_editor = nullptr;
    ZoneLabel *m_label = nullptr;
    std::vector<ZoneHandle *> m_handles;
    QPainterPath m_path; // the zone, scene coordinates
    QPainterPath m_shape;
    QRectF m_bounds;
    double m_metresPerPixel = 100.0;
    double m_pixelScale = 1.0;
    bool m_hovered = false;
    bool m_dragging = false;
    QPointF m_appliedDragM;
};

// A square knob on a polygon vertex or on a circle (its radius). Dragging it reshapes the zone
// by the drag's displacement from the press: no drift, and a refused step is retried.
class ZoneHandle final : public QGraphicsItem {
public:
    enum { Type = itemtype::ZoneHandle };
    static constexpr int kRadius = -1; // vertex() of a circle's radius handle
    ZoneHandle(ZoneItem *zone, int vertex);
    int type() const override { return Type; }
    int vertex() const { return m_vertex; }

    QRectF boundingRect() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent *event) override;
    void hoverEnterEvent(QGraphicsSceneHoverEvent *event) override;
    void hoverLeaveEvent(QGraphicsSceneHoverEvent *event) override;

private:
    ZoneItem *m_zone; // the parent, which owns this handle
    int m_vertex;
    Zone m_zoneAtPress;
    bool m_dragging = false;
    bool m_hovered = false;
};

// The zone's name on a white tab: at a no-fly zone's centre, just inside the top of the keep-in
// area. It takes no clicks (they reach the zone or the map under it).
class ZoneLabel final : public QGraphicsItem {
public:
    enum { Type = itemtype::ZoneLabel };
    explicit ZoneLabel(ZoneItem *zone);
    int type() const override { return Type; }

    void setText(const QString &text, const QColor &color, bool belowAnchor);
    const QString &text() const { return m_text; }

    QRectF boundingRect() const override { return m_rect; }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    QString m_text;
    QColor m_color;
    QRectF m_rect;
};

} // namespace msts::ui::map
