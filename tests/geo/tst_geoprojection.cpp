// The plane on the Earth (MODEL.md 12) against an independent algorithm: Vincenty's inverse
// formula on WGS84 (Vincenty 1975, iterated to 1e-13 rad) gives each point's geodesic distance s
// and initial azimuth alpha (clockwise from north) from the origin, and the azimuthal equidistant
// plane puts the point at s (sin alpha, cos alpha). Origins on the equator, at mid and high
// latitudes, in the south and beside the antimeridian; then round trips both ways.
#include "geo/GeoProjection.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace msts;

namespace {

constexpr double kA = 6378137.0;           // WGS84 semi-major axis (m)
constexpr double kF = 1.0 / 298.257223563; // WGS84 flattening
constexpr double kB = kA * (1.0 - kF);

struct Inverse {
    bool converged = false;
    double distanceM = 0.0;
    double azimuthRad = 0.0; // at the first point, clockwise from north
};

Inverse vincentyInverse(double lat1Deg, double lon1Deg, double lat2Deg, double lon2Deg)
{
    const double d2r = kPi / 180.0;
    double L = (lon2Deg - lon1Deg) * d2r;
    L = std::remainder(L, 2.0 * kPi); // across the antimeridian: the short way
    const double U1 = std::atan((1.0 - kF) * std::tan(lat1Deg * d2r));
    const double U2 = std::atan((1.0 - kF) * std::tan(lat2Deg * d2r));
    const double sinU1 = std::sin(U1), cosU1 = std::cos(U1), sinU2 = std::sin(U2), cosU2 = std::cos(U2);
    double lambda = L;
    double sinSigma = 0, cosSigma = 0, sigma = 0, cos2Alpha = 0, cos2SigmaM = 0, sinLambda = 0, cosLambda = 0;
    Inverse result;
    for (int it = 0; it < 200; ++it) {
        sinLambda = std::sin(lambda);
        cosLambda = std::cos(lambda);
        const double a = cosU2 * sinLambda;
        const double b = cosU1 * sinU2 - sinU1 * cosU2 * cosLambda;
        sinSigma = std::sqrt(a * a + b * b);
        cosSigma = sinU1 * sinU2 + cosU1 * cosU2 * cosLambda;
        sigma = std::atan2(sinSigma, cosSigma);
        const double sinAlpha = cosU1 * cosU2 * sinLambda / sinSigma;
        cos2Alpha = 1.0 - sinAlpha * sinAlpha;
        cos2SigmaM = cos2Alpha != 0.0 ? cosSigma - 2.0 * sinU1 * sinU2 / cos2Alpha : 0.0;
        const double C = kF / 16.0 * cos2Alpha * (4.0 + kF * (4.0 - 3.0 * cos2Alpha));
        const double previous = lambda;
        lambda = L + (1.0 - C) * kF * sinAlpha *
                         (sigma + C * sinSigma * (cos2SigmaM + C * cosSigma * (-1.0 + 2.0 * cos2SigmaM * cos2SigmaM)));
        if (std::abs(lambda - previous) < 1e-13) {
            result.converged = true;
            break;
        }
    }
    const double u2 = cos2Alpha * (kA * kA - kB * kB) / (kB * kB);
    const double A = 1.0 + u2 / 16384.0 * (4096.0 + u2 * (-768.0 + u2 * (320.0 - 175.0 * u2)));
    const double B = u2 / 1024.0 * (256.0 + u2 * (-128.0 + u2 * (74.0 - 47.0 * u2)));
    const double deltaSigma = B * sinSigma *
                              (cos2SigmaM + B / 4.0 *
                                                (cosSigma * (-1.0 + 2.0 * cos2SigmaM * cos2SigmaM) -
                                                 B / 6.0 * cos2SigmaM * (-3.0 + 4.0 * sinSigma * sinSigma) *
                                                     (-3.0 + 4.0 * cos2SigmaM * cos2SigmaM)));
    result.distanceM = kB * A * (sigma - deltaSigma);
    result.azimuthRad = std::atan2(cosU2 * sinLambda, cosU1 * sinU2 - sinU1 * cosU2 * cosLambda);
    return result;
}

} // namespace

class TestGeoProjection : public QObject {
    Q_OBJECT

  private slots:
    void planeMatchesVincenty_data();
    void planeMatchesVincenty();
    void roundTrips();
    void originIsTheOrigin();
};

void TestGeoProjection::planeMatchesVincenty_data()
{
    QTest::addColumn<double>("latDeg");
    QTest::addColumn<double>("lonDeg");
    QTest::newRow("equator") << 0.0 << 0.0;
    QTest::newRow("Munich, 48 N") << 48.3538 << 11.7861;
    QTest::newRow("Tromso, 70 N") << 69.68 << 18.94;
    QTest::newRow("85 N, the schema's edge") << 85.0 << -40.0;
    QTest::newRow("south, 60 S") << -60.0 << -65.0;
    QTest::newRow("beside the antimeridian") << -17.8 << 179.95;
    QTest::newRow("west of the antimeridian") << 52.0 << -179.9;
}

void TestGeoProjection::planeMatchesVincenty()
{
    QFETCH(double, latDeg);
    QFETCH(double, lonDeg);
    const GeoProjection projection({latDeg, lonDeg, 0.0});
    std::mt19937_64 rng(static_cast<std::uint64_t>(1000 * (latDeg + 90.0) + lonDeg + 200.0));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst = 0.0;
    int crossings = 0;
    for (int n = 0; n < 400; ++n) {
        // Up to about 1000 km out, in every direction (across the antimeridian where it is near).
        const double dLat = (unit(rng) * 2.0 - 1.0) * 9.0;
        const double dLon = (unit(rng) * 2.0 - 1.0) * 9.0;
        const double lat = std::clamp(latDeg + dLat, -89.0, 89.0);
        double lon = lonDeg + dLon;
        if (lon >= 180.0 || lon < -180.0) {
            lon = std::remainder(lon, 360.0);
            ++crossings;
        }
        const Inverse v = vincentyInverse(latDeg, lonDeg, lat, lon);
        QVERIFY2(v.converged, qPrintable(QStringLiteral("Vincenty did not converge to %1, %2").arg(lat).arg(lon)));
        const Vec2 expected = v.distanceM * Vec2(std::sin(v.azimuthRad), std::cos(v.azimuthRad));
        const Vec2 plane = projection.toPlane({lat, lon});
        const double error = (plane - expected).norm();
        worst = std::max(worst, error);
        QVERIFY2(error < 1e-3, qPrintable(QStringLiteral("(%1, %2): plane (%3, %4) m, Vincenty (%5, %6) m")
                                              .arg(lat, 0, 'f', 6)
                                              .arg(lon, 0, 'f', 6)
                                              .arg(plane.x(), 0, 'f', 4)
                                              .arg(plane.y(), 0, 'f', 4)
                                              .arg(expected.x(), 0, 'f', 4)
                                              .arg(expected.y(), 0, 'f', 4)));
    }
    if (std::abs(lonDeg) > 170.0)
        QVERIFY(crossings > 50); // the antimeridian rows do cross it
    qInfo("worst difference from Vincenty: %.3g m", worst);
}

void TestGeoProjection::roundTrips()
{
    std::mt19937_64 rng(12);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worstPlane = 0.0, worstAngle = 0.0;
    for (int o = 0; o < 40; ++o) {
        const GeoOrigin origin{-85.0 + 170.0 * unit(rng), -180.0 + 360.0 * unit(rng), 0.0};
        const GeoProjection projection(origin);
        for (int n = 0; n < 50; ++n) {
            // plane -> latitude, longitude -> plane, up to 1000 km out
            const double r = 1e6 * unit(rng), bearing = 2.0 * kPi * unit(rng);
            const Vec2 p = r * Vec2(std::sin(bearing), std::cos(bearing));
            const Vec2 back = projection.toPlane(projection.toGeodetic(p));
            worstPlane = std::max(worstPlane, (back - p).norm());
            QVERIFY2((back - p).norm() < 1e-6, qPrintable(QStringLiteral("%1 m").arg((back - p).norm())));
            // and the other way
            const GeoPoint g = projection.toGeodetic(p);
            const GeoPoint again = projection.toGeodetic(projection.toPlane(g));
            const double angle =
                std::max(std::abs(again.latDeg - g.latDeg), std::abs(std::remainder(again.lonDeg - g.lonDeg, 360.0)));
            worstAngle = std::max(worstAngle, angle);
            QVERIFY(angle < 1e-11); // about a micrometre
            QVERIFY(g.lonDeg >= -180.0 && g.lonDeg <= 180.0);
        }
    }
    qInfo("worst round trip: %.3g m in the plane, %.3g deg on the ellipsoid", worstPlane, worstAngle);
}

void TestGeoProjection::originIsTheOrigin()
{
    const GeoProjection projection({48.3538, 11.7861, 450.0});
    QVERIFY(projection.toPlane({48.3538, 11.7861}).norm() < 1e-9);
    const GeoPoint o = projection.toGeodetic(Vec2::Zero());
    QVERIFY(std::abs(o.latDeg - 48.3538) < 1e-12 && std::abs(o.lonDeg - 11.7861) < 1e-12);
    // x east, y north: a point due north has x = 0 and y > 0; due east at the equator, y = 0.
    const Vec2 north = projection.toPlane({48.5, 11.7861});
    QVERIFY(std::abs(north.x()) < 1e-6 && north.y() > 16000.0);
    const GeoProjection equator({0.0, 0.0, 0.0});
    const Vec2 east = equator.toPlane({0.0, 1.0});
    QVERIFY(std::abs(east.y()) < 1e-6 && std::abs(east.x() - 111319.49079327357) < 1e-6); // a / 180 pi
}

QTEST_APPLESS_MAIN(TestGeoProjection)
#include "tst_geoprojection.moc"
