#include "OverlayPathItem.h"

#include <QLineF>
#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>

namespace msts::ui::map {

QPen cosmeticPen(const QColor &color, double widthPx, Qt::PenStyle style)
{
    QPen pen(color, widthPx, style, Qt::FlatCap, Qt::BevelJoin); // round joins cost per vertex
    pen.setCosmetic(true);
    return pen;
}

namespace {

// The painter's device, within its clip, in device coordinates; empty when unknown (e.g. an SVG
// generator without a size), and then nothing is clipped.
QRectF deviceBounds(QPainter *painter)
{
    const QPaintDevice *d = painter->device();
    QRectF r = d && d->width() > 0 && d->height() > 0 ? QRectF(0, 0, d->width(), d->height()) : QRectF();
    if (painter->hasClipping() && !r.isEmpty())
        r = r.intersected(painter->worldTransform().mapRect(painter->clipBoundingRect()));
    return r;
}

// Liang-Barsky: clips the segment to `r`; false if nothing of it is inside.
bool clipSegment(QPointF &a, QPointF &b, const QRectF &r)
{
    const QPointF d = b - a;
    double t0 = 0.0;
    double t1 = 1.0;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {a.x() - r.left(), r.right() - a.x(), a.y() - r.top(), r.bottom() - a.y()};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0)
                return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1)
            return false;
    }
    const QPointF start = a;
    if (t0 > 0.0)
        a = start + t0 * d;
    if (t1 < 1.0)
        b = start + t1 * d;
    return true;
}

// Sutherland-Hodgman: the part of the polygon inside `r` (the same area, drawn inside r).
QPolygonF clipPolygon(const QPolygonF &polygon, const QRectF &r)
{
    QPolygonF in = polygon;
    QPolygonF out;
    for (int edge = 0; edge < 4 && !in.isEmpty(); ++edge) {
        auto inside = [&](const QPointF &p) {
            switch (edge) {
            case 0: return p.x() >= r.left();
            case 1: return p.x() <= r.right();
            case 2: return p.y() >= r.top();
            default: return p.y() <= r.bottom();
            }
        };
        auto cut = [&](const QPointF &p, const QPointF &q) {
            const QPointF d = q - p;
            double t = 0.0;
            switch (edge) {
            case 0: t = (r.left() - p.x()) / d.x(); break;
            case 1: t = (r.right() - p.x()) / d.x(); break;
            case 2: t = (r.top() - p.y()) / d.y(); break;
            default: t = (r.bottom() - p.y()) / d.y(); break;
            }
            return p + t * d;
        };
        out.clear();
        for (qsizetype k = 0; k < in.size(); ++k) {
            const QPointF &cur = in[k];
            const QPointF &prev = in[(k + in.size() - 1) % in.size()];
            if (inside(cur)) {
                if (!inside(prev))
                    out.push_back(cut(prev, cur));
                out.push_back(cur);
            } else if (inside(prev)) {
                out.push_back(cut(prev, cur));
            }
        }
        std::swap(in, out);
    }
    return in;
}

// Strokes the runs of `line` (closed when `filled`) that lie inside `visible`, one polyline each,
// with the dash pattern continuing the whole line's (paint()'s partly-outside case).
void strokeVisibleRuns(QPainter *painter, const QPolygonF &line, bool filled, const QRectF &visible,
                       const QPen &strokePen, double unitPx)
{
    const bool dashed = strokePen.style() != Qt::SolidLine;
    QPolygonF run;
    double alongPx = 0.0;
    double runStartPx = 0.0;
    auto flush = [&] {
        if (run.size() >= 2) {
            QPen p = strokePen;
            if (dashed)
                p.setDashOffset(strokePen.dashOffset() + runStartPx / unitPx);
            painter->setPen(p);
            painter->drawPolyline(run);
        }
        run.clear();
    };
    const qsizetype n = line.size();
    const qsizetype segments = filled && line.front() != line.back() ? n : n - 1; // a polygon closes
    for (qsizetype k = 0; k < segments; ++k) {
        const QPointF a = line[k];
        const QPointF b = line[(k + 1) % n];
        QPointF from = a;
        QPointF to = b;
        if (clipSegment(from, to, visible)) {
            if (run.isEmpty() || from != a) {
                flush();
                runStartPx = alongPx + QLineF(a, from).length();
                run.push_back(from);
            }
            run.push_back(to);
            if (to != b)
                flush();
        } else {
            flush();
        }
        alongPx += QLineF(a, b).length();
    }
    flush();
}

} // namespace

OverlayPathItem::OverlayPathItem()
{
    setAcceptedMouseButtons(Qt::NoButton);
    setAcceptHoverEvents(false);
}

void OverlayPathItem::setBasePen(const QPen &pen)
{
    if (pen == m_basePen && m_pixelScale == 1.0)
        return;
    m_basePen = pen;
    setPixelScale(1.0);
}

void OverlayPathItem::setPixelScale(double scale)
{
    m_pixelScale = scale;
    QPen pen = m_basePen;
    pen.setWidthF(m_basePen.widthF() * scale);
    setPen(pen);
}

void OverlayPathItem::setOverlayPath(const QPainterPath &path, bool extendsPrevious)
{
    setPath(path); // calls prepareGeometryChange() while boundingRect() is still the old one
    const QRectF r = path.controlPointRect();
    // A margin so that a straight (zero-height) track still has an area.
    const double margin = 1.0 + 0.01 * std::max(r.width(), r.height());
    m_bounds = path.isEmpty() ? QRectF() : r.adjusted(-margin, -margin, margin, margin);
    if (!extendsPrevious || m_cache.consumed > path.elementCount())
        m_cache.valid = false;
}

int OverlayPathItem::simplifiedVertexCount() const
{
    return m_cache.valid ? static_cast<int>(m_cache.vertices.size()) : 0;
}

void OverlayPathItem::updateCache(const QTransform &linear)
{
    if (!m_cache.valid || m_cache.linear != linear) {
        m_cache = DeviceCache{};
        m_cache.linear = linear;
        m_cache.valid = true;
    }
    const QPainterPath &p = path();
    const int n = p.elementCount();
    for (int k = m_cache.consumed; k < n; ++k) {
        const QPainterPath::Element &e = p.elementAt(k);
        addToCache(linear.map(QPointF(e.x, e.y)));
    }
    m_cache.consumed = n;
}

void OverlayPathItem::addToCache(const QPointF &p)
{
    DeviceCache &c = m_cache;
    constexpr double eps = kSimplifyTolerancePx;
    if (c.vertices.isEmpty()) {
        c.vertices.push_back(p);
        return;
    }
    if (c.hasLast)
        c.vertices.removeLast(); // the provisional end: vertices.back() is the anchor again
    const QPointF d = p - c.vertices.back();
    const double dist = std::hypot(d.x(), d.y());
    // The point may end the current segment if it lies in the sleeve (its direction passes within
    // eps of every point since the anchor) and does not turn back short of the farthest one.
    bool fits = dist >= c.reach - eps;
    if (fits && dist > eps) {
        const double halfWidth = std::asin(eps / dist);
        if (!c.constrained) {
            c.axis = d / dist;
            c.lo = -halfWidth;
            c.hi = halfWidth;
            c.constrained = true;
        } else {
            const QPointF &u = c.axis;
            const double angle = std::atan2(u.x() * d.y() - u.y() * d.x(), u.x() * d.x() + u.y() * d.y());
            fits = angle >= c.lo && angle <= c.hi;
            if (fits) {
                c.lo = std::max(c.lo, angle - halfWidth);
                c.hi = std::min(c.hi, angle + halfWidth);
            }
        }
    }
    if (fits) {
        c.reach = std::max(c.reach, dist);
        c.vertices.push_back(p);
        c.last = p;
        c.hasLast = true;
        return;
    }
    // The previous point becomes a vertex, and the anchor of a new sleeve that `p` starts.
    c.vertices.push_back(c.last);
    c.hasLast = false;
    c.constrained = false;
    c.reach = 0.0;
    addToCache(p); // fits now: one level deep
}

void OverlayPathItem::paint(QPainter *painter, const QStyleOptionGraphicsItem *, QWidget *)
{
    if (path().elementCount() < 2)
        return;
    const QTransform world = painter->worldTransform();
    if (!world.isAffine()) { // not on the map (its views never use a perspective): plain drawing
        painter->setPen(pen());
        painter->setBrush(brush());
        painter->drawPath(path());
        return;
    }
    updateCache(QTransform(world.m11(), world.m12(), world.m21(), world.m22(), 0.0, 0.0));
    const QPolygonF &line = m_cache.vertices;
    if (line.size() < 2)
        return;
    const QPointF offset(world.dx(), world.dy());
    const bool filled = brush().style() != Qt::NoBrush;
    const QPen strokePen = pen();
    const double unitPx = strokePen.widthF() > 0.0 ? strokePen.widthF() : 1.0;
    const double marginPx = 2.0 * unitPx + 4.0; // caps and joins stay outside the device
    const QRectF device = deviceBounds(painter);
    const QRectF visible = device.adjusted(-marginPx, -marginPx, marginPx, marginPx).translated(-offset);

    painter->save();
    painter->setWorldTransform(QTransform::fromTranslate(offset.x(), offset.y()));
    if (device.isEmpty() || visible.contains(line.boundingRect())) {
        painter->setPen(strokePen);
        painter->setBrush(brush());
        if (filled)
            painter->drawPolygon(line);
        else
            painter->drawPolyline(line);
        painter->restore();
        return;
    }
    // Partly outside: fill the visible part of the area, stroke the visible runs of the outline.
    // A run's dashes start where they would on the whole line (the offset is the length before it).
    if (filled) {
        const QPolygonF area = clipPolygon(line, visible);
        if (area.size() >= 3) {
            painter->setPen(Qt::NoPen);
            painter->setBrush(brush());
            painter->drawPolygon(area);
        }
    }
    painter->setBrush(Qt::NoBrush);
    strokeVisibleRuns(painter, line, filled, visible, strokePen, unitPx);
    painter->restore();
}

} // namespace msts::ui::map
