#include "MarkerItem.h"

#include <QHash>
#include <QImage>
#include <QPaintEngine>
#include <QPainter>

#include <cmath>

namespace msts::ui::map {

MarkerItem::MarkerItem(Shape shape, const QColor &color)
    : m_shape(shape)
    , m_color(color)
{
    setFlag(ItemIgnoresTransformations);
    setAcceptedMouseButtons(Qt::NoButton);
    setZValue(zorder::Marker);
}

QRectF MarkerItem::boundingRect() const { return {-7.0, -7.0, 14.0, 14.0}; }

namespace {

void drawMarker(QPainter *painter, MarkerItem::Shape shape, const QColor &color)
{
    painter->setRenderHint(QPainter::Antialiasing);
    switch (shape) {
    case MarkerItem::Shape::Dot:
    case MarkerItem::Shape::SmallDot: {
        const double r = shape == MarkerItem::Shape::Dot ? 3.6 : 2.6;
        painter->setPen(QPen(Qt::white, 1.2));
        painter->setBrush(color);
        painter->drawEllipse(QPointF(0, 0), r, r);
        break;
    }
    case MarkerItem::Shape::Cross: {
        QPen halo(Qt::white, 4.2, Qt::SolidLine, Qt::RoundCap);
        QPen pen(color, 2.2, Qt::SolidLine, Qt::RoundCap);
        for (const QPen &p : {halo, pen}) {
            painter->setPen(p);
            painter->drawLine(QPointF(-5, -5), QPointF(5, 5));
            painter->drawLine(QPointF(-5, 5), QPointF(5, -5));
        }
        break;
    }
    case MarkerItem::Shape::Ring:
        painter->setBrush(Qt::NoBrush);
        painter->setPen(QPen(Qt::white, 3.2));
        painter->drawEllipse(QPointF(0, 0), 4.5, 4.5);
        painter->setPen(QPen(color, 1.6));
        painter->drawEllipse(QPointF(0, 0), 4.5, 4.5);
        break;
    }
}

// A marker drawn once into an image, for the screen: a run has a marker every 300 s of every
// track (hundreds), and an antialiased ellipse each, every frame, would cost milliseconds.
constexpr int kSpriteHalfPx = 8; // covers boundingRect()

const QImage &markerSprite(MarkerItem::Shape shape, const QColor &color, double devicePixelRatio)
{
    // Per thread: a figure may be rendered off the GUI thread into a QImage.
    thread_local QHash<quint64, QImage> sprites;
    const quint64 key = (quint64(color.rgba()) << 24) | (quint64(std::lround(devicePixelRatio * 100.0)) << 4)
        | quint64(static_cast<int>(shape));
    auto it = sprites.find(key);
    if (it == sprites.end()) {
        const int side = static_cast<int>(std::ceil(2 * kSpriteHalfPx * devicePixelRatio));
        QImage image(side, side, QImage::Format_ARGB32_Premultiplied);
        image.setDevicePixelRatio(devicePixelRatio);
        image.fill(Qt::transparent);
        QPainter p(&image);
        p.translate(kSpriteHalfPx, kSpriteHalfPx);
        drawMarker(&p, shape, color);
        p.end();
        it = sprites.insert(key, image);
    }
    return *it;
}

} // namespace

void MarkerItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    // On a raster device at 1:1 (the map on screen), blit the sprite aligned to the device's
    // pixels; otherwise (export at a scale, SVG) draw the vectors.
    const QTransform world = painter->worldTransform();
    const QPaintEngine *engine = painter->paintEngine();
    if (world.type() <= QTransform::TxTranslate && engine && engine->type() == QPaintEngine::Raster) {
        const QImage &sprite = markerSprite(m_shape, m_color, painter->device()->devicePixelRatio());
        const QPointF topLeft(std::round(world.dx()) - world.dx() - kSpriteHalfPx,
                              std::round(world.dy()) - world.dy() - kSpriteHalfPx);
        painter->drawImage(topLeft, sprite);
        return;
    }
    drawMarker(painter, m_shape, m_color);
}

} // namespace msts::ui::map
