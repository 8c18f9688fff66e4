#pragma once
// Range-dependent measurement accuracy (MODEL.md sec. 5): the bistatic radar equation gives the
// received energy, the CRB of a Rayleigh point target turns it into delay and Doppler variances.
// Everything here works in scaled units: range sum c*tau in m, range rate lambda*f in m/s.
#include "model/Scenario.h"

namespace msts {

// The constants of one bistatic channel (transmitter j, receiver i, target t), computed once.
struct ChannelRadar {
    double energyConstant = 0.0;   // E_r * d_t^2 * d_r^2 (J m^4), sec. 5.1
    double noiseDensityJ = 0.0;    // N_0 = k_B T_0 F
    double rangeVarPerG = 0.0;     // c^2 / beta^2: var(c tau) = g * this
    double rateVarPerG = 0.0;      // lambda^2 / ((2 pi)^2 T_rms^2): var(lambda f) = g * this
    double floorRangeVarM2 = 0.0;  // (c floor_tau)^2
    double floorRateVarM2S2 = 0.0; // (lambda floor_f)^2
    double wavelengthM = 0.0;
};

ChannelRadar makeChannelRadar(const Transmitter &tx, const Receiver &rx, const Target &target,
                              const Scenario &scenario);

// E_r, sec. 5.1.
inline double receivedEnergyJ(const ChannelRadar &radar, double dtM, double drM)
{
    return radar.energyConstant / (dtM * dtM * drM * drM);
}

// g(E_r) = N_0 (N_0 + E_r) / (2 E_r^2), sec. 5.2.
inline double crbScale(const ChannelRadar &radar, double energyJ)
{
    const double n0 = radar.noiseDensityJ;
    return n0 * (n0 + energyJ) / (2.0 * energyJ * energyJ);
}

// The channel's measurement variances in scaled units at the given ranges: the diagonal of R_ij.
Vec2 measurementVariance(const ChannelRadar &radar, double dtM, double drM);

// d(diag R_ij)/d(d_r), through E_r; used by the policies' analytic gradients.
Vec2 measurementVarianceDerivativeDr(const ChannelRadar &radar, double dtM, double drM);

} // namespace msts
