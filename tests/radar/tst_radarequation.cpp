// Tests of RadarEquation (MODEL.md sec. 5): the bistatic radar equation and the delay/Doppler CRB,
// against the paper's sanity figures and a second hand-computed case, both re-derived here with
// the test's own constants; the scaling laws of the SNR; the accuracy floor adding in quadrature;
// and the analytic d(diag R)/d(d_r) against finite differences.
#include "MatrixCompare.h"
#include "radar/RadarEquation.h"
#include "TestSupport.h"

#include <QtTest/QtTest>

#include <cmath>

using namespace msts;

namespace {

// The test's own constants (exact SI values), not the project's.
constexpr double kC = 299792458.0;   // m/s
constexpr double kKb = 1.380649e-23; // J/K
constexpr double kTestPi = 3.14159265358979323846;

// One channel's radar parameters as plain numbers (a QTest data column).
struct RadarParameters {
    double powerW = 15.0;
    double carrierHz = 10e9;
    int pulses = 31;
    double ippS = 1e-3;
    double alphaPerS = 1e5;
    double txGainDb = 40.0;
    double rxGainDb = 30.0;
    double noiseFigureDb = 5.0;
    double noiseTemperatureK = 290.0;
    double rcsM2 = 100.0;
    double lossesDb = 0.0;
    double floorDelayS = 0.0;
    double floorDopplerHz = 0.0;
};

double fromDb(double db) { return std::pow(10.0, db / 10.0); }

// Sec. 5.1 and 5.2 written out from the formulas.
struct IndependentFigures {
    double energyJ = 0.0;
    double noiseDensityJ = 0.0;
    double snr = 0.0;
    double rangeStdM = 0.0; // std of c tau
    double rateStdMps = 0.0; // std of lambda f
};

IndependentFigures independentFigures(const RadarParameters &p, double dtM, double drM)
{
    const double lambda = kC / p.carrierHz;
    const double fourPi = 4.0 * kTestPi;
    IndependentFigures f;
    f.energyJ = p.powerW * p.pulses * p.ippS * fromDb(p.txGainDb) * fromDb(p.rxGainDb) * lambda * lambda * p.rcsM2
        / (fourPi * fourPi * fourPi * dtM * dtM * drM * drM * fromDb(p.lossesDb));
    f.noiseDensityJ = kKb * p.noiseTemperatureK * fromDb(p.noiseFigureDb);
    f.snr = f.energyJ / f.noiseDensityJ;
    // g = N0 (N0 + E) / (2 E^2) = (1/SNR + 1/SNR^2) / 2.
    const double g = (1.0 / f.snr + 1.0 / (f.snr * f.snr)) / 2.0;
    const double betaSquared = p.alphaPerS * p.alphaPerS / 2.0;
    const double trmsSquared = 1.0 / (2.0 * p.alphaPerS * p.alphaPerS)
        + p.ippS * p.ippS * (double(p.pulses) * p.pulses - 1.0) / 12.0;
    const double varTau = g / betaSquared + p.floorDelayS * p.floorDelayS;
    const double varF = g / (4.0 * kTestPi * kTestPi * trmsSquared) + p.floorDopplerHz * p.floorDopplerHz;
    f.rangeStdM = kC * std::sqrt(varTau);
    f.rateStdMps = lambda * std::sqrt(varF);
    return f;
}

ChannelRadar projectRadar(const RadarParameters &p)
{
    Transmitter tx;
    tx.avgPowerW = p.powerW;
    tx.carrierHz = p.carrierHz;
    tx.gainDb = p.txGainDb;
    tx.pulses = p.pulses;
    tx.ippS = p.ippS;
    tx.pulseAlphaPerS = p.alphaPerS;
    tx.lossesDb = p.lossesDb;
    Receiver rx;
    rx.gainDb = p.rxGainDb;
    rx.noiseFigureDb = p.noiseFigureDb;
    Target target;
    target.rcsM2 = p.rcsM2;
    Scenario scenario;
    scenario.noiseTemperatureK = p.noiseTemperatureK;
    scenario.measurement.floorDelayS = p.floorDelayS;
    scenario.measurement.floorDopplerHz = p.floorDopplerHz;
    return makeChannelRadar(tx, rx, target, scenario);
}

double projectSnr(const ChannelRadar &radar, double dtM, double drM)
{
    return receivedEnergyJ(radar, dtM, drM) / radar.noiseDensityJ;
}

bool relativelyClose(double actual, double expected, double relTol)
{
    return std::abs(actual - expected) <= relTol * std::abs(expected);
}

// The paper's parameter set (MODEL.md 5.1): the defaults above.
RadarParameters paperParameters() { return {}; }

// A second, textbook case: monostatic-equivalent geometry d_t = d_r = 10 km, round numbers.
RadarParameters textbookParameters()
{
    RadarParameters p;
    p.powerW = 1000.0;
    p.carrierHz = kC / 0.1; // lambda = 0.1 m
    p.pulses = 10;
    p.ippS = 1e-3;
    p.alphaPerS = 1e6;
    p.txGainDb = 30.0; // 1000
    p.rxGainDb = 20.0; // 100
    p.noiseFigureDb = 10.0; // 10
    p.noiseTemperatureK = 290.0;
    p.rcsM2 = 1.0;
    p.lossesDb = 10.0; // 10
    return p;
}

enum class Parameter { Power, TxGain, RxGain, Rcs, Pulses, Losses, NoiseFigure, NoiseTemperature, Carrier };

} // namespace

Q_DECLARE_METATYPE(RadarParameters)
Q_DECLARE_METATYPE(Parameter)

class TestRadarEquation : public QObject {
    Q_OBJECT

private slots:
    void independentDerivationGivesPaperFigures();
    void figures_data();
    void figures();
    void snrScalesWithParameters_data();
    void snrScalesWithParameters();
    void snrFallsAsInverseSquareOfBothRanges_data();
    void snrFallsAsInverseSquareOfBothRanges();
    void floorAddsInQuadrature_data();
    void floorAddsInQuadrature();
    void varianceDerivativeMatchesFiniteDifferences_data();
    void varianceDerivativeMatchesFiniteDifferences();
};

void TestRadarEquation::independentDerivationGivesPaperFigures()
{
    // MODEL.md 5.1/5.2: at d_t = 50 km, d_r = 40 km, SNR 36.19 dB, std(c tau) 46.50 m,
    // std(lambda f) 0.005850 m/s, to the printed digits.
    const IndependentFigures f = independentFigures(paperParameters(), 50e3, 40e3);
    const double snrDb = 10.0 * std::log10(f.snr);
    QVERIFY2(std::abs(snrDb - 36.19) <= 0.005, qPrintable(QString::number(snrDb, 'f', 6)));
    QVERIFY2(std::abs(f.rangeStdM - 46.50) <= 0.005, qPrintable(QString::number(f.rangeStdM, 'f', 6)));
    QVERIFY2(std::abs(f.rateStdMps - 0.005850) <= 5e-7, qPrintable(QString::number(f.rateStdMps, 'g', 8)));
}

void TestRadarEquation::figures_data()
{
    QTest::addColumn<RadarParameters>("parameters");
    QTest::addColumn<double>("dtM");
    QTest::addColumn<double>("drM");
    QTest::addColumn<double>("snrDb");
    QTest::addColumn<double>("snrDbTol");
    QTest::addColumn<double>("rangeStdM");
    QTest::addColumn<double>("rangeStdTol");
    QTest::addColumn<double>("rateStdMps");
    QTest::addColumn<double>("rateStdTol");

    // The paper's figures, as printed in MODEL.md.
    QTest::newRow("paper, d_t 50 km, d_r 40 km")
        << paperParameters() << 50e3 << 40e3 << 36.19 << 0.005 << 46.50 << 0.005 << 0.005850 << 5e-7;

    // Textbook case, by hand (d_t = d_r = R = 10 km, as a monostatic radar would see it):
    //   transmitted energy  P Np T_ipp         = 1000 W * 10 * 1e-3 s          = 10 J
    //   gains               Gt Gr              = 1000 * 100                    = 1e5
    //   lambda^2 sigma                          = (0.1 m)^2 * 1 m^2             = 0.01 m^4
    //   numerator                               = 10 * 1e5 * 0.01               = 1e4 J m^4
    //   (4 pi)^3 = 12.566371^3                                                  = 1984.4017
    //   d_t^2 d_r^2 = R^4 = (1e4 m)^4                                           = 1e16 m^4
    //   L_sys                                                                   = 10
    //   E_r = 1e4 / (1984.4017 * 1e16 * 10)                                     = 5.03930e-17 J
    //   N_0 = k_B T_0 F = 1.380649e-23 * 290 * 10                               = 4.003882e-20 J
    //   SNR = 5.03930e-17 / 4.003882e-20 = 1258.60                              = 30.999 dB
    //   g = (1/SNR + 1/SNR^2)/2 = (7.94532e-4 + 6.3128e-7)/2                    = 3.97581e-4
    //   std(c tau) = c sqrt(g) / beta = c sqrt(2 g) / alpha
    //              = 2.99792458e8 * sqrt(7.95162e-4) / 1e6 = 2.99792458e8 * 0.0281986 / 1e6
    //                                                                           = 8.4537 m
    //   T_rms^2 = 1/(2 alpha^2) + T_ipp^2 (Np^2 - 1)/12 = 5e-13 + 1e-6 * 99/12  = 8.2500005e-6 s^2
    //   T_rms                                                                   = 2.87228e-3 s
    //   std(lambda f) = lambda sqrt(g) / (2 pi T_rms) = 0.1 * 0.0199394 / (6.2831853 * 2.87228e-3)
    //                 = 1.99394e-3 / 1.80470e-2                                 = 0.110486 m/s
    QTest::newRow("textbook, monostatic-equivalent 10 km")
        << textbookParameters() << 10e3 << 10e3 << 30.999 << 0.0005 << 8.4537 << 0.00005 << 0.110486 << 0.000005;
}

void TestRadarEquation::figures()
{
    QFETCH(RadarParameters, parameters);
    QFETCH(double, dtM);
    QFETCH(double, drM);
    QFETCH(double, snrDb);
    QFETCH(double, snrDbTol);
    QFETCH(double, rangeStdM);
    QFETCH(double, rangeStdTol);
    QFETCH(double, rateStdMps);
    QFETCH(double, rateStdTol);

    // The test's own derivation reproduces the literal figures...
    const IndependentFigures f = independentFigures(parameters, dtM, drM);
    QVERIFY2(std::abs(10.0 * std::log10(f.snr) - snrDb) <= snrDbTol, qPrintable(QString::number(10.0 * std::log10(f.snr), 'f', 6)));
    QVERIFY2(std::abs(f.rangeStdM - rangeStdM) <= rangeStdTol, qPrintable(QString::number(f.rangeStdM, 'f', 6)));
    QVERIFY2(std::abs(f.rateStdMps - rateStdMps) <= rateStdTol, qPrintable(QString::number(f.rateStdMps, 'g', 8)));

    // ... and the project agrees with both.
    const ChannelRadar radar = projectRadar(parameters);
    QVERIFY(relativelyClose(radar.wavelengthM, kC / parameters.carrierHz, 1e-15));
    QVERIFY(relativelyClose(radar.noiseDensityJ, f.noiseDensityJ, 1e-12));
    QVERIFY(relativelyClose(receivedEnergyJ(radar, dtM, drM), f.energyJ, 1e-12));
    QVERIFY(relativelyClose(radar.energyConstant, f.energyJ * dtM * dtM * drM * drM, 1e-12));

    const double snr = projectSnr(radar, dtM, drM);
    QVERIFY(relativelyClose(snr, f.snr, 1e-12));
    QVERIFY2(std::abs(10.0 * std::log10(snr) - snrDb) <= snrDbTol, qPrintable(QString::number(10.0 * std::log10(snr), 'f', 6)));

    const Vec2 variance = measurementVariance(radar, dtM, drM);
    QVERIFY(relativelyClose(std::sqrt(variance(0)), f.rangeStdM, 1e-12));
    QVERIFY(relativelyClose(std::sqrt(variance(1)), f.rateStdMps, 1e-12));
    QVERIFY2(std::abs(std::sqrt(variance(0)) - rangeStdM) <= rangeStdTol, qPrintable(QString::number(std::sqrt(variance(0)), 'f', 6)));
    QVERIFY2(std::abs(std::sqrt(variance(1)) - rateStdMps) <= rateStdTol, qPrintable(QString::number(std::sqrt(variance(1)), 'g', 8)));

    // crbScale is g(E_r).
    const double e = receivedEnergyJ(radar, dtM, drM);
    QVERIFY(relativelyClose(crbScale(radar, e), (1.0 / f.snr + 1.0 / (f.snr * f.snr)) / 2.0, 1e-12));
}

void TestRadarEquation::snrScalesWithParameters_data()
{
    QTest::addColumn<Parameter>("parameter");
    QTest::addColumn<double>("value");
    QTest::addColumn<double>("expectedSnrRatio");

    // Against the paper parameter set (P 15 W, Gt 40 dB, Gr 30 dB, sigma 100 m^2, Np 31, L 0 dB,
    // F 5 dB, T0 290 K, f0 10 GHz).
    QTest::newRow("power x3") << Parameter::Power << 45.0 << 3.0;
    QTest::newRow("power /10") << Parameter::Power << 1.5 << 0.1;
    QTest::newRow("Gt +10 dB") << Parameter::TxGain << 50.0 << 10.0;
    QTest::newRow("Gt -3 dB") << Parameter::TxGain << 37.0 << std::pow(10.0, -0.3);
    QTest::newRow("Gr +10 dB") << Parameter::RxGain << 40.0 << 10.0;
    QTest::newRow("Gr -20 dB") << Parameter::RxGain << 10.0 << 0.01;
    QTest::newRow("rcs x5") << Parameter::Rcs << 500.0 << 5.0;
    QTest::newRow("pulses x2") << Parameter::Pulses << 62.0 << 2.0;
    QTest::newRow("losses +6 dB") << Parameter::Losses << 6.0 << std::pow(10.0, -0.6);
    QTest::newRow("noise figure +3 dB") << Parameter::NoiseFigure << 8.0 << std::pow(10.0, -0.3);
    QTest::newRow("noise temperature x2") << Parameter::NoiseTemperature << 580.0 << 0.5;
    QTest::newRow("carrier x2 (lambda^2 / 4)") << Parameter::Carrier << 20e9 << 0.25;
    QTest::newRow("carrier /3 (lambda^2 x 9)") << Parameter::Carrier << 10e9 / 3.0 << 9.0;
}

void TestRadarEquation::snrScalesWithParameters()
{
    QFETCH(Parameter, parameter);
    QFETCH(double, value);
    QFETCH(double, expectedSnrRatio);

    const RadarParameters base = paperParameters();
    RadarParameters changed = base;
    switch (parameter) {
    case Parameter::Power: changed.powerW = value; break;
    case Parameter::TxGain: changed.txGainDb = value; break;
    case Parameter::RxGain: changed.rxGainDb = value; break;
    case Parameter::Rcs: changed.rcsM2 = value; break;
    case Parameter::Pulses: changed.pulses = int(value); break;
    case Parameter::Losses: changed.lossesDb = value; break;
    case Parameter::NoiseFigure: changed.noiseFigureDb = value; break;
    case Parameter::NoiseTemperature: changed.noiseTemperatureK = value; break;
    case Parameter::Carrier: changed.carrierHz = value; break;
    }
    for (const auto &[dt, dr] : {std::pair{50e3, 40e3}, std::pair{3e3, 120e3}, std::pair{800.0, 900.0}}) {
        const double ratio = projectSnr(projectRadar(changed), dt, dr) / projectSnr(projectRadar(base), dt, dr);
        QVERIFY2(relativelyClose(ratio, expectedSnrRatio, 1e-12),
                 qPrintable(QStringLiteral("SNR ratio %1, expected %2").arg(ratio, 0, 'g', 15).arg(expectedSnrRatio, 0, 'g', 15)));
    }
}

void TestRadarEquation::snrFallsAsInverseSquareOfBothRanges_data()
{
    QTest::addColumn<double>("dtM");
    QTest::addColumn<double>("drM");
    QTest::addColumn<double>("dtFactor");
    QTest::addColumn<double>("drFactor");

    QTest::newRow("d_t x2") << 50e3 << 40e3 << 2.0 << 1.0;
    QTest::newRow("d_r x2") << 50e3 << 40e3 << 1.0 << 2.0;
    QTest::newRow("d_t /10") << 50e3 << 40e3 << 0.1 << 1.0;
    QTest::newRow("d_r /7") << 50e3 << 40e3 << 1.0 << 1.0 / 7.0;
    QTest::newRow("both x3") << 20e3 << 15e3 << 3.0 << 3.0;
    QTest::newRow("swap ranges") << 50e3 << 40e3 << 40.0 / 50.0 << 50.0 / 40.0;
    QTest::newRow("near, d_t x1.5 d_r /2") << 2e3 << 1.5e3 << 1.5 << 0.5;
}

void TestRadarEquation::snrFallsAsInverseSquareOfBothRanges()
{
    QFETCH(double, dtM);
    QFETCH(double, drM);
    QFETCH(double, dtFactor);
    QFETCH(double, drFactor);
    const ChannelRadar radar = projectRadar(paperParameters());
    const double ratio = projectSnr(radar, dtM * dtFactor, drM * drFactor) / projectSnr(radar, dtM, drM);
    const double expected = 1.0 / (dtFactor * dtFactor * drFactor * drFactor);
    QVERIFY2(relativelyClose(ratio, expected, 1e-12),
             qPrintable(QStringLiteral("SNR ratio %1, expected %2").arg(ratio, 0, 'g', 15).arg(expected, 0, 'g', 15)));
}

void TestRadarEquation::floorAddsInQuadrature_data()
{
    QTest::addColumn<RadarParameters>("parameters");
    QTest::addColumn<double>("dtM");
    QTest::addColumn<double>("drM");
    QTest::addColumn<double>("floorDelayS");
    QTest::addColumn<double>("floorDopplerHz");

    QTest::newRow("paper, floor below the CRB") << paperParameters() << 50e3 << 40e3 << 10e-9 << 0.05;
    QTest::newRow("paper, floor above the CRB") << paperParameters() << 50e3 << 40e3 << 1e-6 << 2.0;
    QTest::newRow("paper, near, floor dominant") << paperParameters() << 2e3 << 1e3 << 30e-9 << 0.5;
    QTest::newRow("paper, far, floor negligible") << paperParameters() << 150e3 << 200e3 << 1e-9 << 0.001;
    QTest::newRow("paper, delay floor only") << paperParameters() << 50e3 << 40e3 << 100e-9 << 0.0;
    QTest::newRow("paper, Doppler floor only") << paperParameters() << 50e3 << 40e3 << 0.0 << 1.0;
    QTest::newRow("textbook") << textbookParameters() << 10e3 << 10e3 << 20e-9 << 3.0;
}

void TestRadarEquation::floorAddsInQuadrature()
{
    QFETCH(RadarParameters, parameters);
    QFETCH(double, dtM);
    QFETCH(double, drM);
    QFETCH(double, floorDelayS);
    QFETCH(double, floorDopplerHz);

    RadarParameters withFloor = parameters;
    withFloor.floorDelayS = floorDelayS;
    withFloor.floorDopplerHz = floorDopplerHz;
    const ChannelRadar radarWithout = projectRadar(parameters);
    const ChannelRadar radarWith = projectRadar(withFloor);

    // In scaled units the floor is c floor_tau (m) and lambda floor_f (m/s).
    const double lambda = kC / parameters.carrierHz;
    const Vec2 floorSquared(std::pow(kC * floorDelayS, 2), std::pow(lambda * floorDopplerHz, 2));
    QVERIFY(relativelyClose(radarWith.floorRangeVarM2, floorSquared(0), 1e-12));
    QVERIFY(relativelyClose(radarWith.floorRateVarM2S2, floorSquared(1), 1e-12));

    const Vec2 without = measurementVariance(radarWithout, dtM, drM);
    const Vec2 with = measurementVariance(radarWith, dtM, drM);
    MSTS_COMPARE_MATRIX(with, Vec2(without + floorSquared), 1e-13, 0.0);

    // The same from the test's own derivation.
    const IndependentFigures f = independentFigures(withFloor, dtM, drM);
    QVERIFY(relativelyClose(std::sqrt(with(0)), f.rangeStdM, 1e-12));
    QVERIFY(relativelyClose(std::sqrt(with(1)), f.rateStdMps, 1e-12));

    // The floor is a constant: the derivative with respect to d_r does not see it.
    MSTS_COMPARE_MATRIX(measurementVarianceDerivativeDr(radarWith, dtM, drM),
                        measurementVarianceDerivativeDr(radarWithout, dtM, drM), 1e-14, 0.0);
}

void TestRadarEquation::varianceDerivativeMatchesFiniteDifferences_data()
{
    QTest::addColumn<RadarParameters>("parameters");
    QTest::addColumn<double>("dtM");
    QTest::addColumn<double>("drM");

    RadarParameters floored = paperParameters();
    floored.floorDelayS = 50e-9;
    floored.floorDopplerHz = 0.2;

    QTest::newRow("paper geometry") << paperParameters() << 50e3 << 40e3;
    QTest::newRow("high SNR, near") << paperParameters() << 1e3 << 500.0;
    QTest::newRow("low SNR, far (N0^2/E^2 dominates)") << paperParameters() << 400e3 << 600e3;
    QTest::newRow("SNR about 0 dB") << paperParameters() << 200e3 << 210e3;
    QTest::newRow("1 m from the receiver") << paperParameters() << 30e3 << 1.0;
    QTest::newRow("floor on") << floored << 50e3 << 40e3;
    QTest::newRow("textbook") << textbookParameters() << 10e3 << 10e3;
}

void TestRadarEquation::varianceDerivativeMatchesFiniteDifferences()
{
    QFETCH(RadarParameters, parameters);
    QFETCH(double, dtM);
    QFETCH(double, drM);
    const ChannelRadar radar = projectRadar(parameters);

    const double h = 1e-5 * drM;
    const Vec2 numeric = (measurementVariance(radar, dtM, drM + h) - measurementVariance(radar, dtM, drM - h)) / (2.0 * h);
    const Vec2 analytic = measurementVarianceDerivativeDr(radar, dtM, drM);
    MSTS_COMPARE_MATRIX(analytic, numeric, 1e-7, 0.0);

    // Closed form: var = g K + floor, g = (1/SNR + 1/SNR^2)/2 and SNR ~ 1/d_r^2, so
    // d var/d d_r = K (1/SNR + 2/SNR^2) / d_r, with K = c^2/beta^2 = 2 c^2/alpha^2 for the range
    // sum and lambda^2 / (4 pi^2 T_rms^2) for the range rate.
    const double snr = independentFigures(parameters, dtM, drM).snr;
    const double dg = (1.0 / snr + 2.0 / (snr * snr)) / drM;
    const double lambda = kC / parameters.carrierHz;
    const double np = parameters.pulses;
    const double trmsSquared = 1.0 / (2.0 * parameters.alphaPerS * parameters.alphaPerS)
        + parameters.ippS * parameters.ippS * (np * np - 1.0) / 12.0;
    const Vec2 perG(2.0 * kC * kC / (parameters.alphaPerS * parameters.alphaPerS),
                    lambda * lambda / (4.0 * kTestPi * kTestPi * trmsSquared));
    MSTS_COMPARE_MATRIX(analytic, Vec2(dg * perG), 1e-12, 0.0);
    QVERIFY(analytic.minCoeff() > 0.0); // accuracy worsens with range
}

QTEST_GUILESS_MAIN(TestRadarEquation)
#include "tst_radarequation.moc"
