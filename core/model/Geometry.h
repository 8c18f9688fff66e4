#pragma once
// The one convention of the project (MODEL.md sec. 1): a 2-D East-North frame in metres, x east,
// y north; headings counter-clockwise from east (+x); radians inside the core, degrees only in
// files and the user interface, reported in (-180, 180].
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace msts {

using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Matrix<double, 4, 1>;
using Mat2 = Eigen::Matrix2d;
using Mat4 = Eigen::Matrix4d;
using Mat24 = Eigen::Matrix<double, 2, 4>;

// Indices of the target state x = [x, y, Vx, Vy]^T.
namespace state {
inline constexpr int X = 0;
inline constexpr int Y = 1;
inline constexpr int Vx = 2;
inline constexpr int Vy = 3;
} // namespace state

inline Vec2 positionOf(const Vec4 &x) { return x.head<2>(); }
inline Vec2 velocityOf(const Vec4 &x) { return x.tail<2>(); }

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kSpeedOfLightMps = 299792458.0;
inline constexpr double kBoltzmannJPerK = 1.380649e-23;

inline double degToRad(double deg) { return deg * (kPi / 180.0); }
inline double radToDeg(double rad) { return rad * (180.0 / kPi); }

// Maps an angle (difference) to (-pi, pi].
inline double wrapAngle(double rad)
{
    double a = std::remainder(rad, 2.0 * kPi); // in [-pi, pi]
    if (a <= -kPi)
        a += 2.0 * kPi;
    return a;
}

// Degrees in (-180, 180], for files and the user interface.
inline double headingDegForOutput(double headingRad)
{
    double d = radToDeg(wrapAngle(headingRad));
    if (d <= -180.0)
        d += 360.0;
    if (d > 180.0)
        d -= 360.0;
    return d;
}

inline Vec2 unitVector(double headingRad) { return {std::cos(headingRad), std::sin(headingRad)}; }

inline double dbToLinear(double db) { return std::pow(10.0, db / 10.0); }
inline double linearToDb(double ratio) { return 10.0 * std::log10(ratio); }

} // namespace msts
