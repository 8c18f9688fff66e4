#pragma once
// The scenario's geodetic origin (MODEL.md 12, FORMATS.md "geo_origin"): the point of WGS84 on
// which the plane is centred, x east and y north there. Plain data; geo/GeoProjection maps.
namespace msts {

struct GeoPoint {
    double latDeg = 0.0;
    double lonDeg = 0.0;
};

struct GeoOrigin {
    double latDeg = 0.0;
    double lonDeg = 0.0;
    double heightM = 0.0; // only for exports (the planned home's altitude): the plane has no heights

    GeoPoint point() const { return {latDeg, lonDeg}; }
    bool operator==(const GeoOrigin &) const = default;
};

} // namespace msts
