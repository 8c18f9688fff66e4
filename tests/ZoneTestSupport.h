#pragma once
// Zones for the airspace tests, and the tests' own plane geometry (written independently of
// core/model/ZoneGeometry, which it checks): the distance to a segment and the crossing-number
// test of a point in a polygon.
#include "model/Scenario.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace msts::test {

inline Zone circleZone(const std::string &name, const Vec2 &centreM, double radiusM)
{
    Zone z;
    z.name = name;
    z.circle = ZoneCircle{centreM, radiusM};
    return z;
}

inline Zone polygonZone(const std::string &name, std::vector<Vec2> vertices)
{
    Zone z;
    z.name = name;
    z.polygonM = std::move(vertices);
    return z;
}

inline double distanceToSegment(const Vec2 &p, const Vec2 &a, const Vec2 &b)
{
    const Vec2 ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

// Crossing number (even-odd rule); p must not be on the boundary.
inline bool insidePolygon(const std::vector<Vec2> &poly, const Vec2 &p)
{
    bool inside = false;
    const std::size_t n = poly.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 &a = poly[i];
        const Vec2 &b = poly[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < x)
                inside = !inside;
        }
    }
    return inside;
}

} // namespace msts::test
