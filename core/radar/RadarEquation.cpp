#include "radar/RadarEquation.h"

namespace msts {

ChannelRadar makeChannelRadar(const Transmitter &tx, const Receiver &rx, const Target &target,
                              const Scenario &scenario)
{
    ChannelRadar radar;
    const double lambda = tx.wavelengthM();
    const double fourPiCubed = std::pow(4.0 * kPi, 3);
    radar.energyConstant = tx.avgPowerW * tx.pulses * tx.ippS * dbToLinear(tx.gainDb)
        * dbToLinear(rx.gainDb) * lambda * lambda * target.rcsM2
        / (fourPiCubed * dbToLinear(tx.lossesDb));
    radar.noiseDensityJ = kBoltzmannJPerK * scenario.noiseTemperatureK * dbToLinear(rx.noiseFigureDb);

    const double alpha = tx.pulseAlphaPerS;
    const double betaSquared = alpha * alpha / 2.0;
    const double np = tx.pulses;
    const double trmsSquared = 1.0 / (2.0 * alpha * alpha) + tx.ippS * tx.ippS * (np * np - 1.0) / 12.0;
    radar.rangeVarPerG = kSpeedOfLightMps * kSpeedOfLightMps / betaSquared;
    radar.rateVarPerG = lambda * lambda / (4.0 * kPi * kPi * trmsSquared);

    const double floorRange = kSpeedOfLightMps * scenario.measurement.floorDelayS;
    const double floorRate = lambda * scenario.measurement.floorDopplerHz;
    radar.floorRangeVarM2 = floorRange * floorRange;
    radar.floorRateVarM2S2 = floorRate * floorRate;
    radar.wavelengthM = lambda;
    return radar;
}

Vec2 measurementVariance(const ChannelRadar &radar, double dtM, double drM)
{
    const double g = crbScale(radar, receivedEnergyJ(radar, dtM, drM));
    return {g * radar.rangeVarPerG + radar.floorRangeVarM2, g * radar.rateVarPerG + radar.floorRateVarM2S2};
}

Vec2 measurementVarianceDerivativeDr(const ChannelRadar &radar, double dtM, double drM)
{
    // g = N0^2/(2E^2) + N0/(2E), dE/dd_r = -2E/d_r  =>  dg/dd_r = (2 N0^2/E^2 + N0/E) / d_r.
    const double e = receivedEnergyJ(radar, dtM, drM);
    const double ratio = radar.noiseDensityJ / e;
    const double dg = (2.0 * ratio * ratio + ratio) / drM;
    return {dg * radar.rangeVarPerG, dg * radar.rateVarPerG};
}

} // namespace msts
