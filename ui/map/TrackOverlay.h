#pragma once
// The run overlays of the map: true and estimated target tracks, each UAV's (and moving
// transmitter's) track with its 300 s markers and start cross, the estimate's covariance ellipse
// and the bistatic range ellipses. One QGraphicsPathItem per track, grown incrementally from
// RunHistory::pointCount(); when RunHistory::generation() changes (the history was thinned) the
// same items take the thinned points and the markers stay - never one item per point, and no item
// is recreated per frame. Markers are blitted from a shared sprite on screen.
#include "MapStyle.h"

#include "model/Geometry.h"

#include <QColor>
#include <QGraphicsPathItem>
#include <QPen>
#include <QPolygonF>
#include <QTransform>

#include <vector>

class QGraphicsScene;

namespace msts::ui {
class RunHistory;
}

namespace msts::ui::map {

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

class TrackPathItem final : public OverlayPathItem {
public:
    enum { Type = itemtype::TrackPath };
    enum class Role { TrueTrack, EstimatedTrack, ReceiverTrack, TransmitterTrack };
    TrackPathItem(Role role, int index);
    int type() const override { return Type; }
    Role role() const { return m_role; }
    int index() const { return m_index; } // target, receiver or transmitter index

    int pointCount() const { return m_pointCount; }
    // Appends the points of `points` beyond pointCount() (rebuilds if it shrank).
    void appendFrom(const std::vector<Vec2> &points);
    void rebuild(const std::vector<Vec2> &points);

private:
    Role m_role;
    int m_index;
    int m_pointCount = 0;
};

class CovarianceEllipseItem final : public OverlayPathItem {
public:
    enum { Type = itemtype::CovarianceEllipse };
    explicit CovarianceEllipseItem(int target);
    int type() const override { return Type; }
    int target() const { return m_target; }
    // The sigma-ellipse of a 2x2 position covariance (East-North, m^2) about centreM.
    void setEllipse(const Vec2 &centreM, const Mat2 &covarianceM2, double sigma);

private:
    int m_target;
};

// The ellipse of constant bistatic range d_t + d_r with foci transmitter and receiver.
class RangeEllipseItem final : public OverlayPathItem {
public:
    enum { Type = itemtype::RangeEllipse };
    RangeEllipseItem();
    int type() const override { return Type; }
    // Hides itself when the geometry is degenerate (the point lies on the baseline).
    void setEllipse(const Vec2 &transmitterM, const Vec2 &receiverM, const Vec2 &throughM);
};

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

// One bistatic channel for a range ellipse.
struct RangeChannel {
    Vec2 transmitterM = Vec2::Zero();
    Vec2 receiverM = Vec2::Zero();
    Vec2 targetM = Vec2::Zero();
    QColor color;
};

class TrackOverlay {
public:
    explicit TrackOverlay(QGraphicsScene *scene);
    ~TrackOverlay();
    TrackOverlay(const TrackOverlay &) = delete;
    TrackOverlay &operator=(const TrackOverlay &) = delete;

    // Brings the run overlays up to date with `history` (incrementally while its generation is
    // unchanged); an empty history clears them.
    void update(const RunHistory &history, double sigma);
    void clearRun();
    bool hasRun() const { return !m_trueTracks.empty(); }

    void setRangeChannels(const std::vector<RangeChannel> &channels); // empty: none
    void setPixelScale(double scale);

    // The tracks, markers and covariance ellipses, in scene coordinates.
    QRectF bounds() const;
    // Up to perTrack points of each track, in scene coordinates (to keep the legend off them).
    void appendSamples(std::vector<QPointF> &out, int perTrack) const;

private:
    void rebuild(const RunHistory &history);
    void retrack(const RunHistory &history);
    void updateMarkers(const RunHistory &history);
    void updateCovariance(const RunHistory &history, double sigma);
    void add(QGraphicsItem *item);

    QGraphicsScene *m_scene;
    int m_generation = -1;
    double m_pixelScale = 1.0;
    std::vector<TrackPathItem *> m_trueTracks;
    std::vector<TrackPathItem *> m_estimatedTracks;
    std::vector<TrackPathItem *> m_receiverTracks;
    std::vector<TrackPathItem *> m_transmitterTracks; // null until the transmitter moves
    std::vector<CovarianceEllipseItem *> m_covariances;
    std::vector<MarkerItem *> m_estimateMarkers;
    std::vector<std::vector<MarkerItem *>> m_receiverMarkers; // [0] is the start cross
    std::vector<std::vector<MarkerItem *>> m_targetMarkers;
    std::vector<RangeEllipseItem *> m_rangeEllipses;
};

} // namespace msts::ui::map
