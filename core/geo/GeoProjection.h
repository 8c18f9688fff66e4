#pragma once
// The scenario's plane on the Earth (MODEL.md 12): the azimuthal equidistant projection centred
// on the geodetic origin, on the WGS84 ellipsoid (GeographicLib's AzimuthalEquidistant on
// Geodesic::WGS84()). x east and y north at the origin; every point's distance and bearing from
// the origin are the geodesic's, exactly, and the mapping is a bijection (the origin's antipode
// apart), so that what is imported and exported round-trips with no height involved.
#include "model/GeoOrigin.h"
#include "model/Geometry.h"

namespace msts {

class GeoProjection {
  public:
    explicit GeoProjection(const GeoOrigin &origin) : m_origin(origin) {}

    const GeoOrigin &origin() const { return m_origin; }
    // Plane metres (x east, y north) of a point of WGS84.
    Vec2 toPlane(const GeoPoint &point) const;
    // The point of WGS84 at plane metres; longitudes in [-180, 180).
    GeoPoint toGeodetic(const Vec2 &planeM) const;

  private:
    GeoOrigin m_origin;
};

} // namespace msts
