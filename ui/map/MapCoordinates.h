#pragma once
// The map's one convention. Scene units are metres of the East-North frame (MODEL.md sec. 1) with
// the y axis flipped, because a QGraphicsScene's y grows downwards:
//     scene x = east,  scene y = -north.
// The view applies only a uniform scale (pixels per metre), never a rotation or a flip, so text
// and symbols are never mirrored. Headings are degrees counter-clockwise from east (+x); in scene
// and item coordinates the direction of heading h is (cos h, -sin h). Every conversion goes
// through these functions.
#include "model/Geometry.h"

#include <QPointF>

#include <algorithm>
#include <cmath>

namespace msts::ui::map {

inline QPointF toScene(const Vec2 &eastNorthM) { return {eastNorthM.x(), -eastNorthM.y()}; }
inline Vec2 toEastNorth(const QPointF &sceneM) { return {sceneM.x(), -sceneM.y()}; }
inline Vec2 sceneDeltaToEastNorth(const QPointF &deltaM) { return {deltaM.x(), -deltaM.y()}; }

// Unit vector of a heading in scene (and ignore-transformation item) coordinates.
inline QPointF sceneDirection(double headingDeg)
{
    const double h = degToRad(headingDeg);
    return {std::cos(h), -std::sin(h)};
}

// The heading of a scene-coordinate direction, in degrees (-180, 180].
inline double headingDegOf(const QPointF &sceneDirectionVector)
{
    return headingDegForOutput(std::atan2(-sceneDirectionVector.y(), sceneDirectionVector.x()));
}

// The heading of an East-North velocity, in degrees (-180, 180].
inline double headingDegOf(const Vec2 &eastNorthVelocity)
{
    return headingDegForOutput(std::atan2(eastNorthVelocity.y(), eastNorthVelocity.x()));
}

// Clicked positions and lengths rounded to a power of ten no coarser than one pixel: clean
// numbers in the scenario file, still within a pixel of the click.
inline double pixelRoundingStepM(double metresPerPixel)
{
    return std::pow(10.0, std::floor(std::log10(std::max(metresPerPixel, 1e-3))));
}
inline double roundToPixel(double metres, double metresPerPixel)
{
    const double step = pixelRoundingStepM(metresPerPixel);
    return std::round(metres / step) * step;
}
inline Vec2 roundToPixel(const Vec2 &positionM, double metresPerPixel)
{
    return {roundToPixel(positionM.x(), metresPerPixel), roundToPixel(positionM.y(), metresPerPixel)};
}

} // namespace msts::ui::map
