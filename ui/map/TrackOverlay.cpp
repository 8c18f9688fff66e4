#include "TrackOverlay.h"

#include "MapCoordinates.h"
#include "RunHistory.h"

#include <QGraphicsScene>

#include <algorithm>
#include <cmath>

namespace msts::ui::map {
namespace {

template <typename T>
void deleteAll(std::vector<T *> &items)
{
    for (T *item : items)
        delete item; // may be null
    items.clear();
}

} // namespace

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
    const StepRecord &latest = history.shown();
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
