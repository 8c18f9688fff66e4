// Zone geometry (model/ZoneGeometry.h, MODEL.md 11.1) checked against derivations that share no code
// with it: a winding-number point-in-polygon (the implementation counts crossings), a point-to-segment
// distance by cases on the foot of the perpendicular (the implementation clamps a parameter), dense
// sampling of boundaries and of segments, central finite differences, and areas worked out by hand.
// Coordinates are realistic (zones of 1 to 10 km up to 1e5 m from the origin), and every random case
// comes from a seeded std::mt19937_64, so a failure reproduces.
#include "model/ZoneGeometry.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

using namespace msts;

Q_DECLARE_METATYPE(msts::Zone)
Q_DECLARE_METATYPE(std::vector<msts::Vec2>)

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Far above the implementation's boundary band (1e-12 of a coordinate's magnitude, 1e-7 m at 1e5 m)
// and far below anything a policy cares about: a point this deep is inside, whatever the rounding.
constexpr double kClearlyM = 1e-6;

// ---- Independent reference geometry -------------------------------------------------------------

// Squared distance from p to the segment [u, v], by cases on where the perpendicular's foot falls.
double refSegmentDistance2(double px, double py, double ux, double uy, double vx, double vy)
{
    const double ex = vx - ux, ey = vy - uy;
    const double ax = px - ux, ay = py - uy;
    if (ex * ax + ey * ay <= 0.0) // behind u
        return ax * ax + ay * ay;
    const double bx = px - vx, by = py - vy;
    if (ex * bx + ey * by >= 0.0) // beyond v
        return bx * bx + by * by;
    const double c = ex * ay - ey * ax; // |e| times the distance to the line
    return c * c / (ex * ex + ey * ey);
}

double refSegmentDistance(const Vec2 &p, const Vec2 &u, const Vec2 &v)
{
    return std::sqrt(refSegmentDistance2(p.x(), p.y(), u.x(), u.y(), v.x(), v.y()));
}

// Signed distance and winding number in one pass (Sunday's winding number: +1 for an upward edge
// with p on its left, -1 for a downward edge with p on its right).
double refPolygonSignedDistance(const std::vector<Vec2> &poly, const Vec2 &p, int *windingOut = nullptr)
{
    const std::size_t n = poly.size();
    const double px = p.x(), py = p.y();
    double best = kInf;
    int winding = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double ux = poly[i].x(), uy = poly[i].y();
        const double vx = poly[(i + 1) % n].x(), vy = poly[(i + 1) % n].y();
        best = std::min(best, refSegmentDistance2(px, py, ux, uy, vx, vy));
        const double left = (vx - ux) * (py - uy) - (px - ux) * (vy - uy);
        if (uy <= py) {
            if (vy > py && left > 0.0)
                ++winding;
        } else if (vy <= py && left < 0.0) {
            --winding;
        }
    }
    if (windingOut)
        *windingOut = winding;
    const double d = std::sqrt(best);
    return winding != 0 ? -d : d;
}

double refSignedDistance(const Zone &zone, const Vec2 &p)
{
    if (zone.circle)
        return std::hypot(p.x() - zone.circle->centreM.x(), p.y() - zone.circle->centreM.y()) - zone.circle->radiusM;
    return refPolygonSignedDistance(zone.polygonM, p);
}

// The nearest boundary feature of a polygon (feature 2i: vertex i, 2i+1: the inside of edge i), its
// foot, and the distance to the nearest boundary point that is not that foot (the medial axis is
// where the two are equal).
struct Nearest {
    double distance = kInf;
    int feature = -1;
    Vec2 foot = Vec2::Zero();
    double otherDistance = kInf;
};

// Edge i's nearest point to p and which feature it is.
Nearest refEdgeFoot(const std::vector<Vec2> &poly, int i, const Vec2 &p)
{
    const int n = int(poly.size());
    const Vec2 &u = poly[i];
    const Vec2 &v = poly[(i + 1) % n];
    const Vec2 e = v - u;
    Nearest c;
    if (e.dot(p - u) <= 0.0) {
        c.feature = 2 * i;
        c.foot = u;
    } else if (e.dot(p - v) >= 0.0) {
        c.feature = 2 * ((i + 1) % n);
        c.foot = v;
    } else {
        c.feature = 2 * i + 1;
        c.foot = u + e * (e.dot(p - u) / e.squaredNorm());
    }
    c.distance = (p - c.foot).norm();
    return c;
}

Nearest refNearestFeature(const std::vector<Vec2> &poly, const Vec2 &p)
{
    const int n = int(poly.size());
    Nearest best;
    for (int i = 0; i < n; ++i) {
        const Nearest c = refEdgeFoot(poly, i, p);
        if (c.distance < best.distance)
            best = c;
    }
    for (int i = 0; i < n; ++i) {
        const Nearest c = refEdgeFoot(poly, i, p);
        if ((c.foot - best.foot).norm() > 1e-6)
            best.otherDistance = std::min(best.otherDistance, c.distance);
    }
    return best;
}

// Twice the area by the trapezoid rule, each edge against the first vertex's height (not the
// implementation's cross products of absolute positions).
double refTwiceArea(const std::vector<Vec2> &poly)
{
    double twice = 0.0;
    const double y0 = poly.front().y();
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 &u = poly[i];
        const Vec2 &v = poly[(i + 1) % poly.size()];
        twice -= (v.x() - u.x()) * ((u.y() - y0) + (v.y() - y0));
    }
    return twice;
}

// The outward unit normal of edge i: the side on which a point just off the edge's middle is not
// inside by the winding number.
Vec2 refOutwardNormal(const std::vector<Vec2> &poly, std::size_t i)
{
    const Vec2 &u = poly[i];
    const Vec2 &v = poly[(i + 1) % poly.size()];
    const Vec2 left = Vec2(-(v - u).y(), (v - u).x()).normalized();
    int winding = 0;
    refPolygonSignedDistance(poly, 0.5 * (u + v) + 1e-3 * left, &winding);
    return winding != 0 ? Vec2(-left) : left;
}

// ---- Zones under test ---------------------------------------------------------------------------

Zone circleZone(Vec2 centre, double radius)
{
    Zone z;
    z.name = "circle";
    z.circle = ZoneCircle{centre, radius};
    return z;
}

Zone polygonZone(std::vector<Vec2> vertices)
{
    Zone z;
    z.name = "polygon";
    z.polygonM = std::move(vertices);
    return z;
}

// Vertices given in km relative to an origin in metres.
std::vector<Vec2> placedKm(std::initializer_list<std::pair<double, double>> km, Vec2 origin)
{
    std::vector<Vec2> v;
    for (const auto &[x, y] : km)
        v.push_back(origin + 1000.0 * Vec2(x, y));
    return v;
}

std::vector<Vec2> reversed(std::vector<Vec2> v)
{
    std::reverse(v.begin(), v.end());
    return v;
}

std::vector<Vec2> regularPolygon(Vec2 centre, double radius, int n, double phase)
{
    std::vector<Vec2> v;
    for (int k = 0; k < n; ++k) {
        const double a = phase + 2.0 * std::numbers::pi * k / n;
        v.push_back(centre + radius * Vec2(std::cos(a), std::sin(a)));
    }
    return v;
}

std::vector<Vec2> starPolygon(Vec2 centre, double outer, double inner, int points, double phase)
{
    std::vector<Vec2> v;
    for (int k = 0; k < 2 * points; ++k) {
        const double a = phase + std::numbers::pi * k / points;
        v.push_back(centre + (k % 2 == 0 ? outer : inner) * Vec2(std::cos(a), std::sin(a)));
    }
    return v;
}

struct NamedZone {
    const char *name;
    Zone zone;
};

std::vector<NamedZone> testZones()
{
    return {
        {"circle 3 km", circleZone({41250.5, -20375.25}, 3000.0)},
        {"circle 1 km far out", circleZone({-95123.4, 96007.8}, 1000.0)},
        {"circle 10 km", circleZone({60000.0, 85000.0}, 10000.0)},
        {"triangle 26 deg tip CCW", polygonZone(placedKm({{0, 0}, {9, 1.2}, {1.5, 3.7}}, {88000.3, 12000.7}))},
        {"square CW", polygonZone(reversed(regularPolygon({-70000.0, -25000.0}, 1414.2, 4, 0.3)))},
        {"L CCW", polygonZone(placedKm({{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}}, {82000.0, -37000.0}))},
        {"L CW",
         polygonZone(reversed(placedKm({{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}}, {-40000.5, 30000.25})))},
        {"star 5 CCW", polygonZone(starPolygon({-60000.0, 90000.0}, 5000.0, 2000.0, 5, 0.3))},
        {"star 7 CW", polygonZone(reversed(starPolygon({20000.0, -80000.0}, 4000.0, 1500.0, 7, 1.1)))},
        {"64-gon r 4 km", polygonZone(regularPolygon({30000.0, 70000.0}, 4000.0, 64, 0.1))},
        // A 60 m slot: a 2 km step can cross it between two samples of a coarse test.
        {"U with slot CW",
         polygonZone(reversed(placedKm({{0, 0}, {3, 0}, {3, 3}, {1.53, 3}, {1.53, 0.8}, {1.47, 0.8}, {1.47, 3}, {0, 3}},
                                       {50000.0, 50000.0})))},
    };
}

void addZoneRows()
{
    QTest::addColumn<Zone>("zone");
    QTest::addColumn<int>("seed");
    int seed = 0;
    for (const NamedZone &z : testZones())
        QTest::newRow(z.name) << z.zone << 1000 + 17 * seed++;
}

// ---- Random cases -------------------------------------------------------------------------------

struct Random {
    explicit Random(int seed) : engine(std::uint64_t(seed)) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(engine); }
    double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
    Vec2 direction()
    {
        const double a = uniform(0.0, 2.0 * std::numbers::pi);
        return {std::cos(a), std::sin(a)};
    }
    std::mt19937_64 engine;
};

Vec2 rotated(const Vec2 &v, double angle)
{
    return {std::cos(angle) * v.x() - std::sin(angle) * v.y(), std::sin(angle) * v.x() + std::cos(angle) * v.y()};
}

struct Box {
    Vec2 lo, hi;
};

Box zoneBox(const Zone &zone)
{
    if (zone.circle) {
        const Vec2 r = Vec2::Constant(zone.circle->radiusM);
        return {zone.circle->centreM - r, zone.circle->centreM + r};
    }
    Box b{zone.polygonM.front(), zone.polygonM.front()};
    for (const Vec2 &v : zone.polygonM) {
        b.lo = b.lo.cwiseMin(v);
        b.hi = b.hi.cwiseMax(v);
    }
    return b;
}

Vec2 randomInBox(const Zone &zone, Random &rng, double grow = 0.3)
{
    const Box b = zoneBox(zone);
    const Vec2 margin = grow * (b.hi - b.lo);
    return {rng.uniform(b.lo.x() - margin.x(), b.hi.x() + margin.x()),
            rng.uniform(b.lo.y() - margin.y(), b.hi.y() + margin.y())};
}

// A point on the boundary, uniform along it.
Vec2 randomBoundaryPoint(const Zone &zone, Random &rng)
{
    if (zone.circle)
        return zone.circle->centreM + zone.circle->radiusM * rng.direction();
    const std::vector<Vec2> &poly = zone.polygonM;
    double perimeter = 0.0;
    for (std::size_t i = 0; i < poly.size(); ++i)
        perimeter += (poly[(i + 1) % poly.size()] - poly[i]).norm();
    double s = rng.uniform(0.0, perimeter);
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 &u = poly[i];
        const Vec2 &v = poly[(i + 1) % poly.size()];
        const double length = (v - u).norm();
        if (s <= length || i + 1 == poly.size())
            return u + std::min(s / length, 1.0) * (v - u);
        s -= length;
    }
    return poly.front();
}

// Half the points uniform around the zone, half within 1e-4 m to 1 km of its boundary.
Vec2 randomPoint(const Zone &zone, Random &rng)
{
    if (rng.uniform(0.0, 1.0) < 0.5)
        return randomInBox(zone, rng);
    return randomBoundaryPoint(zone, rng) + rng.logUniform(1e-4, 1000.0) * rng.direction();
}

// A step of 10 m to 2 km: across a vertex or a circle's rim nearly along the boundary (corner and
// chord cuts, both ends outside, and near misses), centred near the boundary, starting near it, or
// anywhere around the zone.
std::pair<Vec2, Vec2> randomSegment(const Zone &zone, Random &rng)
{
    const double length = rng.logUniform(10.0, 2000.0);
    const Vec2 d = rng.direction();
    const double mode = rng.uniform(0.0, 4.0);
    if (mode >= 2.5) { // nearly along the boundary at a corner or across a circle's rim: cuts both ways
        if (zone.circle) {
            // The chord at depth delta is 2 sqrt(2 r delta) long: up to twice the step's length.
            const double r = zone.circle->radiusM;
            const Vec2 n = rng.direction();
            const double depth = rng.logUniform(1e-4, length * length / (4.0 * r) + 1e-3);
            const Vec2 middle = zone.circle->centreM + (r - depth) * n;
            const Vec2 t = rotated(Vec2(-n.y(), n.x()), rng.uniform(-0.01, 0.01));
            return {middle - 0.5 * length * t, middle + 0.5 * length * t};
        }
        // Across a vertex, perpendicular to its bisector give or take most of the angle that still
        // crosses both edges, inside or outside the vertex.
        const std::vector<Vec2> &poly = zone.polygonM;
        const std::size_t n = poly.size(), i = std::size_t(rng.uniform(0.0, double(n))) % n;
        const Vec2 u1 = (poly[(i + n - 1) % n] - poly[i]).normalized(), u2 = (poly[(i + 1) % n] - poly[i]).normalized();
        const Vec2 bisector = (u1 + u2).normalized();
        const double slack = 0.5 * std::numbers::pi - 0.5 * std::acos(std::clamp(u1.dot(u2), -1.0, 1.0));
        const Vec2 middle =
            poly[i] + (rng.uniform(0.0, 1.0) < 0.5 ? 1.0 : -1.0) * rng.logUniform(1e-4, 0.1 * length) * bisector;
        const Vec2 t = rotated(Vec2(-bisector.y(), bisector.x()), rng.uniform(-0.8, 0.8) * slack);
        const double before = rng.uniform(0.1, 0.9) * length; // the vertex anywhere along the step
        return {middle - before * t, middle + (length - before) * t};
    }
    if (mode < 1.0) {
        const Vec2 middle = randomBoundaryPoint(zone, rng) + rng.uniform(0.0, 0.3 * length) * rng.direction();
        return {middle - 0.5 * length * d, middle + 0.5 * length * d};
    }
    const Vec2 a = mode < 2.0 ? Vec2(randomBoundaryPoint(zone, rng) + rng.uniform(0.0, 1500.0) * rng.direction())
                              : randomInBox(zone, rng);
    return {a, a + length * d};
}

// ---- Brute force along a segment ----------------------------------------------------------------

enum class Verdict { Yes, No, Unknown };

// The reference signed distance at `intervals + 1` evenly spaced points of [a, b]. The signed
// distance is 1-Lipschitz, so between two samples it is at least their value minus spacing / 2:
// a sample below -kClearlyM proves the segment enters, a minimum above spacing / 2 proves it stays
// out, and in between the samples cannot tell (a cut shallower than the spacing).
struct Sampled {
    double minSd = kInf;
    double maxSd = -kInf;
    double spacing = 0.0;
    int evaluated = 0;
};

// The minimum and maximum over all the samples are those of evaluating every one (to rounding), but
// samples that cannot change them are skipped: from a sample of value v, the next
// (min(v - min, max - v) / spacing) samples lie strictly between the extremes found so far
// (Lipschitz again). A coarse pass first makes those extremes good early.
Sampled sampleSegment(const Zone &zone, const Vec2 &a, const Vec2 &b, int intervals = 10000)
{
    Sampled s;
    s.spacing = (b - a).norm() / intervals;
    const auto at = [&](int k) {
        ++s.evaluated;
        const double t = double(k) / intervals;
        const double d = refSignedDistance(zone, (1.0 - t) * a + t * b);
        s.minSd = std::min(s.minSd, d);
        s.maxSd = std::max(s.maxSd, d);
        return d;
    };
    for (int k = 0; k < intervals; k += 100)
        at(k);
    at(intervals);
    for (int k = 0; k <= intervals;) {
        const double d = at(k);
        const double reach = s.spacing > 0.0 ? std::min(d - s.minSd, s.maxSd - d) / s.spacing : 0.0;
        k += int(std::clamp(reach, 1.0, double(intervals) + 1.0));
    }
    return s;
}

// Branch and bound on f = sign * (reference signed distance) along [a, b], given its values fa and fb
// at the ends: being 1-Lipschitz, f is at least (fa + fb - length) / 2 on the piece, and pieces where
// that bound does not decide are halved (at most `depth` times, within a budget of evaluations).
// This decides cases far shallower than any fixed sampling (a 0.1 mm cut of a 2 km step).
struct Refinement {
    const Zone &zone;
    double sign;
    int budget = 20000;

    double f(const Vec2 &p)
    {
        --budget;
        return sign * refSignedDistance(zone, p);
    }
    // True when f > floor all along the piece.
    bool above(const Vec2 &a, const Vec2 &b, double floor, double fa, double fb, int depth = 48)
    {
        if (fa <= floor || fb <= floor)
            return false;
        if (0.5 * (fa + fb - (b - a).norm()) > floor)
            return true;
        if (depth == 0 || budget <= 0)
            return false;
        const Vec2 m = 0.5 * (a + b);
        const double fm = f(m);
        return above(a, m, floor, fa, fm, depth - 1) && above(m, b, floor, fm, fb, depth - 1);
    }
    // True when some point of the piece has f < ceiling (found, not merely bounded).
    bool below(const Vec2 &a, const Vec2 &b, double ceiling, double fa, double fb, int depth = 48)
    {
        if (fa < ceiling || fb < ceiling)
            return true;
        if (0.5 * (fa + fb - (b - a).norm()) >= ceiling || depth == 0 || budget <= 0)
            return false;
        const Vec2 m = 0.5 * (a + b);
        const double fm = f(m);
        return below(a, m, ceiling, fa, fm, depth - 1) || below(m, b, ceiling, fm, fb, depth - 1);
    }
};

// Whether the step goes below the boundary (sign +1: enters the zone; sign -1: leaves it) by more
// than kClearlyM, stays above it by more than kClearlyM, or neither (it touches the boundary).
Verdict refinedVerdict(const Zone &zone, double sign, const Vec2 &a, const Vec2 &b)
{
    Refinement r{zone, sign};
    const double fa = r.f(a), fb = r.f(b);
    if (r.below(a, b, -kClearlyM, fa, fb))
        return Verdict::Yes;
    return r.above(a, b, kClearlyM, fa, fb) ? Verdict::No : Verdict::Unknown;
}

// The step provably stays out of the zone (sign +1) or inside it (sign -1), by more than kClearlyM.
bool provenClear(const Zone &zone, double sign, const Vec2 &a, const Vec2 &b)
{
    return refinedVerdict(zone, sign, a, b) == Verdict::No;
}

Verdict sampledEnters(const Sampled &s)
{
    return s.minSd < -kClearlyM ? Verdict::Yes : s.minSd - 0.5 * s.spacing > kClearlyM ? Verdict::No : Verdict::Unknown;
}

Verdict sampledLeaves(const Sampled &s)
{
    return s.maxSd > kClearlyM ? Verdict::Yes : s.maxSd + 0.5 * s.spacing < -kClearlyM ? Verdict::No : Verdict::Unknown;
}

// ---- Reporting ----------------------------------------------------------------------------------

QString str(const Vec2 &p) { return QStringLiteral("(%1, %2)").arg(p.x(), 0, 'g', 17).arg(p.y(), 0, 'g', 17); }

QString str(double v) { return QString::number(v, 'g', 17); }

// Counts failures and keeps the first one's description for the message.
struct Failures {
    int count = 0;
    QString first;
    void add(const QString &what)
    {
        if (count++ == 0)
            first = what;
    }
    QByteArray message(const QString &summary) const
    {
        return (summary + QStringLiteral("; %1 failed").arg(count) +
                (count ? QStringLiteral(", first: ") + first : QString()))
            .toUtf8();
    }
};

const char *sideName(ZoneSide s)
{
    return s == ZoneSide::Inside ? "Inside" : s == ZoneSide::Outside ? "Outside" : "Boundary";
}

} // namespace

class TestZoneGeometry : public QObject {
    Q_OBJECT

  private slots:
    // zoneSide and signedDistance at random points against the winding number and the reference
    // distance.
    void sideAndDistance_data() { addZoneRows(); }
    void sideAndDistance()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        Random rng(seed);
        Failures side, distance;
        int inside = 0, outside = 0, nearBand = 0;
        const int points = 3000;
        for (int k = 0; k < points; ++k) {
            const Vec2 p = randomPoint(zone, rng);
            const double expected = refSignedDistance(zone, p);
            const double got = signedDistance(zone, p);
            if (std::abs(got - expected) > 1e-8)
                distance.add(str(p) + " expected " + str(expected) + " got " + str(got));
            if (std::abs(expected) < kClearlyM) { // the boundary band: tested with exact boundary points
                ++nearBand;
                continue;
            }
            const ZoneSide want = expected < 0.0 ? ZoneSide::Inside : ZoneSide::Outside;
            (want == ZoneSide::Inside ? inside : outside)++;
            const ZoneSide s = zoneSide(zone, p);
            if (s != want)
                side.add(str(p) + " expected " + sideName(want) + " got " + sideName(s));
        }
        const QString counts = QStringLiteral("%1 points: %2 inside, %3 outside, %4 in the 1e-6 m band")
                                   .arg(points)
                                   .arg(inside)
                                   .arg(outside)
                                   .arg(nearBand);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(side.count == 0, side.message("zoneSide, " + counts));
        QVERIFY2(distance.count == 0, distance.message("signedDistance within 1e-8 m, " + counts));
        QVERIFY2(inside > 400 && outside > 400 && nearBand < 10, qPrintable(counts));
    }

    // Points exactly on the boundary are on it (allowed); 1 mm off it they are on the side the
    // reference normal says, at signed distance +-1 mm; on the boundary the gradient is the outward
    // normal.
    void boundaryPoints_data() { addZoneRows(); }
    void boundaryPoints()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        Random rng(seed);
        Failures onIt, offIt, normal;
        int checked = 0;
        double worstNormal = 0.0;
        const auto checkOn = [&](const Vec2 &q, const Vec2 &outward) {
            ++checked;
            Vec2 g;
            const double d = signedDistance(zone, q, &g);
            if (zoneSide(zone, q) != ZoneSide::Boundary || std::abs(d) > 1e-7)
                onIt.add(str(q) + ": " + sideName(zoneSide(zone, q)) + ", signed distance " + str(d));
            if (outward.norm() > 0.0 && (g - outward).norm() > 1e-9) {
                worstNormal = std::max(worstNormal, (g - outward).norm());
                normal.add(str(q) + ": gradient " + str(g) + " outward normal " + str(outward));
            }
            for (const double offset : {1e-3, -1e-3}) {
                if (outward.norm() == 0.0)
                    break;
                const Vec2 p = q + offset * outward;
                const ZoneSide want = offset > 0.0 ? ZoneSide::Outside : ZoneSide::Inside;
                const double dp = signedDistance(zone, p);
                if (zoneSide(zone, p) != want || std::abs(dp - offset) > 1e-8)
                    offIt.add(str(p) + " (" + str(offset) + " along the normal): " + sideName(zoneSide(zone, p)) +
                              ", signed distance " + str(dp));
            }
        };
        if (zone.circle) {
            for (int k = 0; k < 400; ++k) {
                const Vec2 n = rng.direction();
                checkOn(zone.circle->centreM + zone.circle->radiusM * n, n);
            }
        } else {
            const std::vector<Vec2> &poly = zone.polygonM;
            for (std::size_t i = 0; i < poly.size(); ++i) {
                const Vec2 outward = refOutwardNormal(poly, i);
                checkOn(poly[i], Vec2::Zero()); // a vertex has no single normal: only on the boundary

                for (int k = 0; k < 30; ++k) {
                    const double t = rng.uniform(0.05, 0.95);
                    checkOn(poly[i] + t * (poly[(i + 1) % poly.size()] - poly[i]), outward);
                }
            }
        }
        const QString counts = QStringLiteral("%1 boundary points").arg(checked);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(onIt.count == 0, onIt.message("on the boundary, " + counts));
        QVERIFY2(offIt.count == 0, offIt.message("1 mm off the boundary, " + counts));
        const QByteArray normalMessage = normal.message(
            QStringLiteral("gradient on the boundary (worst |gradient - normal| %1), ").arg(worstNormal) + counts);
        // On a slanted edge a point constructed on it is ~1e-11 m off (rounding): its gradient must
        // still be the edge's outward normal, not (p - nearest) / d, a direction of rounding noise.
        QVERIFY2(normal.count == 0, normalMessage.constData());
        QVERIFY2(checked >= 90, qPrintable(counts));
    }

    // |signedDistance| against the boundary sampled at 20000 points per edge (or 160000 around a
    // circle), which also validates the reference distance used everywhere else.
    void distanceAgainstDenseBoundary_data() { addZoneRows(); }
    void distanceAgainstDenseBoundary()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        Random rng(seed);
        std::vector<double> xs, ys;
        if (zone.circle) {
            const int n = 160000;
            for (int k = 0; k < n; ++k) {
                const double a = 2.0 * std::numbers::pi * k / n;
                xs.push_back(zone.circle->centreM.x() + zone.circle->radiusM * std::cos(a));
                ys.push_back(zone.circle->centreM.y() + zone.circle->radiusM * std::sin(a));
            }
        } else {
            const std::vector<Vec2> &poly = zone.polygonM;
            for (std::size_t i = 0; i < poly.size(); ++i) {
                const Vec2 &u = poly[i];
                const Vec2 &v = poly[(i + 1) % poly.size()];
                const int n = 20000;
                for (int k = 0; k < n; ++k) {
                    xs.push_back(u.x() + (double(k) / n) * (v.x() - u.x()));
                    ys.push_back(u.y() + (double(k) / n) * (v.y() - u.y()));
                }
            }
        }
        Failures implementation, reference;
        const int points = 5;
        for (int k = 0; k < points; ++k) {
            const Vec2 p = randomPoint(zone, rng);
            double sampled2 = kInf;
            for (std::size_t i = 0; i < xs.size(); ++i) {
                const double dx = p.x() - xs[i], dy = p.y() - ys[i];
                sampled2 = std::min(sampled2, dx * dx + dy * dy);
            }
            const double sampled = std::sqrt(sampled2);
            // A sample lies within half a spacing of the true nearest point, along the boundary.
            double spacing;
            if (zone.circle) {
                spacing = (p - zone.circle->centreM).norm() * 2.0 * std::numbers::pi / double(xs.size());
            } else {
                spacing = 0.0;
                const std::vector<Vec2> &poly = zone.polygonM;
                for (std::size_t i = 0; i < poly.size(); ++i)
                    spacing = std::max(spacing, (poly[(i + 1) % poly.size()] - poly[i]).norm() / 20000.0);
            }
            const auto check = [&](Failures &f, double distance) {
                if (!(distance <= sampled + 1e-9 && sampled <= distance + 0.5 * spacing + 1e-9))
                    f.add(str(p) + ": |distance| " + str(distance) + ", sampled " + str(sampled));
            };
            check(implementation, std::abs(signedDistance(zone, p)));
            check(reference, std::abs(refSignedDistance(zone, p)));
        }
        const QString counts = QStringLiteral("%1 points against %2 boundary samples").arg(points).arg(xs.size());
        QVERIFY2(reference.count == 0, reference.message("reference distance, " + counts));
        QVERIFY2(implementation.count == 0, implementation.message("signedDistance, " + counts));
    }

    // The gradient of signedDistance against central differences with a 1 mm step, away from the
    // boundary (1 cm) and from the medial axis (where the nearest boundary point jumps).
    void gradientMatchesFiniteDifferences_data() { addZoneRows(); }
    void gradientMatchesFiniteDifferences()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        Random rng(seed);
        const double h = 1e-3;
        Failures fd, unit, analytic;
        int checked = 0, skipped = 0;
        const int points = zone.polygonM.size() > 16 ? 400 : 1000; // the 64-gon's reference is slow under ASan
        for (int k = 0; k < points; ++k) {
            const Vec2 p = randomPoint(zone, rng);
            const Vec2 stencil[4] = {p + Vec2(h, 0), p - Vec2(h, 0), p + Vec2(0, h), p - Vec2(0, h)};
            bool skip = std::abs(refSignedDistance(zone, p)) < 1e-2;
            if (zone.circle) {
                skip = skip || (p - zone.circle->centreM).norm() < 1.0;
            } else {
                const Nearest nearest = refNearestFeature(zone.polygonM, p);
                skip = skip || nearest.otherDistance - nearest.distance < 1e-3;
                for (const Vec2 &s : stencil)
                    skip = skip || refNearestFeature(zone.polygonM, s).feature != nearest.feature;
            }
            if (skip) {
                ++skipped;
                continue;
            }
            ++checked;
            Vec2 g;
            signedDistance(zone, p, &g);
            const Vec2 numeric((signedDistance(zone, stencil[0]) - signedDistance(zone, stencil[1])) / (2 * h),
                               (signedDistance(zone, stencil[2]) - signedDistance(zone, stencil[3])) / (2 * h));
            if ((g - numeric).norm() > 1e-6)
                fd.add(str(p) + ": gradient " + str(g) + ", central differences " + str(numeric));
            if (std::abs(g.norm() - 1.0) > 1e-12)
                unit.add(str(p) + ": |gradient| " + str(g.norm()));
            if (zone.circle && (g - (p - zone.circle->centreM).normalized()).norm() > 1e-12)
                analytic.add(str(p) + ": gradient " + str(g));
        }
        const QString counts = QStringLiteral("%1 points checked, %2 skipped").arg(checked).arg(skipped);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(fd.count == 0, fd.message("finite differences, " + counts));
        QVERIFY2(unit.count == 0, unit.message("unit gradient, " + counts));
        QVERIFY2(analytic.count == 0, analytic.message("radial gradient, " + counts));
        QVERIFY2(checked > points * 8 / 10, qPrintable(counts));
        if (zone.circle) { // at the centre the gradient is undefined but must still be a unit vector
            Vec2 g;
            QCOMPARE(signedDistance(zone, zone.circle->centreM, &g), -zone.circle->radiusM);
            QVERIFY2(std::abs(g.norm() - 1.0) < 1e-12, qPrintable(str(g)));
        }
    }

    // segmentEnters (a no-fly test) and segmentStaysInside (a keep-in test) against 10000 samples
    // along random steps of 10 m to 2 km, most of them near or across the boundary. Where the samples
    // cannot decide (a cut shallower than their spacing), the branch and bound does.
    void segmentsAgainstSampling_data() { addZoneRows(); }
    void segmentsAgainstSampling()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        Random rng(seed);
        Failures failures[2];
        int yes[2] = {}, no[2] = {}, refined[2] = {}, touching[2] = {};
        int cuts = 0;    // both ends outside and yet inside in between: the corner/chord a step must not cut
        int samples = 0; // evaluated, of 10001 per step
        const int segments = 150;
        for (int k = 0; k < segments; ++k) {
            const auto [a, b] = randomSegment(zone, rng);
            const Sampled s = sampleSegment(zone, a, b);
            samples += s.evaluated;
            const QString where = str(a) + " -> " + str(b) + QStringLiteral(" (%1 m)").arg((b - a).norm());
            const bool endsOutside = refSignedDistance(zone, a) > kClearlyM && refSignedDistance(zone, b) > kClearlyM;
            // [0]: enters (a no-fly zone); [1]: leaves (a keep-in area), i.e. !segmentStaysInside.
            const Verdict sampled[2] = {sampledEnters(s), sampledLeaves(s)};
            const bool got[2] = {segmentEnters(zone, a, b), !segmentStaysInside(zone, a, b)};
            const char *name[2] = {"segmentEnters", "!segmentStaysInside"};
            for (int q = 0; q < 2; ++q) {
                Verdict v = sampled[q];
                if (v == Verdict::Unknown) {
                    v = refinedVerdict(zone, q == 0 ? 1.0 : -1.0, a, b);
                    if (v != Verdict::Unknown)
                        ++refined[q];
                }
                if (v == Verdict::Unknown) { // within 1e-6 m of the boundary: either answer is right
                    ++touching[q];
                    continue;
                }
                (v == Verdict::Yes ? yes : no)[q]++;
                if (q == 0 && v == Verdict::Yes && endsOutside)
                    ++cuts;
                if (got[q] != (v == Verdict::Yes))
                    failures[q].add(where +
                                    QStringLiteral(": expected %1, %2 %3 (sampled extremes %4, %5%6)")
                                        .arg(v == Verdict::Yes ? "yes" : "no", name[q], got[q] ? "true" : "false")
                                        .arg(s.minSd)
                                        .arg(s.maxSd)
                                        .arg(sampled[q] == Verdict::Unknown ? ", refined" : ""));
            }
        }
        const QString counts = QStringLiteral("%1 steps (%2 samples evaluated); enters: %3 yes (%4 with both ends "
                                              "outside), %5 no, %6 decided only by refinement, %7 touching; leaves: "
                                              "%8 yes, %9 no, %10 refined, %11 touching")
                                   .arg(segments)
                                   .arg(samples)
                                   .arg(yes[0])
                                   .arg(cuts)
                                   .arg(no[0])
                                   .arg(refined[0])
                                   .arg(touching[0])
                                   .arg(yes[1])
                                   .arg(no[1])
                                   .arg(refined[1])
                                   .arg(touching[1]);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(failures[0].count == 0, failures[0].message("segmentEnters, " + counts));
        QVERIFY2(failures[1].count == 0, failures[1].message("segmentStaysInside, " + counts));
        // The random steps must exercise both answers and the cuts, and nearly all must be decided.
        QVERIFY2(yes[0] >= 30 && no[0] >= 30 && cuts >= 10 && yes[1] >= 30 && no[1] >= 10, qPrintable(counts));
        QVERIFY2(touching[0] + touching[1] <= 4, qPrintable(counts));
    }

    // The key case of MODEL.md 11.1: a step whose ends are both outside but which cuts a corner.
    // For every convex vertex, a chord across the corner perpendicular to its bisector, at a depth
    // of 0.1 mm to 100 m (far below what sampling resolves: the chord's middle is a known inside
    // point); the same chord mirrored outside the vertex must not enter. For every reflex vertex
    // the keep-in analogue: a chord with both ends inside cutting the notch must leave.
    void cornerCuts_data() { addZoneRows(); }
    void cornerCuts()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        if (zone.circle)
            QSKIP("a circle has no corners (its chords are in circleSegments)");
        Random rng(seed);
        const std::vector<Vec2> &poly = zone.polygonM;
        const std::size_t n = poly.size();
        Failures cut, mirrored, notch, inNotch, clearance;
        int cutCases = 0, mirroredCases = 0, notchCases = 0, inNotchCases = 0, unresolved = 0;
        double shallowestCut = kInf;
        const std::size_t stride = (n + 15) / 16; // at most 16 vertices of the 64-gon (the sanitized run is slow)
        for (std::size_t i = 0; i < n; i += stride) {
            const Vec2 &v = poly[i];
            const Vec2 u1 = (poly[(i + n - 1) % n] - v).normalized();
            const Vec2 u2 = (poly[(i + 1) % n] - v).normalized();
            const double halfAngle = 0.5 * std::acos(std::clamp(u1.dot(u2), -1.0, 1.0));
            const Vec2 bisector = (u1 + u2).normalized(); // into the smaller angle between the edges
            const Vec2 across(-bisector.y(), bisector.x());
            // The smaller angle is the inside at a convex vertex and the outside at a reflex one.
            const bool convex = refSignedDistance(zone, v + 1e-3 * bisector) < 0.0;
            for (const double depth : {1e-4, 1e-3, 1e-2, 1.0, 100.0}) {
                const double along = depth / std::sin(halfAngle); // from the vertex along the bisector
                const double halfChord = along * std::tan(halfAngle);
                const double halfLength = halfChord + rng.uniform(5.0, 300.0);
                for (const double side : {1.0, -1.0}) { // across the smaller angle, or mirrored
                    const Vec2 middle = v + side * along * bisector;
                    const Vec2 a = middle - halfLength * across;
                    const Vec2 b = middle + halfLength * across;
                    const QString where = QStringLiteral("vertex %1, depth %2, side %3: ").arg(i).arg(depth).arg(side) +
                                          str(a) + " -> " + str(b);
                    const double sdA = refSignedDistance(zone, a), sdB = refSignedDistance(zone, b);
                    const double sdMiddle = refSignedDistance(zone, 0.5 * (a + b));
                    if (side > 0.0 && convex) {
                        // Both ends outside, the middle depth inside (other edges may be nearer).
                        if (!(sdA > kClearlyM && sdB > kClearlyM && sdMiddle < -0.5 * depth)) {
                            ++unresolved;
                            continue;
                        }
                        ++cutCases;
                        shallowestCut = std::min(shallowestCut, -sdMiddle);
                        if (!segmentEnters(zone, a, b))
                            cut.add(where + ": middle " + str(-sdMiddle) + " m inside, segmentEnters false");
                        if (segmentStaysInside(zone, a, b))
                            cut.add(where + ": ends outside, segmentStaysInside true");
                        const double c = segmentClearance(zone, a, b);
                        if (c > 0.0)
                            clearance.add(where + ": cuts " + str(-sdMiddle) + " m deep, clearance " + str(c));
                    } else if (side > 0.0) { // reflex: the chord crosses the notch outside the zone
                        if (!(sdA < -kClearlyM && sdB < -kClearlyM && sdMiddle > 0.5 * depth)) {
                            ++unresolved;
                            continue;
                        }
                        ++notchCases;
                        if (segmentStaysInside(zone, a, b))
                            notch.add(where + ": middle " + str(sdMiddle) + " m outside, segmentStaysInside true");
                        if (!segmentEnters(zone, a, b))
                            notch.add(where + ": ends inside, segmentEnters false");
                    } else {
                        if (convex) { // beyond the vertex: clear of the zone unless another part is near
                            if (!provenClear(zone, 1.0, a, b)) {
                                ++unresolved;
                                continue;
                            }
                            ++mirroredCases;
                            if (segmentEnters(zone, a, b))
                                mirrored.add(where + ": clear of the zone, segmentEnters true");
                        } else { // inside, across the reflex vertex's interior
                            if (!provenClear(zone, -1.0, a, b)) {
                                ++unresolved;
                                continue;
                            }
                            ++inNotchCases;
                            if (!segmentStaysInside(zone, a, b))
                                inNotch.add(where + ": inside the zone, segmentStaysInside false");
                        }
                    }
                }
            }
        }
        const QString counts =
            QStringLiteral("%1 corner cuts (shallowest %2 m), %3 mirrored, %4 notch cuts, %5 across a reflex "
                           "vertex inside, %6 not applicable")
                .arg(cutCases)
                .arg(shallowestCut)
                .arg(mirroredCases)
                .arg(notchCases)
                .arg(inNotchCases)
                .arg(unresolved);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(cut.count == 0, cut.message("corner cut, " + counts));
        QVERIFY2(mirrored.count == 0, mirrored.message("mirrored corner, " + counts));
        QVERIFY2(notch.count == 0, notch.message("notch cut, " + counts));
        QVERIFY2(inNotch.count == 0, inNotch.message("across a reflex vertex inside, " + counts));
        QVERIFY2(clearance.count == 0, clearance.message("clearance of a corner cut, " + counts));
        QVERIFY2(cutCases >= 15 && mirroredCases >= 15, qPrintable(counts));
    }

    // Steps through a vertex into the zone, the outside part longer than the inside one (so the
    // middle of the whole step is outside): the step enters whatever the rounding at the vertex.
    void segmentsThroughVertex_data() { addZoneRows(); }
    void segmentsThroughVertex()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        if (zone.circle)
            QSKIP("a circle has no vertices");
        Random rng(seed);
        const std::vector<Vec2> &poly = zone.polygonM;
        const std::size_t n = poly.size();
        Failures f;
        int cases = 0, unresolved = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const Vec2 &v = poly[i];
            const Vec2 u1 = (poly[(i + n - 1) % n] - v).normalized();
            const Vec2 u2 = (poly[(i + 1) % n] - v).normalized();
            double a1 = std::atan2(u1.y(), u1.x());
            double a2 = std::atan2(u2.y(), u2.x());
            if (a2 < a1)
                a2 += 2.0 * std::numbers::pi;
            // The inside of the vertex's wedge is the arc from u1 to u2 counter-clockwise or the other one.
            const double mid = 0.5 * (a1 + a2);
            if (refSignedDistance(zone, v + 1e-2 * Vec2(std::cos(mid), std::sin(mid))) > 0.0) {
                std::swap(a1, a2);
                a2 += 2.0 * std::numbers::pi;
            }
            for (int k = 0; k < 8; ++k) {
                const double t = rng.uniform(0.1, 0.9);
                const Vec2 d(std::cos(a1 + t * (a2 - a1)), std::sin(a1 + t * (a2 - a1)));
                const Vec2 a = v - rng.uniform(200.0, 1500.0) * d;
                const Vec2 b = v + rng.uniform(1.0, 150.0) * d;
                // Half a metre past the vertex the step is inside (a witness; a reflex vertex's far
                // side may be inside too, and then a is not outside).
                const double witness = refSignedDistance(zone, v + 0.5 * d);
                if (!(refSignedDistance(zone, a) > kClearlyM && witness < -kClearlyM)) {
                    ++unresolved;
                    continue;
                }
                ++cases;
                if (!segmentEnters(zone, a, b))
                    f.add(QStringLiteral("vertex %1: ").arg(i) + str(a) + " -> " + str(b) + ": 0.5 m past the vertex " +
                          str(-witness) + " m inside, segmentEnters false");
            }
        }
        const QString counts =
            QStringLiteral("%1 steps through a vertex, %2 not applicable").arg(cases).arg(unresolved);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(f.count == 0, f.message(counts));
        QVERIFY2(cases >= 4 * int(n), qPrintable(counts));
    }

    // Steps on the boundary are allowed: along an edge (no-fly: does not enter; keep-in: stays
    // inside), ending exactly on the boundary from outside or from inside, and zero-length steps.
    void segmentsOnTheBoundary_data() { addZoneRows(); }
    void segmentsOnTheBoundary()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        Random rng(seed);
        Failures along, ending, still;
        int alongCases = 0, endingCases = 0, unresolved = 0;
        // Along the boundary: sub-segments of an edge and whole edges; for a circle, the tangent.
        if (!zone.circle) {
            const std::vector<Vec2> &poly = zone.polygonM;
            const std::size_t stride = (poly.size() + 15) / 16; // at most 16 edges of the 64-gon
            for (std::size_t i = 0; i < poly.size(); i += stride) {
                const Vec2 &u = poly[i];
                const Vec2 &v = poly[(i + 1) % poly.size()];
                for (int k = 0; k < 5; ++k) {
                    double t1 = rng.uniform(0.0, 1.0), t2 = rng.uniform(0.0, 1.0);
                    if (k == 0)
                        t1 = 0.0, t2 = 1.0;
                    const Vec2 a = k == 0 ? u : Vec2(u + t1 * (v - u));
                    const Vec2 b = k == 0 ? v : Vec2(u + t2 * (v - u));
                    ++alongCases;
                    const double c = segmentClearance(zone, a, b);
                    if (segmentEnters(zone, a, b) || !segmentStaysInside(zone, a, b) || std::abs(c) > 1e-7)
                        along.add(QStringLiteral("edge %1: ").arg(i) + str(a) + " -> " + str(b) + ": enters " +
                                  (segmentEnters(zone, a, b) ? "true" : "false") + ", stays inside " +
                                  (segmentStaysInside(zone, a, b) ? "true" : "false") + ", clearance " + str(c));
                }
            }
        }
        // Ending on the boundary along its normal, from outside and from inside. The step is clear
        // of the rest of the boundary when its far end is exactly its length away from it (the disc
        // of that radius holds every point of the step's own discs).
        for (int k = 0; k < 150; ++k) {
            Vec2 q, outward;
            if (zone.circle) {
                outward = rng.direction();
                q = zone.circle->centreM + zone.circle->radiusM * outward;
            } else {
                const std::vector<Vec2> &poly = zone.polygonM;
                const std::size_t i = std::size_t(rng.uniform(0.0, double(poly.size()))) % poly.size();
                q = poly[i] + rng.uniform(0.02, 0.98) * (poly[(i + 1) % poly.size()] - poly[i]);
                outward = refOutwardNormal(poly, i);
            }
            const double length = rng.logUniform(1.0, 1000.0);
            for (const double side : {1.0, -1.0}) {
                const Vec2 far = q + side * length * outward;
                if (std::abs(std::abs(refSignedDistance(zone, far)) - length) > 1e-7 * length) {
                    ++unresolved;
                    continue;
                }
                ++endingCases;
                const bool fromOutside = side > 0.0;
                for (const auto &[a, b] : {std::pair{far, q}, std::pair{q, far}}) {
                    const bool e = segmentEnters(zone, a, b), s = segmentStaysInside(zone, a, b);
                    if (e != !fromOutside || s != !fromOutside)
                        ending.add(str(a) + " -> " + str(b) + (fromOutside ? " (outside)" : " (inside)") + ": enters " +
                                   (e ? "true" : "false") + ", stays inside " + (s ? "true" : "false"));
                }
                const double c = segmentClearance(zone, far, q);
                if (fromOutside && std::abs(c) > 1e-7)
                    ending.add(str(far) + " -> " + str(q) + ": touches, clearance " + str(c));
            }
        }
        // A zero-length step is its point.
        for (int k = 0; k < 100; ++k) {
            const Vec2 p = randomPoint(zone, rng);
            const double sd = refSignedDistance(zone, p);
            if (std::abs(sd) < kClearlyM)
                continue;
            if (segmentEnters(zone, p, p) != (sd < 0.0) || segmentStaysInside(zone, p, p) != (sd < 0.0))
                still.add(str(p) + " at " + str(sd));
        }
        const QString counts = QStringLiteral("%1 along an edge, %2 ending on the boundary, %3 not clear of the "
                                              "rest of the boundary")
                                   .arg(alongCases)
                                   .arg(endingCases)
                                   .arg(unresolved);
        qInfo("%s", qPrintable(counts));
        QVERIFY2(along.count == 0, along.message("along an edge, " + counts));
        QVERIFY2(ending.count == 0, ending.message("ending on the boundary, " + counts));
        QVERIFY2(still.count == 0, still.message("zero-length steps"));
        QVERIFY2(endingCases >= 200, qPrintable(counts));
    }

    // A circle's chords, tangents and near-misses, analytically: a tangent step touches (allowed),
    // a chord 0.1 mm deep enters, a step 0.1 mm off the circle does not; a chord stays inside.
    void circleSegments_data() { addZoneRows(); }
    void circleSegments()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        if (!zone.circle)
            QSKIP("circles only");
        Random rng(seed);
        const Vec2 c = zone.circle->centreM;
        const double r = zone.circle->radiusM;
        Failures f;
        int cases = 0;
        for (int k = 0; k < 500; ++k) {
            const Vec2 n = rng.direction();
            const Vec2 t(-n.y(), n.x());
            const double before = rng.logUniform(5.0, 1000.0), after = rng.logUniform(5.0, 1000.0);
            struct Case {
                const char *what;
                double offset; // of the step's line from the circle, outward
                bool enters;
            };
            for (const Case &k2 : {Case{"tangent", 0.0, false}, Case{"0.1 mm inside", -1e-4, true},
                                   Case{"0.1 mm outside", 1e-4, false}, Case{"10 m inside", -10.0, true}}) {
                const Vec2 foot = c + (r + k2.offset) * n;
                // Beyond the chord, so that both ends are outside.
                const double halfChord = std::sqrt(std::max(0.0, r * r - (r + k2.offset) * (r + k2.offset)));
                const Vec2 a = foot - (halfChord + before) * t, b = foot + (halfChord + after) * t;
                ++cases;
                const double clearance = segmentClearance(zone, a, b);
                if (segmentEnters(zone, a, b) != k2.enters || segmentStaysInside(zone, a, b) ||
                    std::abs(clearance - k2.offset) > 1e-8)
                    f.add(QString(k2.what) + " " + str(a) + " -> " + str(b) + ": enters " +
                          (segmentEnters(zone, a, b) ? "true" : "false") + ", clearance " + str(clearance));
            }
            // A chord between two points of the circle: inside (keep-in) and entering (no-fly).
            const Vec2 e1 = c + r * n, e2 = c + r * rng.direction();
            ++cases;
            if ((e1 - e2).norm() > 1.0 && (!segmentStaysInside(zone, e1, e2) || !segmentEnters(zone, e1, e2)))
                f.add("chord " + str(e1) + " -> " + str(e2));
        }
        QVERIFY2(f.count == 0, f.message(QStringLiteral("%1 circle steps").arg(cases)));
    }

    // segmentClearance against the minimum of the reference signed distance over 10000 samples:
    // equal to it within the sampling resolution when the step stays out, <= 0 when it enters
    // (and never deeper than the samples allow); exact for a circle.
    void clearanceAgainstSampling_data() { addZoneRows(); }
    void clearanceAgainstSampling()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        Random rng(seed);
        Failures outside, entering, circle, strict;
        int outsideCases = 0, enteringCases = 0, refined = 0, undecided = 0;
        const int segments = 80;
        for (int k = 0; k < segments; ++k) {
            const auto [a, b] = randomSegment(zone, rng);
            const Sampled s = sampleSegment(zone, a, b);
            const double c = msts::segmentClearance(zone, a, b);
            const QString where = str(a) + " -> " + str(b) + ": clearance " + str(c) + ", sampled minimum " +
                                  str(s.minSd) + " (spacing " + str(s.spacing) + ")";
            if (zone.circle) {
                const double exact = refSegmentDistance(zone.circle->centreM, a, b) - zone.circle->radiusM;
                if (std::abs(c - exact) > 1e-8)
                    circle.add(where + ", exact " + str(exact));
            }
            Verdict v = sampledEnters(s);
            if (v == Verdict::Unknown && (v = refinedVerdict(zone, 1.0, a, b)) != Verdict::Unknown)
                ++refined;
            switch (v) {
            case Verdict::No:
                ++outsideCases;
                if (!(c <= s.minSd + 1e-8 && c >= s.minSd - 0.5 * s.spacing - 1e-8))
                    outside.add(where);
                break;
            case Verdict::Yes:
                ++enteringCases;
                if (!(c <= 0.0 && c >= s.minSd - 0.5 * s.spacing - 1e-8))
                    entering.add(where);
                if (!(c < 0.0))
                    strict.add(where);
                break;
            case Verdict::Unknown:
                ++undecided;
                break;
            }
        }
        const QString counts =
            QStringLiteral("%1 steps: %2 outside, %3 entering (%4 of them decided only by refinement), %5 touching")
                .arg(segments)
                .arg(outsideCases)
                .arg(enteringCases)
                .arg(refined)
                .arg(undecided);
        QVERIFY2(outside.count == 0, outside.message("staying out, " + counts));
        QVERIFY2(entering.count == 0, entering.message("entering, " + counts));
        // Not asserted here (see clearanceOfShallowCut): the implementation's 65 samples miss shallow
        // cuts, and then an entering step's clearance is 0 instead of negative.
        qInfo("%s; clearance 0 for %d entering steps", qPrintable(counts), strict.count);
        QVERIFY2(circle.count == 0, circle.message("circle, exact, " + counts));
        QVERIFY2(outsideCases >= 15 && enteringCases >= 15 && undecided <= 2, qPrintable(counts));
    }

    // A step that cuts a square's corner 1 mm deep, the corner 300 m along a 1 km step: the header
    // promises a negative clearance when the step enters (minus the deepest sampled point's depth).
    void clearanceOfShallowCut()
    {
        const Vec2 corner(92000.0, 92000.0);
        const Zone zone = polygonZone({{90000.0, 90000.0}, {92000.0, 90000.0}, corner, {90000.0, 92000.0}});
        const Vec2 middle = corner - Vec2(1e-3, 1e-3);       // 1 mm from both edges
        const Vec2 along = Vec2(1.0, -1.0) / std::sqrt(2.0); // across the corner
        const Vec2 a = middle - 300.0 * along, b = middle + 700.0 * along;
        QCOMPARE(refSignedDistance(zone, a) > 0.0 && refSignedDistance(zone, b) > 0.0, true);
        QVERIFY(std::abs(refSignedDistance(zone, a + 0.3 * (b - a)) + 1e-3) < 1e-9); // 1 mm deep on the step
        QVERIFY(segmentEnters(zone, a, b));
        const double c = msts::segmentClearance(zone, a, b);
        QVERIFY2(c <= 0.0, qPrintable(str(c)));
        QVERIFY2(c < 0.0, qPrintable("clearance " + str(c) + " for a step that cuts 1 mm deep"));
    }

    // The bounding disc holds the circle, every vertex and random boundary points, and is the one
    // the header describes (the bounding box's centre, the farthest vertex).
    void boundingDiscHoldsZone_data() { addZoneRows(); }
    void boundingDiscHoldsZone()
    {
        QFETCH(Zone, zone);
        QFETCH(int, seed);
        Random rng(seed);
        const BoundingDisc disc = msts::boundingDisc(zone);
        if (zone.circle) {
            QCOMPARE(disc.centreM, zone.circle->centreM);
            QCOMPARE(disc.radiusM, zone.circle->radiusM);
            return;
        }
        const Box box = zoneBox(zone);
        const Vec2 centre = 0.5 * (box.lo + box.hi);
        QVERIFY2((disc.centreM - centre).norm() < 1e-9, qPrintable(str(disc.centreM) + " vs " + str(centre)));
        double farthest = 0.0;
        for (const Vec2 &v : zone.polygonM) {
            farthest = std::max(farthest, (v - centre).norm());
            QVERIFY2((v - disc.centreM).norm() <= disc.radiusM, qPrintable(str(v)));
        }
        QVERIFY2(std::abs(disc.radiusM - farthest) < 1e-9, qPrintable(str(disc.radiusM) + " vs " + str(farthest)));
        int outside = 0;
        for (int k = 0; k < 2000; ++k)
            outside += (randomBoundaryPoint(zone, rng) - disc.centreM).norm() > disc.radiusM * (1.0 + 1e-15);
        QVERIFY2(outside == 0, qPrintable(QStringLiteral("%1 of 2000 boundary points outside the disc").arg(outside)));
    }

    // Valid and invalid polygons; the verdict does not depend on the first vertex or the orientation.
    void polygonValidity_data()
    {
        QTest::addColumn<std::vector<Vec2>>("vertices");
        QTest::addColumn<bool>("valid");
        using V = std::vector<Vec2>;
        const auto row = [](const char *name, V v, bool valid) { QTest::newRow(name) << v << valid; };
        row("triangle", V{{0, 0}, {4, 0}, {0, 3}}, true);
        row("square CCW", V{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, true);
        row("square CW", V{{0, 0}, {0, 1}, {1, 1}, {1, 0}}, true);
        row("L (non-convex)", V{{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}}, true);
        row("star", starPolygon({-60000.0, 90000.0}, 5000.0, 2000.0, 5, 0.3), true);
        row("64-gon", regularPolygon({30000.0, 70000.0}, 4000.0, 64, 0.1), true);
        row("straight-angle vertex", V{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}, true);
        row("10 m triangle far out", V{{99999.37, -99998.71}, {100009.37, -99998.71}, {100003.1, -99990.2}}, true);
        row("1 mm sliver", V{{0, 0}, {1000, 0}, {500, 1e-3}}, true);
        row("no vertex", V{}, false);
        row("1 vertex", V{{1, 2}}, false);
        row("2 vertices", V{{0, 0}, {1000, 0}}, false);
        row("bowtie", V{{0, 0}, {2, 2}, {2, 0}, {0, 2}}, false);
        row("pentagram", V{{1, 0}, {-0.809, -0.588}, {0.309, 0.951}, {0.309, -0.951}, {-0.809, 0.588}}, false);
        row("touches itself at a vertex", V{{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}, false);
        row("vertex on another edge", V{{0, 0}, {6, 0}, {6, 4}, {3, 0}, {0, 4}}, false);
        row("repeated consecutive vertex", V{{0, 0}, {1, 0}, {1, 0}, {1, 1}, {0, 1}}, false);
        row("closing vertex repeated", V{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}}, false);
        row("collinear triangle", V{{0, 0}, {1, 1}, {2, 2}}, false);
        row("collinear, middle first", V{{1, 1}, {0, 0}, {2, 2}}, false);
        row("collinear quadrilateral", V{{0, 0}, {1, 0}, {3, 0}, {2, 0}}, false);
        row("folded triangle", V{{0, 0}, {2, 0}, {1, 0}}, false);
        row("fold-back spike", V{{0, 0}, {4, 0}, {4, 4}, {2, 4}, {2, 6}, {2, 5}, {0, 4}}, false);
        // Collinear to rounding far from the origin: the reference area of these doubles is
        // 1.5e-12 m^2, a tenth of the zero-area threshold (1e-12 of the extent squared, 1.6e-11 m^2);
        // signedArea says -2.4e-7 m^2.
        row("collinear far out",
            V{{46577.403648039559, -46763.226324230753},
              {46577.003694823157, -46761.293595600429},
              {46576.603741606756, -46759.360866970113}},
            false);
    }
    void polygonValidity()
    {
        QFETCH(std::vector<Vec2>, vertices);
        QFETCH(bool, valid);
        const auto verdict = [](const std::vector<Vec2> &v) {
            const std::optional<std::string> problem = msts::polygonProblem(v);
            return problem ? QString::fromStdString(*problem) : QString();
        };
        const QString problem = verdict(vertices);
        if (QByteArray(QTest::currentDataTag()) == "collinear far out") {
            const double extent = (vertices[2] - vertices[0]).norm();
            QVERIFY(std::abs(0.5 * refTwiceArea(vertices)) < 0.1 * 1e-12 * extent * extent); // collinear indeed
        }
        QVERIFY2(problem.isEmpty() == valid, qPrintable("polygonProblem: '" + problem + "'"));
        // The same polygon from every first vertex and in both orientations.
        for (std::size_t shift = 0; shift < vertices.size(); ++shift) {
            std::vector<Vec2> v = vertices;
            std::rotate(v.begin(), v.begin() + std::ptrdiff_t(shift), v.end());
            for (int pass = 0; pass < 2; ++pass) {
                const QString p = verdict(v);
                QVERIFY2(
                    p.isEmpty() == valid,
                    qPrintable(
                        QStringLiteral("shift %1, %2: '%3'").arg(shift).arg(pass ? "reversed" : "as given").arg(p)));
                std::reverse(v.begin(), v.end());
            }
        }
    }

    // Every zone of these tests is a valid polygon (else the other tests would test nonsense).
    void testZonesAreValid()
    {
        for (const NamedZone &z : testZones())
            if (!z.zone.circle)
                QVERIFY2(!msts::polygonProblem(z.zone.polygonM), z.name);
    }

    // Areas worked out by hand (shoelace on paper) and their sign by orientation.
    void areaByHand_data()
    {
        QTest::addColumn<std::vector<Vec2>>("vertices");
        QTest::addColumn<double>("area");
        QTest::addColumn<double>("tolerance");
        using V = std::vector<Vec2>;
        const V triangle{{0, 0}, {4, 0}, {0, 3}};
        const V l{{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}}; // 6 x 2 + 2 x 3 = 18
        QTest::newRow("triangle CCW") << triangle << 6.0 << 0.0;
        QTest::newRow("triangle CW") << reversed(triangle) << -6.0 << 0.0;
        QTest::newRow("L CCW") << l << 18.0 << 0.0;
        QTest::newRow("L CW") << reversed(l) << -18.0 << 0.0;
        V lFar;
        for (const Vec2 &v : l)
            lFar.push_back(Vec2(82000.0, -37000.0) + 1000.0 * v);
        QTest::newRow("L in km far out") << lFar << 18e6 << 1e-6;
        // A regular n-gon: n/2 r^2 sin(2 pi / n).
        QTest::newRow("64-gon") << regularPolygon({30000.0, 70000.0}, 4000.0, 64, 0.1)
                                << 32.0 * 4000.0 * 4000.0 * std::sin(2.0 * std::numbers::pi / 64) << 1e-3;
        QTest::newRow("64-gon CW") << reversed(regularPolygon({30000.0, 70000.0}, 4000.0, 64, 0.1))
                                   << -32.0 * 4000.0 * 4000.0 * std::sin(2.0 * std::numbers::pi / 64) << 1e-3;
    }

    void areaByHand()
    {
        QFETCH(std::vector<Vec2>, vertices);
        QFETCH(double, area);
        QFETCH(double, tolerance);
        const double got = msts::signedArea(vertices);
        QVERIFY2(std::abs(got - area) <= tolerance * std::abs(area),
                 qPrintable("signedArea " + str(got) + ", expected " + str(area)));
    }

    // Small polygons far from the origin (1 to 10 m quadrilaterals up to 1e5 m out, any rotation):
    // the signed area against the reference trapezoid sum, whose differences of nearby coordinates
    // are exact (so it is good to ~1e-15); and collinear triangles there are refused as zero-area.
    void areaFarFromOrigin()
    {
        Random rng(5);
        double worstRelative = 0.0, worstAbsolute = 0.0;
        int zeroArea = 0, accepted = 0;
        const int cases = 2000;
        QString firstAccepted;
        for (int k = 0; k < cases; ++k) {
            const Vec2 o(rng.uniform(-1e5, 1e5), rng.uniform(-1e5, 1e5));
            const double angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
            std::vector<Vec2> quad{{0.0, 0.0},
                                   {rng.uniform(1.0, 10.0), 0.0},
                                   {rng.uniform(1.0, 10.0), rng.uniform(1.0, 10.0)},
                                   {0.0, rng.uniform(1.0, 10.0)}};
            for (Vec2 &v : quad)
                v = o + rotated(v, angle);
            const double reference = 0.5 * refTwiceArea(quad);
            const double error = std::abs(msts::signedArea(quad) - reference);
            worstAbsolute = std::max(worstAbsolute, error);
            worstRelative = std::max(worstRelative, error / std::abs(reference));
            // Collinear in exact arithmetic; only those whose doubles are collinear to a tenth of the
            // zero-area threshold (1e-12 of the extent squared) count: they must be refused.
            const Vec2 d = rng.uniform(1.0, 10.0) * rng.direction();
            const std::vector<Vec2> collinear{o, Vec2(o + d), Vec2(o + 2.0 * d)};
            const double extent = (collinear[2] - collinear[0]).norm();
            if (!(std::abs(0.5 * refTwiceArea(collinear)) < 1e-13 * extent * extent))
                continue;
            ++zeroArea;
            if (!msts::polygonProblem(collinear) && accepted++ == 0)
                firstAccepted = str(collinear[0]) + " " + str(collinear[1]) + " " + str(collinear[2]) +
                                ": signedArea " + str(msts::signedArea(collinear)) + ", reference " +
                                str(0.5 * refTwiceArea(collinear));
        }
        qInfo("%d quadrilaterals of 1 to 10 m far out: worst area error %g m^2 (relative %g); %d of %d collinear "
              "triangles accepted",
              cases, worstAbsolute, worstRelative, accepted, zeroArea);
        QVERIFY2(zeroArea > cases / 2, qPrintable(QStringLiteral("%1 collinear to rounding").arg(zeroArea)));
        QVERIFY2(worstRelative < 1e-9, qPrintable(QStringLiteral("worst relative error %1").arg(worstRelative)));
        QVERIFY2(accepted == 0, qPrintable(QStringLiteral("%1 of %2 collinear triangles accepted, first: %3")
                                               .arg(accepted)
                                               .arg(zeroArea)
                                               .arg(firstAccepted)));
    }

    // Random star-shaped polygons (increasing angles around a centre): the area as a fan of
    // triangles from the centre, 1/2 sum r_i r_i+1 sin(angle step), and the reference trapezoid sum.
    void signedAreaOfRandomPolygons()
    {
        Random rng(77);
        Failures f;
        const int polygons = 300;
        for (int k = 0; k < polygons; ++k) {
            const int n = 3 + int(rng.uniform(0.0, 30.0));
            const Vec2 centre(rng.uniform(-1e5, 1e5), rng.uniform(-1e5, 1e5));
            std::vector<double> angles, radii;
            for (int i = 0; i < n; ++i)
                angles.push_back(rng.uniform(0.0, 2.0 * std::numbers::pi));
            std::sort(angles.begin(), angles.end());
            std::vector<Vec2> poly;
            for (int i = 0; i < n; ++i) {
                radii.push_back(rng.uniform(1000.0, 10000.0));
                poly.push_back(centre + radii[i] * Vec2(std::cos(angles[i]), std::sin(angles[i])));
            }
            double fan = 0.0;
            for (int i = 0; i < n; ++i) {
                const int j = (i + 1) % n;
                const double step = j == 0 ? angles[0] + 2.0 * std::numbers::pi - angles[i] : angles[j] - angles[i];
                fan += 0.5 * radii[i] * radii[j] * std::sin(step);
            }
            if (fan <= 0.0) // all vertices in a half-plane: the fan from the centre is not the polygon
                continue;
            const double ccw = msts::signedArea(poly);
            const double cw = msts::signedArea(reversed(poly));
            const double tolerance = 1e-9 * fan;
            if (std::abs(ccw - fan) > tolerance || std::abs(cw + fan) > tolerance ||
                std::abs(0.5 * refTwiceArea(poly) - fan) > tolerance)
                f.add(QStringLiteral("%1 vertices around ").arg(n) + str(centre) + ": fan " + str(fan) + ", CCW " +
                      str(ccw) + ", CW " + str(cw));
        }
        QVERIFY2(f.count == 0, f.message(QStringLiteral("%1 random star-shaped polygons").arg(polygons)));
    }
};

QTEST_APPLESS_MAIN(TestZoneGeometry)
#include "tst_zonegeometry.moc"
