#include "TrackPathItem.h"

#include "MapCoordinates.h"

#include <QPainterPath>

namespace msts::ui::map {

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

} // namespace msts::ui::map
