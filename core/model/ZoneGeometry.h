#pragma once
// The geometry of the airspace's zones (MODEL.md 11.1): where a point is, how far it is from a
// zone's boundary, and whether a receiver's straight step enters a no-fly zone or leaves the
// keep-in area. The boundary belongs to neither side: a point on it is allowed everywhere.
#include "model/Airspace.h"

#include <optional>
#include <span>
#include <string>

namespace msts {

enum class ZoneSide { Inside, Boundary, Outside };

// Which side of the zone's boundary p is on. A point within kBoundaryToleranceM of the boundary
// (relative to its magnitude) counts as on it, so that rounding never puts a point that a policy
// placed exactly on the boundary inside.
ZoneSide zoneSide(const Zone &zone, const Vec2 &p);

// Distance from p to the zone's boundary, negative inside and positive outside; with gradient,
// also its gradient with respect to p (a unit vector; on the boundary, the outward normal).
double signedDistance(const Zone &zone, const Vec2 &p, Vec2 *gradient = nullptr);

// The least distance from p to the segment [u, v].
double segmentDistance(const Vec2 &p, const Vec2 &u, const Vec2 &v);

// True when some point of the segment [a, b] is strictly inside the zone (a no-fly test).
bool segmentEnters(const Zone &zone, const Vec2 &a, const Vec2 &b);
// True when every point of the segment [a, b] is inside the zone or on its boundary (a keep-in
// test).
bool segmentStaysInside(const Zone &zone, const Vec2 &a, const Vec2 &b);

// The smallest signed distance from the segment [a, b] to the zone: its distance to the zone when
// it stays outside, 0 when it touches the boundary, and negative when it enters (then minus the
// depth of the deepest of its sampled points).
double segmentClearance(const Zone &zone, const Vec2 &a, const Vec2 &b);

// A disc that holds the whole zone (its bounding box's centre, the farthest vertex): a quick test
// that a zone is out of a receiver's reach.
struct BoundingDisc {
    Vec2 centreM = Vec2::Zero();
    double radiusM = 0.0;
};
BoundingDisc boundingDisc(const Zone &zone);

// What is wrong with a polygon's vertices, in words ("edges 1 and 3 cross"), or nothing: at least
// 3 vertices, no repeated consecutive vertex, no two edges meeting other than adjacent ones at
// their shared vertex, and a non-zero area.
std::optional<std::string> polygonProblem(std::span<const Vec2> vertices);

// The polygon's signed area (positive when its vertices run counter-clockwise).
double signedArea(std::span<const Vec2> vertices);

} // namespace msts

namespace msts {

// The circle a receiver traces when, from `position` with heading headingRad, it turns by its
// largest turn C every step of length L = V dt (side +1: to the left, -1: to the right): the
// vertices of that regular polygon lie on a circle of radius L / (2 sin(C / 2)), and its steps
// (chords) inside it. A receiver whose disc is clear can circle there for ever (MODEL.md 11.2).
struct TurnCircle {
    Vec2 centreM = Vec2::Zero();
    double radiusM = 0.0;
};
TurnCircle tightestTurnCircle(const Vec2 &positionM, double headingRad, double stepLengthM, double maxTurnRad,
                              int side);

// The index of the first no-fly zone the disc reaches into (the boundary allowed), -1 for the
// keep-in area when the disc leaves it, or nothing when the disc is clear. Within toleranceM the
// disc counts as clear, so that a receiver circling on a disc that touches a zone stays feasible
// after the rounding of its steps.
inline constexpr int kKeepInIndex = -1;
std::optional<int> discObstacle(const Airspace &airspace, const Vec2 &centreM, double radiusM,
                                double toleranceM = 1e-6);

} // namespace msts
