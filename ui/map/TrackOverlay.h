#pragma once
// The run overlays of the map: true and estimated target tracks, each UAV's (and moving
// transmitter's) track with its 300 s markers and start cross, the estimate's covariance ellipse
// and the bistatic range ellipses. One QGraphicsPathItem per track, grown incrementally from
// RunHistory::pointCount(); when RunHistory::generation() changes (the history was thinned) the
// same items take the thinned points and the markers stay - never one item per point, and no item
// is recreated per frame. Markers are blitted from a shared sprite on screen.
#include "EllipseItems.h"
#include "MarkerItem.h"
#include "TrackPathItem.h"

#include <QRectF>

#include <vector>

class QGraphicsItem;
class QGraphicsScene;

namespace msts::ui {
class RunHistory;
}

namespace msts::ui::map {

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
