#include "sim/TargetMotion.h"

#include <algorithm>
#include <cmath>

namespace msts {

std::optional<Manoeuvre> manoeuvreAt(const Target &target, double tS)
{
    for (const Manoeuvre &m : target.manoeuvres)
        if (m.startS < tS && tS <= m.startS + m.durationS)
            return m;
    return std::nullopt;
}

Vec4 manoeuvreStep(const Vec4 &x, double omega, double accel, double dt)
{
    const Vec2 p = positionOf(x);
    const Vec2 v = velocityOf(x);
    const double speed = v.norm();
    const Vec2 perp(-v.y(), v.x());
    const double turn = omega * dt;
    // Along the arc the old velocity carries the target: sin(w dt)/w -> dt, (1 - cos(w dt))/w -> 0.
    const double along = omega == 0.0 ? dt : std::sin(turn) / omega;
    const double across = omega == 0.0 ? 0.0 : (1.0 - std::cos(turn)) / omega;
    Vec2 position = p + along * v + across * perp;
    Vec2 velocity =
        Vec2(std::cos(turn) * v.x() - std::sin(turn) * v.y(), std::sin(turn) * v.x() + std::cos(turn) * v.y());
    if (speed > 0.0 && accel != 0.0) {
        position += 0.5 * accel * dt * dt * (v / speed);
        velocity *= std::max(0.0, speed + accel * dt) / speed;
    }
    return {position.x(), position.y(), velocity.x(), velocity.y()};
}

Vec4 truthStep(const Target &target, const Vec4 &x, double tS, double dtS, const Mat4 &A)
{
    if (const std::optional<Manoeuvre> m = manoeuvreAt(target, tS))
        return manoeuvreStep(x, degToRad(m->turnRateDegPerS), m->accelMps2, dtS);
    return A * x;
}

} // namespace msts
