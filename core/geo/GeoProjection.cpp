#include "geo/GeoProjection.h"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>

namespace msts {
namespace {

const GeographicLib::AzimuthalEquidistant &projection()
{
    static const GeographicLib::AzimuthalEquidistant wgs84(GeographicLib::Geodesic::WGS84());
    return wgs84;
}

} // namespace

Vec2 GeoProjection::toPlane(const GeoPoint &point) const
{
    double x = 0.0, y = 0.0;
    projection().Forward(m_origin.latDeg, m_origin.lonDeg, point.latDeg, point.lonDeg, x, y);
    return {x, y};
}

GeoPoint GeoProjection::toGeodetic(const Vec2 &planeM) const
{
    GeoPoint point;
    projection().Reverse(m_origin.latDeg, m_origin.lonDeg, planeM.x(), planeM.y(), point.latDeg, point.lonDeg);
    return point;
}

} // namespace msts
