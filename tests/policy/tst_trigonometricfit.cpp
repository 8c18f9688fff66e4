// TrigonometricFit (MODEL.md 7.3): the pseudo-inverse against least squares by QR, and the fit
// against det Phi computed directly (the far-field harmonic model).
#include "policy/TrigonometricFit.h"
#include "MiaTestSupport.h"
#include "TestSupport.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <random>

using namespace msts;
using namespace msts::test;

class TestTrigonometricFit : public QObject {
    Q_OBJECT

private slots:
    void pseudoInverseMatchesLeastSquares_data();
    void pseudoInverseMatchesLeastSquares();
    void fitReproducesDeterminant_data();
    void fitReproducesDeterminant();
};

void TestTrigonometricFit::pseudoInverseMatchesLeastSquares_data()
{
    QTest::addColumn<int>("samples");
    QTest::addColumn<int>("harmonics");
    QTest::newRow("paper: L=10, 2 harmonics") << 10 << 2;
    QTest::newRow("L=10, 4 harmonics") << 10 << 4;
    QTest::newRow("L=14, 6 harmonics") << 14 << 6;
    QTest::newRow("L=5, 2 harmonics (square)") << 5 << 2;
}

void TestTrigonometricFit::pseudoInverseMatchesLeastSquares()
{
    QFETCH(int, samples);
    QFETCH(int, harmonics);
    const TrigonometricFit fit(samples, harmonics);
    QCOMPARE(fit.sampleCount(), samples);
    QCOMPARE(fit.coefficientCount(), 2 * harmonics + 1);
    QCOMPARE(fit.pseudoInverse().rows(), Eigen::Index(2 * harmonics + 1));
    QCOMPARE(fit.pseudoInverse().cols(), Eigen::Index(samples));
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd y(samples);
        for (int l = 0; l < samples; ++l)
            y[l] = normal(rng);
        Eigen::VectorXd c(fit.coefficientCount());
        fit.fit(y, c);
        const Eigen::VectorXd reference = leastSquaresFit(y, harmonics);
        QVERIFY2((c - reference).norm() <= 1e-10 * (1.0 + reference.norm()),
                 qPrintable(QString::asprintf("trial %d: |c - c_qr| = %g", trial, (c - reference).norm())));
        // A series of the model's own order is reproduced exactly.
        const Eigen::VectorXd truth = randomCoefficients(rng, harmonics);
        for (int l = 0; l < samples; ++l)
            y[l] = seriesAt(truth, fit.sampleHeadingRad(l));
        fit.fit(y, c);
        QVERIFY((c - truth).norm() <= 1e-10 * truth.norm());
    }
}

void TestTrigonometricFit::fitReproducesDeterminant_data()
{
    // The far-field claim of MODEL.md 7.3, measured: |fit - det Phi| over the whole circle, as a
    // fraction of the circle's largest det Phi (a pointwise relative error is meaningless near the
    // double zeros that det Phi = det(H)^2 / det(R) has wherever det H changes sign). With one
    // transmitter, geometries whose Phi is nearly singular (det Phi below 1e-8 of the product of
    // its diagonal: position and velocity information almost collinear) carry sizeable higher
    // harmonics below ~300 V dt, so there only a fraction is required; better-conditioned ones
    // and two transmitters must always be within 1%.
    QTest::addColumn<int>("transmitters");
    QTest::addColumn<double>("rangeInSteps"); // d_r in units of V dt
    QTest::addColumn<double>("requiredFraction");
    QTest::newRow("1 tx, d_r >= 20 V dt") << 1 << 20.0 << 0.85;
    QTest::newRow("1 tx, d_r >= 50 V dt") << 1 << 50.0 << 0.9;
    QTest::newRow("1 tx, d_r >= 100 V dt") << 1 << 100.0 << 0.95;
    QTest::newRow("1 tx, d_r >= 300 V dt") << 1 << 300.0 << 0.97;
    QTest::newRow("2 tx, d_r >= 20 V dt") << 2 << 20.0 << 1.0;
    QTest::newRow("2 tx, d_r >= 100 V dt") << 2 << 100.0 << 1.0;
}

void TestTrigonometricFit::fitReproducesDeterminant()
{
    QFETCH(int, transmitters);
    QFETCH(double, rangeInSteps);
    QFETCH(double, requiredFraction);
    std::mt19937 rng(static_cast<unsigned>(11 + transmitters * 1000 + rangeInSteps));
    const double step = Receiver{}.speedMps * 1.0; // V dt
    constexpr int kProbes = 720;                    // (p + 1/2) 2 pi / 720: never a sample heading
    int cases = 0, within = 0, wellConditioned = 0;
    std::vector<double> errors;
    for (int trial = 0; trial < 60; ++trial) {
        const Scenario s = randomScenario(rng, rangeInSteps * step, 1.5 * rangeInSteps * step, transmitters);
        const PolicyContext context = policyContext(s, kPredictedCovariance);
        const int L = s.policy.resolvedMiaSamples(transmitters);
        const TrigonometricFit fit(L, 2 * transmitters);
        for (int i = 0; i < 2; ++i) {
            // Receiver i on the sample headings, the other at its previous heading (Jacobi).
            std::vector<double> headings = context.previousHeadings();
            Eigen::VectorXd samples(L);
            for (int l = 0; l < L; ++l) {
                headings[i] = 2.0 * kPi * l / L;
                samples[l] = detPhi(context, headings);
            }
            Eigen::VectorXd c(fit.coefficientCount());
            fit.fit(samples, c);
            double maxDet = 0.0, maxError = 0.0, hadamardAtMax = 0.0;
            for (int p = 0; p < kProbes; ++p) {
                headings[i] = 2.0 * kPi * (p + 0.5) / kProbes;
                const Mat4 phi = informationAt(context, headings)[0];
                const double direct = accurateDeterminant(phi);
                if (direct > maxDet) {
                    maxDet = direct;
                    hadamardAtMax = direct / phi.diagonal().prod();
                }
                maxError = std::max(maxError, std::abs(seriesAt(c, headings[i]) - direct));
            }
            QVERIFY(maxDet > 0.0);
            const double error = maxError / maxDet;
            ++cases;
            errors.push_back(error);
            within += error <= 0.01 ? 1 : 0;
            if (hadamardAtMax >= 1e-8) {
                ++wellConditioned;
                QVERIFY2(error <= 0.01, qPrintable(QString::asprintf("trial %d receiver %d: fit off by %.3f%% of max "
                                                                     "det Phi (det Phi / prod diag = %.2g)",
                                                                     trial, i, 100.0 * error, hadamardAtMax)));
            }
        }
    }
    std::sort(errors.begin(), errors.end());
    qInfo("fit error / max det Phi: median %.4f%%, worst %.4f%%; within 1%%: %d of %d (%d well conditioned)",
          100.0 * errors[errors.size() / 2], 100.0 * errors.back(), within, cases, wellConditioned);
    QVERIFY2(within >= requiredFraction * cases,
             qPrintable(QString::asprintf("only %d of %d geometries within 1%%", within, cases)));
    QVERIFY(errors[errors.size() / 2] <= 0.002); // and typically far better
}

QTEST_GUILESS_MAIN(TestTrigonometricFit)
#include "tst_trigonometricfit.moc"
