#include "model/ZoneGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace msts {
namespace {

constexpr double kRelativeTolerance = 1e-12; // of a point's magnitude: what counts as on the boundary

double cross(const Vec2 &a, const Vec2 &b) { return a.x() * b.y() - a.y() * b.x(); }

double boundaryTolerance(const Vec2 &p) { return kRelativeTolerance * (1.0 + p.cwiseAbs().maxCoeff()); }

// The point of segment [u, v] nearest to p.
Vec2 nearestOnSegment(const Vec2 &p, const Vec2 &u, const Vec2 &v)
{
    const Vec2 d = v - u;
    const double length2 = d.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - u).dot(d) / length2, 0.0, 1.0) : 0.0;
    return u + t * d;
}

// Crossing-number test; p must not be on the boundary.
bool insidePolygon(std::span<const Vec2> polygon, const Vec2 &p)
{
    bool inside = false;
    const std::size_t n = polygon.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2 &a = polygon[i];
        const Vec2 &b = polygon[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < x)
                inside = !inside;
        }
    }
    return inside;
}

// Distance from p to the polygon's boundary; with nearestEdge, the edge holding the nearest
// boundary point, and with atVertex whether that point is one of the edge's ends.
double boundaryDistance(std::span<const Vec2> polygon, const Vec2 &p, std::size_t *nearestEdge = nullptr,
                        bool *atVertex = nullptr, Vec2 *nearest = nullptr)
{
    double best = std::numeric_limits<double>::infinity();
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &u = polygon[i];
        const Vec2 d = polygon[(i + 1) % n] - u;
        const double length2 = d.squaredNorm();
        const double t = length2 > 0.0 ? (p - u).dot(d) / length2 : 0.0;
        const double clamped = std::clamp(t, 0.0, 1.0);
        const Vec2 q = u + clamped * d;
        const double distance = (p - q).norm();
        if (distance < best) {
            best = distance;
            if (nearestEdge)
                *nearestEdge = i;
            if (atVertex)
                *atVertex = t <= 0.0 || t >= 1.0;
            if (nearest)
                *nearest = q;
        }
    }
    return best;
}

// The parameters t in [0, 1] at which the segment a + t (b - a) meets the polygon's boundary,
// with 0 and 1, sorted: between two consecutive ones the segment is on one side.
std::vector<double> boundaryCrossings(std::span<const Vec2> polygon, const Vec2 &a, const Vec2 &b)
{
    std::vector<double> ts{0.0, 1.0};
    const Vec2 d = b - a;
    const double length2 = d.squaredNorm();
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &u = polygon[i];
        const Vec2 &v = polygon[(i + 1) % n];
        const Vec2 e = v - u;
        const double denominator = cross(d, e);
        if (std::abs(denominator) > 1e-15 * std::sqrt(length2 * e.squaredNorm())) {
            const double t = cross(u - a, e) / denominator;
            const double s = cross(u - a, d) / denominator;
            if (t >= 0.0 && t <= 1.0 && s >= 0.0 && s <= 1.0)
                ts.push_back(t);
        } else if (length2 > 0.0) { // parallel: the edge's ends where they lie on the segment
            for (const Vec2 &w : {u, v}) {
                const double t = (w - a).dot(d) / length2;
                if (t > 0.0 && t < 1.0)
                    ts.push_back(t);
            }
        }
    }
    std::sort(ts.begin(), ts.end());
    return ts;
}

// The side of every piece of the segment between consecutive crossings (its midpoint's) and of
// its ends: calls visit(side, point) for each until it returns false.
template <typename Visit> void visitSegmentSides(const Zone &zone, const Vec2 &a, const Vec2 &b, Visit visit)
{
    if (!visit(zoneSide(zone, a), a) || !visit(zoneSide(zone, b), b))
        return;
    const std::vector<double> ts = boundaryCrossings(zone.polygonM, a, b);
    for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
        if (ts[k + 1] - ts[k] <= 1e-12)
            continue;
        const Vec2 middle = a + (0.5 * (ts[k] + ts[k + 1])) * (b - a);
        if (!visit(zoneSide(zone, middle), middle))
            return;
    }
}

bool segmentsMeet(const Vec2 &a, const Vec2 &b, const Vec2 &c, const Vec2 &d)
{
    auto orientation = [](const Vec2 &p, const Vec2 &q, const Vec2 &r) {
        const double v = cross(q - p, r - p);
        return v > 0.0 ? 1 : v < 0.0 ? -1 : 0;
    };
    auto onSegment = [](const Vec2 &p, const Vec2 &q, const Vec2 &r) { // r on [p, q], given collinear
        return std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) && std::min(p.y(), q.y()) <= r.y() &&
               r.y() <= std::max(p.y(), q.y());
    };
    const int o1 = orientation(a, b, c), o2 = orientation(a, b, d), o3 = orientation(c, d, a),
              o4 = orientation(c, d, b);
    if (o1 != o2 && o3 != o4)
        return true;
    return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d)) || (o3 == 0 && onSegment(c, d, a)) ||
           (o4 == 0 && onSegment(c, d, b));
}

} // namespace

double segmentDistance(const Vec2 &p, const Vec2 &u, const Vec2 &v) { return (p - nearestOnSegment(p, u, v)).norm(); }

ZoneSide zoneSide(const Zone &zone, const Vec2 &p)
{
    const double tolerance = boundaryTolerance(p);
    if (zone.circle) {
        const double d = (p - zone.circle->centreM).norm() - zone.circle->radiusM;
        return d < -tolerance ? ZoneSide::Inside : d > tolerance ? ZoneSide::Outside : ZoneSide::Boundary;
    }
    if (boundaryDistance(zone.polygonM, p) <= tolerance)
        return ZoneSide::Boundary;
    return insidePolygon(zone.polygonM, p) ? ZoneSide::Inside : ZoneSide::Outside;
}

double signedDistance(const Zone &zone, const Vec2 &p, Vec2 *gradient)
{
    if (zone.circle) {
        const Vec2 offset = p - zone.circle->centreM;
        const double r = offset.norm();
        if (gradient)
            *gradient = r > 0.0 ? Vec2(offset / r) : Vec2(1.0, 0.0);
        return r - zone.circle->radiusM;
    }
    std::size_t edge = 0;
    bool atVertex = false;
    Vec2 nearest = p;
    const double d = boundaryDistance(zone.polygonM, p, &edge, &atVertex, &nearest);
    const bool inside = d > 0.0 && insidePolygon(zone.polygonM, p);
    if (gradient) {
        // Nearest to an edge's interior: the edge's outward normal, exactly (from p - nearest it
        // would be rounding noise near the edge). Nearest to a vertex: away from the vertex.
        if (atVertex && d > 0.0) {
            *gradient = (inside ? -1.0 : 1.0) * (p - nearest) / d;
        } else {
            const std::size_t n = zone.polygonM.size();
            const Vec2 e = zone.polygonM[(edge + 1) % n] - zone.polygonM[edge];
            const double orientation = signedArea(zone.polygonM) > 0.0 ? 1.0 : -1.0;
            *gradient = orientation * Vec2(e.y(), -e.x()).normalized();
        }
    }
    return inside ? -d : d;
}

bool segmentEnters(const Zone &zone, const Vec2 &a, const Vec2 &b)
{
    if (zone.circle) {
        const Vec2 &c = zone.circle->centreM;
        return segmentDistance(c, a, b) - zone.circle->radiusM < -boundaryTolerance(c) - boundaryTolerance(a);
    }
    bool enters = false;
    visitSegmentSides(zone, a, b, [&](ZoneSide side, const Vec2 &) {
        enters = side == ZoneSide::Inside;
        return !enters;
    });
    return enters;
}

bool segmentStaysInside(const Zone &zone, const Vec2 &a, const Vec2 &b)
{
    if (zone.circle) // convex: its ends decide
        return zoneSide(zone, a) != ZoneSide::Outside && zoneSide(zone, b) != ZoneSide::Outside;
    bool inside = true;
    visitSegmentSides(zone, a, b, [&](ZoneSide side, const Vec2 &) {
        inside = side != ZoneSide::Outside;
        return inside;
    });
    return inside;
}

double segmentClearance(const Zone &zone, const Vec2 &a, const Vec2 &b)
{
    if (zone.circle)
        return segmentDistance(zone.circle->centreM, a, b) - zone.circle->radiusM;
    // Entering: the deepest of the pieces' midpoints inside (each strictly inside) and of 65 samples.
    double deepest = 0.0;
    bool enters = false;
    visitSegmentSides(zone, a, b, [&](ZoneSide side, const Vec2 &point) {
        if (side == ZoneSide::Inside) {
            enters = true;
            deepest = std::min(deepest, signedDistance(zone, point));
        }
        return true;
    });
    if (enters) {
        for (int k = 0; k <= 64; ++k)
            deepest = std::min(deepest, signedDistance(zone, a + (k / 64.0) * (b - a)));
        return deepest;
    }
    // Outside (or on the boundary): the nearest approach of the segment and the edges.
    const std::span<const Vec2> polygon = zone.polygonM;
    const std::size_t n = polygon.size();
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &u = polygon[i];
        const Vec2 &v = polygon[(i + 1) % n];
        if (segmentsMeet(a, b, u, v))
            return 0.0;
        best = std::min({best, segmentDistance(u, a, b), segmentDistance(v, a, b), segmentDistance(a, u, v),
                         segmentDistance(b, u, v)});
    }
    return best;
}

BoundingDisc boundingDisc(const Zone &zone)
{
    if (zone.circle)
        return {zone.circle->centreM, zone.circle->radiusM};
    Vec2 lo = zone.polygonM.front();
    Vec2 hi = lo;
    for (const Vec2 &v : zone.polygonM) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    BoundingDisc disc{0.5 * (lo + hi), 0.0};
    for (const Vec2 &v : zone.polygonM)
        disc.radiusM = std::max(disc.radiusM, (v - disc.centreM).norm());
    return disc;
}

double signedArea(std::span<const Vec2> vertices)
{
    // Relative to the first vertex: far from the origin, absolute cross products of ~1e9 m^2
    // would drown a small polygon's area in their rounding.
    double twice = 0.0;
    const std::size_t n = vertices.size();
    for (std::size_t i = 1; i + 1 < n; ++i)
        twice += cross(vertices[i] - vertices[0], vertices[i + 1] - vertices[0]);
    return 0.5 * twice;
}

std::optional<std::string> polygonProblem(std::span<const Vec2> vertices)
{
    const std::size_t n = vertices.size();
    if (n < 3)
        return "needs at least 3 vertices (got " + std::to_string(n) + ")";
    for (std::size_t i = 0; i < n; ++i)
        if (vertices[i] == vertices[(i + 1) % n])
            return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " are the same point";
    // Edges i and j (j > i) may share only the vertex between them when adjacent.
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &a = vertices[i];
        const Vec2 &b = vertices[(i + 1) % n];
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vec2 &c = vertices[j];
            const Vec2 &d = vertices[(j + 1) % n];
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (!adjacent) {
                if (segmentsMeet(a, b, c, d))
                    return "edges " + std::to_string(i) + " and " + std::to_string(j) +
                           " meet: the polygon must not cross or touch itself";
                continue;
            }
            // Adjacent edges fold back onto each other when collinear and pointing apart less
            // than a straight angle, i.e. when the far end of one lies on the other.
            const Vec2 &shared = j == i + 1 ? b : a;
            const Vec2 &farFirst = j == i + 1 ? a : b;
            const Vec2 &farSecond = j == i + 1 ? d : c;
            if (cross(farFirst - shared, farSecond - shared) == 0.0 &&
                (farFirst - shared).dot(farSecond - shared) > 0.0)
                return "edges " + std::to_string(i) + " and " + std::to_string(j) + " fold back onto each other";
        }
    }
    double extent = 0.0;
    for (const Vec2 &v : vertices)
        extent = std::max(extent, (v - vertices.front()).norm());
    if (!(std::abs(signedArea(vertices)) > 1e-12 * extent * extent))
        return "has zero area";
    return std::nullopt;
}

} // namespace msts

namespace msts {

TurnCircle tightestTurnCircle(const Vec2 &positionM, double headingRad, double stepLengthM, double maxTurnRad, int side)
{
    const double half = 0.5 * std::min(maxTurnRad, kPi);
    const double radius = stepLengthM / (2.0 * std::sin(half));
    // The chain's tangent at the vertex bisects the arriving and the leaving step: heading + C/2
    // (left); the centre is a radius to its left.
    const double toCentre = headingRad + side * (half + 0.5 * kPi);
    return {positionM + radius * unitVector(toCentre), radius};
}

std::optional<int> discObstacle(const Airspace &airspace, const Vec2 &centreM, double radiusM, double toleranceM)
{
    for (std::size_t z = 0; z < airspace.noFly.size(); ++z)
        if (signedDistance(airspace.noFly[z], centreM) < radiusM - toleranceM)
            return static_cast<int>(z);
    if (airspace.keepIn && signedDistance(*airspace.keepIn, centreM) > -(radiusM - toleranceM))
        return kKeepInIndex;
    return std::nullopt;
}

} // namespace msts
