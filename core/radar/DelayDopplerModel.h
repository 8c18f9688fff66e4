#pragma once
// One bistatic channel's delay and Doppler (MODEL.md sec. 4, paper eq. 1-2 and 34), in scaled
// units: z = [c tau, lambda f] (range sum in m, range rate in m/s), so that covariances are of
// order 1..1e4 instead of 1e-14. Doppler keeps the paper's sign (positive when the range grows).
#include "radar/RadarEquation.h"

#include <cmath>

namespace msts {

// Where the two ends of a channel are at step k.
struct ChannelGeometry {
    Vec2 transmitterPositionM = Vec2::Zero();
    Vec2 transmitterVelocityMps = Vec2::Zero();
    Vec2 receiverPositionM = Vec2::Zero();
    Vec2 receiverVelocityMps = Vec2::Zero();
};

// Below this distance (m) to either end a channel is undefined and left out.
inline constexpr double kMinChannelRangeM = 1.0;

struct ChannelEvaluation {
    bool usable = false;  // false: d_t or d_r below kMinChannelRangeM, nothing else is set
    double dtM = 0.0;     // transmitter to target
    double drM = 0.0;     // target to receiver
    Vec2 z = Vec2::Zero();          // h(x): [range sum (m), range rate (m/s)]
    Mat24 H = Mat24::Zero();        // dh/dx, eq. (34) in scaled units
    Vec2 rDiag = Vec2::Zero();      // diag R_ij in scaled units
    double energyJ = 0.0;
    double snr = 0.0;
};

// h, H and R of one channel at target state x. With tdoa, the direct path |r - p_j| is subtracted
// from the range sum (paper footnote 1); H and R are unchanged.
ChannelEvaluation evaluateChannel(const ChannelRadar &radar, const Vec4 &x, const ChannelGeometry &geometry,
                                  MeasurementKind kind = MeasurementKind::Delay);

// The channel's information H^T R^-1 H (4x4), one term of Phi (eq. 22).
Mat4 channelInformation(const ChannelEvaluation &channel);

// Adds H^T R^-1 H of the channel at x to phi, or returns false (phi untouched) where the channel
// is excluded; the same matrix as channelInformation(evaluateChannel(...)) to rounding. This is
// what a policy evaluates for every candidate heading, so it forms neither h, the SNR nor H:
// with H = [s^T 0; g^T s^T] (s = e_t + e_r, g = d(range rate)/dp, eq. 34) and R^-1 = diag(a, b),
// H^T R^-1 H = [a s s^T + b g g^T, b g s^T; b s g^T, b s s^T], written out element by element.
// Inline: it is the innermost loop of MIA and of the grids' tables.
inline bool addChannelInformation(const ChannelRadar &radar, const Vec4 &x, const ChannelGeometry &geometry, Mat4 &phi)
{
    const double px = x[state::X] - geometry.transmitterPositionM.x();
    const double py = x[state::Y] - geometry.transmitterPositionM.y();
    const double qx = x[state::X] - geometry.receiverPositionM.x();
    const double qy = x[state::Y] - geometry.receiverPositionM.y();
    const double dt2 = px * px + py * py;
    const double dr2 = qx * qx + qy * qy;
    const double dt = std::sqrt(dt2);
    const double dr = std::sqrt(dr2);
    if (!(dt >= kMinChannelRangeM && dr >= kMinChannelRangeM))
        return false; // as evaluateChannel, NaN included
    const double it = 1.0 / dt;
    const double ir = 1.0 / dr;
    const double etx = px * it, ety = py * it;
    const double erx = qx * ir, ery = qy * ir;
    const double vtx = x[state::Vx] - geometry.transmitterVelocityMps.x();
    const double vty = x[state::Vy] - geometry.transmitterVelocityMps.y();
    const double vrx = x[state::Vx] - geometry.receiverVelocityMps.x();
    const double vry = x[state::Vy] - geometry.receiverVelocityMps.y();
    // g = (I - e_t e_t^T) v_t / d_t + (I - e_r e_r^T) v_r / d_r.
    const double ct = etx * vtx + ety * vty;
    const double cr = erx * vrx + ery * vry;
    const double gx = (vtx - ct * etx) * it + (vrx - cr * erx) * ir;
    const double gy = (vty - ct * ety) * it + (vry - cr * ery) * ir;
    const double sx = etx + erx;
    const double sy = ety + ery;
    // R from the radar equation and the CRB (RadarEquation.h): with u = N_0 / E_r, g(E_r) = (u^2 + u) / 2.
    const double u = radar.noiseDensityJ * dt2 * dr2 / radar.energyConstant;
    const double crb = 0.5 * (u * u + u);
    const double a = 1.0 / (crb * radar.rangeVarPerG + radar.floorRangeVarM2);
    const double b = 1.0 / (crb * radar.rateVarPerG + radar.floorRateVarM2S2);

    const double bsx = b * sx, bsy = b * sy;
    const double bgx = b * gx, bgy = b * gy;
    const double xx = a * sx * sx + bgx * gx;
    const double xy = a * sx * sy + bgx * gy;
    const double yy = a * sy * sy + bgy * gy;
    const double pvxx = bgx * sx, pvxy = bgx * sy, pvyx = bgy * sx, pvyy = bgy * sy; // b g s^T
    const double vvxx = bsx * sx, vvxy = bsx * sy, vvyy = bsy * sy;
    phi(0, 0) += xx;
    phi(0, 1) += xy;
    phi(1, 0) += xy;
    phi(1, 1) += yy;
    phi(0, 2) += pvxx;
    phi(0, 3) += pvxy;
    phi(1, 2) += pvyx;
    phi(1, 3) += pvyy;
    phi(2, 0) += pvxx;
    phi(3, 0) += pvxy;
    phi(2, 1) += pvyx;
    phi(3, 1) += pvyy;
    phi(2, 2) += vvxx;
    phi(2, 3) += vvxy;
    phi(3, 2) += vvxy;
    phi(3, 3) += vvyy;
    return true;
}

// How H and diag R change along a move of the receiver (dr, dv): the derivative of the channel
// with respect to a scalar parameter (a heading) whose position and velocity derivatives are given.
struct ChannelSensitivity {
    Mat24 dH = Mat24::Zero();
    Vec2 dRDiag = Vec2::Zero();
};
ChannelSensitivity channelSensitivity(const ChannelRadar &radar, const Vec4 &x, const ChannelGeometry &geometry,
                                      const ChannelEvaluation &channel, const Vec2 &dReceiverPosition,
                                      const Vec2 &dReceiverVelocity);

// d(H^T R^-1 H) from a sensitivity: dH^T Ri H + H^T Ri dH - H^T Ri dR Ri H.
Mat4 channelInformationDerivative(const ChannelEvaluation &channel, const ChannelSensitivity &sensitivity);

// Conversions between scaled units and the file's seconds and hertz.
inline double delaySFromRangeSumM(double rangeSumM) { return rangeSumM / kSpeedOfLightMps; }
inline double dopplerHzFromRangeRateMps(double rateMps, double wavelengthM) { return rateMps / wavelengthM; }

} // namespace msts
