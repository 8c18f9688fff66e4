#pragma once
// The heading handle of a UAV or target: a line from the symbol along the heading (course), whose
// length shows the speed, ending in a knob. Dragging the knob sets the heading (whole degrees;
// Ctrl: 15 degree steps); Shift+drag also sets the speed from the length. A child of its
// PlatformItem, so it shares the item's pixel coordinates; its edits go to the platform's
// PlatformEditor.
#include "MapStyle.h"

#include <QColor>
#include <QGraphicsItem>

namespace msts::ui::map {

class PlatformItem;

class HeadingHandle final : public QGraphicsItem {
public:
    enum { Type = itemtype::HeadingHandle };
    // startPx: where the line leaves the symbol, from its centre.
    HeadingHandle(PlatformItem *platform, double startPx);
    int type() const override { return Type; }

    void setVector(double headingDeg, double speedMps, const QColor &color);
    void setEditable(bool editable);
    // The knob's centre in the platform's (pixel) coordinates.
    QPointF tipPosition() const;
    static double lengthPxForSpeed(double speedMps);

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

protected:
    void mousePressEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent *event) override;
    void contextMenuEvent(QGraphicsSceneContextMenuEvent *event) override;
    void hoverEnterEvent(QGraphicsSceneHoverEvent *event) override;
    void hoverLeaveEvent(QGraphicsSceneHoverEvent *event) override;

private:
    PlatformItem *platform() const { return m_platform; }
    void updateGeometry();

    PlatformItem *m_platform; // the parent item, which owns this handle
    double m_startPx;
    double m_headingDeg = 0.0;
    double m_speedMps = 0.0;
    QColor m_color;
    bool m_editable = true;
    bool m_hovered = false;
    bool m_dragging = false;
    QRectF m_bounds;
};

} // namespace msts::ui::map
