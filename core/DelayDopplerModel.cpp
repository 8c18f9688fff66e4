#include "DelayDopplerModel.h"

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

bool addChannelInformation(const ChannelRadar &radar, const Vec4 &x, const ChannelGeometry &geometry, Mat4 &phi)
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
