#pragma once
// The run overlays of the map: true and estimated target tracks, each UAV's (and moving
// transmitter's) track with its 300 s markers and start cross, the estimate's covariance ellipse
// and the bistatic range ellipses. One QGraphicsPathItem per track, grown incrementally from
// RunHistory::pointCount() and rebuilt when RunHistory::generation() changes (the history was
// thinned or reset) - never one item per point.
#include "MapStyle.h"

#include "Geometry.h"

#include <QColor>
#include <QGraphicsPathItem>
#include <QPen>

#include <vector>

class QGraphicsScene;

namespace msts::ui {
class RunHistory;
}

namespace msts::ui::map {

// A path in scene metres drawn with a cosmetic (pixel-width) pen. Decoration only: it takes no
// mouse input, and its bounding rect and shape are cheap (no stroking of long paths).
class OverlayPathItem : public QGraphicsPathItem {
public:
    void setBasePen(const QPen &pen); // width in pixels
    void setPixelScale(double scale); // export: widths times `scale`
    void setOverlayPath(const QPainterPath &path);

    QRectF boundingRect() const override { return m_bounds; }
    QPainterPath shape() const override { return {}; }
    // Draws the path (one polyline or polygon) thinned to the device's pixels: zoomed out,
    // thousands of track points fall within a pixel, and stroking them all would dominate the frame.
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

protected:
    OverlayPathItem();

private:
    QPen m_basePen;
    double m_pixelScale = 1.0;
    QRectF m_bounds;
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
