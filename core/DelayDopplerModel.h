#pragma once
// One bistatic channel's delay and Doppler (MODEL.md sec. 4, paper eq. 1-2 and 34), in scaled
// units: z = [c tau, lambda f] (range sum in m, range rate in m/s), so that covariances are of
// order 1..1e4 instead of 1e-14. Doppler keeps the paper's sign (positive when the range grows).
#include "RadarEquation.h"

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
bool addChannelInformation(const ChannelRadar &radar, const Vec4 &x, const ChannelGeometry &geometry, Mat4 &phi);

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
