#include "radar/DelayDopplerModel.h"

#include <cmath>

namespace msts {

ChannelEvaluation evaluateChannel(const ChannelRadar &radar, const Vec4 &x, const ChannelGeometry &geometry,
                                  MeasurementKind kind)
{
    ChannelEvaluation ch;
    const Vec2 p = positionOf(x);
    const Vec2 v = velocityOf(x);
    const Vec2 toTarget = p - geometry.transmitterPositionM;
    const Vec2 fromReceiver = p - geometry.receiverPositionM;
    ch.dtM = toTarget.norm();
    ch.drM = fromReceiver.norm();
    if (!(ch.dtM >= kMinChannelRangeM && ch.drM >= kMinChannelRangeM))
        return ch; // also catches NaN geometry
    ch.usable = true;

    const Vec2 et = toTarget / ch.dtM;
    const Vec2 er = fromReceiver / ch.drM;
    const Vec2 vt = v - geometry.transmitterVelocityMps;
    const Vec2 vr = v - geometry.receiverVelocityMps;

    double rangeSum = ch.dtM + ch.drM;
    if (kind == MeasurementKind::Tdoa)
        rangeSum -= (geometry.receiverPositionM - geometry.transmitterPositionM).norm();
    ch.z = {rangeSum, vt.dot(et) + vr.dot(er)}; // eq. (1), (2)

    // eq. (34): d tau/dp = (e_t + e_r)^T, d f/dv = the same, d f/dp from the projections.
    const Mat2 I = Mat2::Identity();
    const Vec2 sumUnit = et + er;
    const Vec2 dRateDp = (I - et * et.transpose()) * vt / ch.dtM + (I - er * er.transpose()) * vr / ch.drM;
    ch.H.block<1, 2>(0, 0) = sumUnit.transpose();
    ch.H.block<1, 2>(1, 0) = dRateDp.transpose();
    ch.H.block<1, 2>(1, 2) = sumUnit.transpose();

    ch.energyJ = receivedEnergyJ(radar, ch.dtM, ch.drM);
    ch.snr = ch.energyJ / radar.noiseDensityJ;
    ch.rDiag = measurementVariance(radar, ch.dtM, ch.drM);
    return ch;
}

Mat4 channelInformation(const ChannelEvaluation &channel)
{
    const Mat24 &H = channel.H;
    const Vec2 rInv = channel.rDiag.cwiseInverse();
    return H.transpose() * rInv.asDiagonal() * H;
}

ChannelSensitivity channelSensitivity(const ChannelRadar &radar, const Vec4 &x, const ChannelGeometry &geometry,
                                      const ChannelEvaluation &channel, const Vec2 &dReceiverPosition,
                                      const Vec2 &dReceiverVelocity)
{
    ChannelSensitivity s;
    if (!channel.usable)
        return s;
    const Vec2 p = positionOf(x);
    const Vec2 v = velocityOf(x);
    const Mat2 I = Mat2::Identity();
    const double dr = channel.drM;
    const Vec2 er = (p - geometry.receiverPositionM) / dr;
    const Vec2 vr = v - geometry.receiverVelocityMps;
    const Mat2 Mr = I - er * er.transpose();

    // e_r = (p - r)/d_r: de_r = -M_r dr / d_r, dd_r = -e_r^T dr.
    const Vec2 der = -Mr * dReceiverPosition / dr;
    const double ddr = -er.dot(dReceiverPosition);
    const Mat2 dMr = -(der * er.transpose() + er * der.transpose());
    const Vec2 dvr = -dReceiverVelocity;
    const Vec2 dRateDp = dMr * vr / dr + Mr * dvr / dr - Mr * vr * (ddr / (dr * dr));

    s.dH.block<1, 2>(0, 0) = der.transpose();
    s.dH.block<1, 2>(1, 0) = dRateDp.transpose();
    s.dH.block<1, 2>(1, 2) = der.transpose();
    s.dRDiag = measurementVarianceDerivativeDr(radar, channel.dtM, dr) * ddr;
    return s;
}

Mat4 channelInformationDerivative(const ChannelEvaluation &channel, const ChannelSensitivity &sensitivity)
{
    const Mat24 &H = channel.H;
    const Vec2 rInv = channel.rDiag.cwiseInverse();
    const Mat24 RiH = rInv.asDiagonal() * H;
    const Mat4 cross = sensitivity.dH.transpose() * RiH;
    const Vec2 dRinv = -(sensitivity.dRDiag.array() * rInv.array() * rInv.array()).matrix();
    return cross + cross.transpose() + H.transpose() * dRinv.asDiagonal() * H;
}

} // namespace msts
