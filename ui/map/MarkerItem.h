#pragma once
// The map's pixel-sized marks over a run: the 300 s markers, a track's start cross, the estimate.
#include "MapStyle.h"

#include <QColor>
#include <QGraphicsItem>

namespace msts::ui::map {

// A pixel-sized mark at a scene point: a 300 s marker, a track's start cross, the estimate.
class MarkerItem final : public QGraphicsItem {
public:
    enum { Type = itemtype::Marker };
    enum class Shape { Dot, SmallDot, Cross, Ring };
    MarkerItem(Shape shape, const QColor &color);
    int type() const override { return Type; }
    Shape markerShape() const { return m_shape; }

    QRectF boundingRect() const override;
    QPainterPath shape() const override { return {}; }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

private:
    Shape m_shape;
    QColor m_color;
};

} // namespace msts::ui::map
