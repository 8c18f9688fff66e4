#include "TrackOverlay.h"

#include "MapCoordinates.h"
#include "RunHistory.h"

#include <Eigen/Eigenvalues>

#include <QGraphicsScene>
#include <QHash>
#include <QImage>
#include <QLineF>
#include <QPaintDevice>
#include <QPaintEngine>
#include <QPainter>
#include <QPolygonF>

#include <algorithm>
#include <cmath>

namespace msts::ui::map {
namespace {

constexpr int kCovarianceSegments = 96;
// A range ellipse can be hundreds of km across and is looked at closely near the target: chords
// of 1/1440 of the perimeter stay within a metre of the curve at 150 km.
constexpr int kRangeEllipseSegments = 1440;

QPen cosmeticPen(const QColor &color, double widthPx, Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(color, widthPx, style, Qt::FlatCap, Qt::BevelJoin); // round joins cost per vertex
    pen.setCosmetic(true);
    return pen;
}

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

template <typename T>
void deleteAll(std::vector<T *> &items)
{
    for (T *item : items)
        delete item; // may be null
    items.clear();
}


} // namespace

// --- OverlayPathItem ---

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
    painter->restore();
}

// --- TrackPathItem ---

TrackPathItem::TrackPathItem(Role role, int index)
    : m_role(role)
    , m_index(index)
{
    setZValue(zorder::Track);
}

void TrackPathItem::appendFrom(const std::vector<Vec2> &points)
{
    const int n = static_cast<int>(points.size());
    if (n < m_pointCount) {
        rebuild(points);
        return;
    }
    if (n == m_pointCount)
        return;
    QPainterPath p = path();
    setPath(QPainterPath()); // `p` now owns the elements alone: lineTo() appends without a copy
    for (int k = m_pointCount; k < n; ++k) {
        if (k == 0)
            p.moveTo(toScene(points[k]));
        else
            p.lineTo(toScene(points[k]));
    }
    m_pointCount = n;
    setOverlayPath(p, true);
}

void TrackPathItem::rebuild(const std::vector<Vec2> &points)
{
    m_pointCount = 0;
    setOverlayPath(QPainterPath());
    appendFrom(points);
}

// --- CovarianceEllipseItem ---

CovarianceEllipseItem::CovarianceEllipseItem(int target)
    : m_target(target)
{
    setZValue(zorder::Covariance);
}

void CovarianceEllipseItem::setEllipse(const Vec2 &centreM, const Mat2 &covarianceM2, double sigma)
{
    // P = V diag(l) V^T: the sigma-ellipse is centre + sigma V diag(sqrt l) [cos t, sin t]^T.
    const Eigen::SelfAdjointEigenSolver<Mat2> eig(0.5 * (covarianceM2 + covarianceM2.transpose()));
    if (eig.info() != Eigen::Success || !centreM.allFinite()) {
        setVisible(false);
        return;
    }
    const Vec2 axes = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt() * sigma;
    const Mat2 scaled = eig.eigenvectors() * axes.asDiagonal();
    QPainterPath p;
    for (int s = 0; s <= kCovarianceSegments; ++s) {
        const double t = 2.0 * kPi * s / kCovarianceSegments;
        const QPointF q = toScene(centreM + scaled * Vec2(std::cos(t), std::sin(t)));
        if (s == 0)
            p.moveTo(q);
        else
            p.lineTo(q);
    }
    p.closeSubpath();
    setOverlayPath(p);
    setVisible(true);
}

// --- RangeEllipseItem ---

RangeEllipseItem::RangeEllipseItem()
{
    setZValue(zorder::RangeEllipse);
}

void RangeEllipseItem::setEllipse(const Vec2 &transmitterM, const Vec2 &receiverM, const Vec2 &throughM)
{
    // Foci p_j and r_i; the range sum d_t + d_r = 2a through the point; b^2 = a^2 - c^2.
    const double rangeSumM = (throughM - transmitterM).norm() + (throughM - receiverM).norm();
    const Vec2 baseline = receiverM - transmitterM;
    const double c = 0.5 * baseline.norm();
    const double a = 0.5 * rangeSumM;
    if (!(a > c + 1e-6) || !std::isfinite(a)) {
        setVisible(false);
        return;
    }
    const double b = std::sqrt(a * a - c * c);
    const Vec2 centre = 0.5 * (transmitterM + receiverM);
    const Vec2 u = c > 0.0 ? Vec2(baseline / (2.0 * c)) : Vec2(1.0, 0.0);
    const Vec2 v(-u.y(), u.x());
    QPainterPath p;
    for (int s = 0; s <= kRangeEllipseSegments; ++s) {
        const double t = 2.0 * kPi * s / kRangeEllipseSegments;
        const QPointF q = toScene(centre + a * std::cos(t) * u + b * std::sin(t) * v);
        if (s == 0)
            p.moveTo(q);
        else
            p.lineTo(q);
    }
    p.closeSubpath();
    setOverlayPath(p);
    setVisible(true);
}

// --- MarkerItem ---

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

// --- TrackOverlay ---

TrackOverlay::TrackOverlay(QGraphicsScene *scene)
    : m_scene(scene)
{
}

TrackOverlay::~TrackOverlay()
{
    clearRun();
    deleteAll(m_rangeEllipses);
}

void TrackOverlay::add(QGraphicsItem *item)
{
    if (item->flags() & QGraphicsItem::ItemIgnoresTransformations)
        item->setTransform(QTransform::fromScale(m_pixelScale, m_pixelScale));
    else if (auto *path = dynamic_cast<OverlayPathItem *>(item))
        path->setPixelScale(m_pixelScale);
    m_scene->addItem(item);
}

void TrackOverlay::clearRun()
{
    deleteAll(m_trueTracks);
    deleteAll(m_estimatedTracks);
    deleteAll(m_receiverTracks);
    deleteAll(m_transmitterTracks);
    deleteAll(m_covariances);
    deleteAll(m_estimateMarkers);
    for (auto &markers : m_receiverMarkers)
        deleteAll(markers);
    for (auto &markers : m_targetMarkers)
        deleteAll(markers);
    m_receiverMarkers.clear();
    m_targetMarkers.clear();
    m_generation = -1;
}

void TrackOverlay::rebuild(const RunHistory &history)
{
    clearRun();
    const int T = history.targetCount();
    const int N = history.receiverCount();
    const int M = history.transmitterCount();
    // Receivers' tracks first (below), then the targets'. A transmitter's track appears once it
    // moves (update()).
    m_transmitterTracks.assign(M, nullptr);
    for (int i = 0; i < N; ++i) {
        auto *item = new TrackPathItem(TrackPathItem::Role::ReceiverTrack, i);
        item->setBasePen(cosmeticPen(style::receiverColor(i), 1.8));
        add(item);
        m_receiverTracks.push_back(item);
    }
    for (int t = 0; t < T; ++t) {
        auto *truth = new TrackPathItem(TrackPathItem::Role::TrueTrack, t);
        truth->setBasePen(cosmeticPen(style::targetColor(t), 2.0));
        add(truth);
        m_trueTracks.push_back(truth);
        auto *estimate = new TrackPathItem(TrackPathItem::Role::EstimatedTrack, t);
        QPen dashed = cosmeticPen(style::estimateColor(t), 1.3, Qt::CustomDashLine);
        dashed.setCapStyle(Qt::FlatCap);
        dashed.setDashPattern({4.0 / 1.3, 3.0 / 1.3}); // in pen widths: 4 px dash, 3 px gap
        estimate->setBasePen(dashed);
        estimate->setZValue(zorder::Track + 0.1);
        add(estimate);
        m_estimatedTracks.push_back(estimate);

        auto *ellipse = new CovarianceEllipseItem(t);
        QColor fill = style::targetColor(t);
        fill.setAlpha(38);
        QColor edge = style::targetColor(t);
        edge.setAlpha(190);
        ellipse->setBasePen(cosmeticPen(edge, 1.2));
        ellipse->setBrush(fill);
        add(ellipse);
        m_covariances.push_back(ellipse);

        auto *marker = new MarkerItem(MarkerItem::Shape::Ring, style::estimateColor(t));
        marker->setZValue(zorder::Marker + 0.5);
        add(marker);
        m_estimateMarkers.push_back(marker);
    }
    m_receiverMarkers.assign(N, {});
    m_targetMarkers.assign(T, {});
    m_generation = history.generation();
}

void TrackOverlay::retrack(const RunHistory &history)
{
    // The history was thinned (or reset to a run of the same shape): the tracks are redrawn from
    // its points; the items, the markers (never thinned; updateMarkers() drops them if the run
    // restarted) and the ellipses stay.
    for (std::size_t j = 0; j < m_transmitterTracks.size(); ++j) {
        const std::vector<Vec2> &track = history.transmitterTrack(static_cast<int>(j));
        if (m_transmitterTracks[j] && (track.empty() || track.back() == track.front())) {
            delete m_transmitterTracks[j];
            m_transmitterTracks[j] = nullptr;
        } else if (m_transmitterTracks[j]) {
            m_transmitterTracks[j]->rebuild(track);
        }
    }
    for (std::size_t i = 0; i < m_receiverTracks.size(); ++i)
        m_receiverTracks[i]->rebuild(history.receiverTrack(static_cast<int>(i)));
    for (std::size_t t = 0; t < m_trueTracks.size(); ++t) {
        m_trueTracks[t]->rebuild(history.trueTrack(static_cast<int>(t)));
        m_estimatedTracks[t]->rebuild(history.estimatedTrack(static_cast<int>(t)));
    }
    m_generation = history.generation();
}

void TrackOverlay::update(const RunHistory &history, double sigma)
{
    if (history.isEmpty()) {
        clearRun();
        return;
    }
    const bool fresh = m_generation < 0 || static_cast<int>(m_trueTracks.size()) != history.targetCount()
        || static_cast<int>(m_receiverTracks.size()) != history.receiverCount()
        || static_cast<int>(m_transmitterTracks.size()) != history.transmitterCount();
    if (fresh)
        rebuild(history);
    else if (history.generation() != m_generation)
        retrack(history);
    // Incremental: only the points beyond each path's pointCount() are appended.
    for (std::size_t j = 0; j < m_transmitterTracks.size(); ++j) {
        const std::vector<Vec2> &track = history.transmitterTrack(static_cast<int>(j));
        if (!m_transmitterTracks[j] && !track.empty() && track.back() != track.front()) {
            auto *item = new TrackPathItem(TrackPathItem::Role::TransmitterTrack, static_cast<int>(j));
            item->setBasePen(cosmeticPen(style::transmitter(), 1.5, Qt::DotLine));
            add(item);
            m_transmitterTracks[j] = item;
        }
        if (m_transmitterTracks[j])
            m_transmitterTracks[j]->appendFrom(track);
    }
    for (std::size_t i = 0; i < m_receiverTracks.size(); ++i)
        m_receiverTracks[i]->appendFrom(history.receiverTrack(static_cast<int>(i)));
    for (std::size_t t = 0; t < m_trueTracks.size(); ++t) {
        m_trueTracks[t]->appendFrom(history.trueTrack(static_cast<int>(t)));
        m_estimatedTracks[t]->appendFrom(history.estimatedTrack(static_cast<int>(t)));
    }
    updateMarkers(history);
    updateCovariance(history, sigma);
}

void TrackOverlay::updateMarkers(const RunHistory &history)
{
    auto sync = [this](std::vector<MarkerItem *> &items, const std::vector<Vec2> &points, MarkerItem::Shape first,
                       MarkerItem::Shape rest, const QColor &color) {
        if (points.size() < items.size())
            deleteAll(items);
        for (std::size_t k = items.size(); k < points.size(); ++k) {
            auto *marker = new MarkerItem(k == 0 ? first : rest, color);
            marker->setPos(toScene(points[k]));
            add(marker);
            items.push_back(marker);
        }
    };
    for (std::size_t i = 0; i < m_receiverMarkers.size(); ++i)
        sync(m_receiverMarkers[i], history.receiverMarkers(static_cast<int>(i)), MarkerItem::Shape::Cross,
             MarkerItem::Shape::Dot, style::receiverColor(static_cast<int>(i)));
    for (std::size_t t = 0; t < m_targetMarkers.size(); ++t)
        sync(m_targetMarkers[t], history.targetMarkers(static_cast<int>(t)), MarkerItem::Shape::SmallDot,
             MarkerItem::Shape::SmallDot, style::targetColor(static_cast<int>(t)));
}

void TrackOverlay::updateCovariance(const RunHistory &history, double sigma)
{
    const StepRecord &latest = history.latest();
    for (std::size_t t = 0; t < m_covariances.size(); ++t) {
        if (t >= latest.tracks.size()) {
            m_covariances[t]->setVisible(false);
            m_estimateMarkers[t]->setVisible(false);
            continue;
        }
        const TrackRecord &track = latest.tracks[t];
        const Vec2 estimate = positionOf(track.estimate);
        m_covariances[t]->setEllipse(estimate, track.covariance.topLeftCorner<2, 2>(), sigma);
        m_estimateMarkers[t]->setPos(toScene(estimate));
        m_estimateMarkers[t]->setVisible(estimate.allFinite());
    }
}

void TrackOverlay::setRangeChannels(const std::vector<RangeChannel> &channels)
{
    while (m_rangeEllipses.size() > channels.size()) {
        delete m_rangeEllipses.back();
        m_rangeEllipses.pop_back();
    }
    while (m_rangeEllipses.size() < channels.size()) {
        auto *item = new RangeEllipseItem;
        add(item);
        m_rangeEllipses.push_back(item);
    }
    for (std::size_t c = 0; c < channels.size(); ++c) {
        QColor color = channels[c].color;
        color.setAlpha(150);
        QPen pen = cosmeticPen(color, 1.1, Qt::CustomDashLine);
        pen.setDashPattern({7.0 / 1.1, 4.0 / 1.1}); // in pen widths: 7 px dash, 4 px gap
        m_rangeEllipses[c]->setBasePen(pen);
        if (m_pixelScale != 1.0)
            m_rangeEllipses[c]->setPixelScale(m_pixelScale);
        m_rangeEllipses[c]->setEllipse(channels[c].transmitterM, channels[c].receiverM, channels[c].targetM);
    }
}

void TrackOverlay::setPixelScale(double scale)
{
    m_pixelScale = scale;
    const QTransform t = QTransform::fromScale(scale, scale);
    auto paths = [scale](auto &items) {
        for (auto *item : items)
            if (item)
                item->setPixelScale(scale);
    };
    paths(m_trueTracks);
    paths(m_estimatedTracks);
    paths(m_receiverTracks);
    paths(m_transmitterTracks);
    paths(m_covariances);
    paths(m_rangeEllipses);
    for (MarkerItem *m : m_estimateMarkers)
        m->setTransform(t);
    for (auto &markers : m_receiverMarkers)
        for (MarkerItem *m : markers)
            m->setTransform(t);
    for (auto &markers : m_targetMarkers)
        for (MarkerItem *m : markers)
            m->setTransform(t);
}

QRectF TrackOverlay::bounds() const
{
    QRectF r;
    auto unite = [&r](const QRectF &b) {
        if (b.isNull())
            return;
        r = r.isNull() ? b : r.united(b);
    };
    for (const auto *list : {&m_trueTracks, &m_estimatedTracks, &m_receiverTracks, &m_transmitterTracks})
        for (const TrackPathItem *item : *list)
            if (item && item->pointCount() > 0)
                unite(item->path().controlPointRect());
    for (const CovarianceEllipseItem *item : m_covariances)
        if (item->isVisible())
            unite(item->path().controlPointRect());
    return r;
}

void TrackOverlay::appendSamples(std::vector<QPointF> &out, int perTrack) const
{
    for (const auto *list : {&m_trueTracks, &m_estimatedTracks, &m_receiverTracks, &m_transmitterTracks})
        for (const TrackPathItem *item : *list) {
            if (!item)
                continue;
            const QPainterPath &p = item->path();
            const int n = p.elementCount();
            const int stride = std::max(1, n / std::max(1, perTrack));
            for (int k = 0; k < n; k += stride)
                out.emplace_back(p.elementAt(k).x, p.elementAt(k).y);
        }
}

} // namespace msts::ui::map
