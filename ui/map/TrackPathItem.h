#pragma once
// A run track on the map (a target's true or estimated track, a UAV's or a moving transmitter's),
// grown point by point as the run goes.
#include "MapStyle.h"
#include "OverlayPathItem.h"

#include "model/Geometry.h"

#include <vector>

namespace msts::ui::map {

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

} // namespace msts::ui::map
