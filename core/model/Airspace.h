#pragma once
// The airspace of a scenario (MODEL.md 11.1, FORMATS.md "Airspace"): no-fly zones the mobile
// receivers' steps must stay out of, an optional keep-in area they must stay inside, and a least
// distance between any two of them. All empty or zero by default: the paper has none.
#include "model/Geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace msts {

struct ZoneCircle {
    Vec2 centreM = Vec2::Zero();
    double radiusM = 1000.0;

    bool operator==(const ZoneCircle &) const = default;
};

// A circle or a simple polygon (vertices in the plane, either orientation). Exactly one of
// circle and polygonM is set: a zone with a circle ignores polygonM.
struct Zone {
    std::string name;
    std::optional<ZoneCircle> circle;
    std::vector<Vec2> polygonM;

    bool isCircle() const { return circle.has_value(); }
    bool operator==(const Zone &) const = default;
};

struct Airspace {
    std::vector<Zone> noFly;
    std::optional<Zone> keepIn;
    double minSeparationM = 0.0; // 0: off

    // True when nothing constrains the receivers (the paper's case).
    bool empty() const { return noFly.empty() && !keepIn && minSeparationM <= 0.0; }
    bool operator==(const Airspace &) const = default;
};

} // namespace msts
