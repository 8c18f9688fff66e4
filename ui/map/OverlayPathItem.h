#pragma once
// The base of the map's run overlays that are paths (tracks, covariance and range ellipses): a
// path in scene metres, stroked with a pixel-width pen and simplified to the device's pixels.
#include <QGraphicsPathItem>
#include <QPen>
#include <QPolygonF>
#include <QTransform>

namespace msts::ui::map {

// A cosmetic (pixel-width) pen with flat caps and bevel joins: round joins cost per vertex.
QPen cosmeticPen(const QColor &color, double widthPx, Qt::PenStyle style = Qt::SolidLine);

// A path in scene metres drawn with a cosmetic (pixel-width) pen. Decoration only: it takes no
// mouse input, and its bounding rect and shape are cheap (no stroking of long paths).
//
// Drawing a long track is the map's main cost per frame, so paint() draws the path (one polyline
// or polygon) simplified to the device's pixels: every point left out lies within
// kSimplifyTolerancePx of the line drawn, which the eye cannot tell apart, while a track of
// thousands of points often shrinks to a few hundred vertices. The simplified polyline is cached
// for the painter's scale and rotation (a pan only translates it) and extended, not recomputed,
// when points are appended; only what lies within the device (plus a margin for the pen) is
// stroked, so a huge covariance ellipse or a track far off screen costs next to nothing.
class OverlayPathItem : public QGraphicsPathItem {
public:
    static constexpr double kSimplifyTolerancePx = 0.25;

    void setBasePen(const QPen &pen); // width in pixels
    void setPixelScale(double scale); // export: widths times `scale`
    // `extendsPrevious`: the path is the previous one with elements appended (the cache grows).
    void setOverlayPath(const QPainterPath &path, bool extendsPrevious = false);

    QRectF boundingRect() const override { return m_bounds; }
    QPainterPath shape() const override { return {}; }
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

    // Vertices paint() strokes for the last transform it drew with (before clipping): for tests.
    int simplifiedVertexCount() const;

protected:
    OverlayPathItem();

private:
    // The path's elements in "linear device" coordinates (the painter's world transform without
    // its translation), simplified by a streaming sleeve-fitting pass: from the last vertex kept
    // (the anchor), the directions that pass within the tolerance of every point since form an
    // interval; a point whose direction falls outside it (or that turns back short of the farthest
    // point) makes the previous point the next vertex.
    struct DeviceCache {
        QTransform linear;        // the transform the vertices are for (translation zero)
        bool valid = false;
        int consumed = 0;         // path elements taken in
        QPolygonF vertices;       // in order, from the path's first point; with hasLast, the back() is
        QPointF last;             // the latest point, the polyline's provisional end
        bool hasLast = false;
        // The sleeve from the anchor (vertices.back()).
        bool constrained = false;
        QPointF axis;             // unit direction the angles are measured from
        double lo = 0.0, hi = 0.0; // admissible directions, radians from `axis`
        double reach = 0.0;       // the farthest point's distance from the anchor
    };
    void updateCache(const QTransform &linear);
    void addToCache(const QPointF &p);

    QPen m_basePen;
    double m_pixelScale = 1.0;
    QRectF m_bounds;
    DeviceCache m_cache;
};

} // namespace msts::ui::map
