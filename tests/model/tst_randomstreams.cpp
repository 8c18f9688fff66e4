// Tests of RandomStream (RandomStreams.h, "Determinism"): reproducibility, independence of the
// streams' inputs, the uniform and normal distributions' moments, and the first values pinned by
// re-deriving them from the documented construction: std::seed_seq over the 32-bit words
// (seed lo, seed hi, run lo, run hi, kind, indices...) seeding std::mt19937_64, 53-bit uniforms,
// Box-Muller normals.
#include "model/RandomStreams.h"
#include "TestSupport.h"

#include <QtTest/QtTest>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using namespace msts;

namespace {

// A stream's inputs as a QTest data column.
struct StreamSpec {
    std::uint64_t seed = 1;
    std::uint64_t run = 0;
    StreamKind kind = StreamKind::TargetTruth;
    std::vector<std::uint32_t> indices;
};

// RandomStream takes an initializer_list: spell out the lengths the tests use.
RandomStream makeStream(const StreamSpec &s)
{
    const auto &i = s.indices;
    switch (i.size()) {
    case 0: return RandomStream(s.seed, s.run, s.kind, {});
    case 1: return RandomStream(s.seed, s.run, s.kind, {i[0]});
    case 2: return RandomStream(s.seed, s.run, s.kind, {i[0], i[1]});
    case 3: return RandomStream(s.seed, s.run, s.kind, {i[0], i[1], i[2]});
    default: return RandomStream(s.seed, s.run, s.kind, {i[0], i[1], i[2], i[3]});
    }
}

// The documented derivation, written out independently: the seed words, then the engine.
std::mt19937_64 referenceEngine(const StreamSpec &s)
{
    std::vector<std::uint32_t> words;
    words.push_back(std::uint32_t(s.seed & 0xffffffffu));
    words.push_back(std::uint32_t(s.seed >> 32));
    words.push_back(std::uint32_t(s.run & 0xffffffffu));
    words.push_back(std::uint32_t(s.run >> 32));
    words.push_back(std::uint32_t(s.kind));
    for (std::uint32_t index : s.indices)
        words.push_back(index);
    std::seed_seq sequence(words.begin(), words.end());
    return std::mt19937_64(sequence);
}

// The top 53 bits of one engine output, scaled to [0, 1).
double referenceUniform(std::mt19937_64 &engine) { return std::ldexp(double(engine() >> 11), -53); }

StreamSpec spec(std::uint64_t seed, std::uint64_t run, StreamKind kind, std::vector<std::uint32_t> indices)
{
    return {seed, run, kind, std::move(indices)};
}

} // namespace

Q_DECLARE_METATYPE(StreamSpec)

class TestRandomStreams : public QObject {
    Q_OBJECT

private slots:
    void sameInputsGiveSameSequence_data();
    void sameInputsGiveSameSequence();
    void differentInputsGiveDifferentSequences_data();
    void differentInputsGiveDifferentSequences();
    void uniformIsUniformOnUnitInterval_data();
    void uniformIsUniformOnUnitInterval();
    void uniformOnIntervalStaysInside();
    void normalIsStandardNormal_data();
    void normalIsStandardNormal();
    void firstValuesFollowDocumentedDerivation_data();
    void firstValuesFollowDocumentedDerivation();
};

void TestRandomStreams::sameInputsGiveSameSequence_data()
{
    QTest::addColumn<StreamSpec>("stream");
    QTest::newRow("seed 1, truth of target 0") << spec(1, 0, StreamKind::TargetTruth, {0});
    QTest::newRow("measurement noise (t, j, i)") << spec(42, 7, StreamKind::MeasurementNoise, {1, 0, 2});
    QTest::newRow("random policy, large run") << spec(99, (std::uint64_t(1) << 40) + 3, StreamKind::RandomPolicy, {5});
    QTest::newRow("initial estimate, 64-bit seed") << spec(0xfedcba9876543210ull, 0, StreamKind::InitialEstimate, {3});
}

void TestRandomStreams::sameInputsGiveSameSequence()
{
    QFETCH(StreamSpec, stream);
    RandomStream a = makeStream(stream);
    RandomStream b = makeStream(stream);
    // Mixed calls, as the simulation makes them: uniforms, normals (with the cached spare), ranges.
    for (int k = 0; k < 3000; ++k) {
        double va = 0.0, vb = 0.0;
        switch (k % 3) {
        case 0: va = a.uniform(), vb = b.uniform(); break;
        case 1: va = a.normal(), vb = b.normal(); break;
        default: va = a.uniform(-2.0, 5.0), vb = b.uniform(-2.0, 5.0); break;
        }
        QVERIFY2(va == vb, qPrintable(QStringLiteral("draw %1: %2 != %3").arg(k).arg(va, 0, 'g', 17).arg(vb, 0, 'g', 17)));
    }
}

void TestRandomStreams::differentInputsGiveDifferentSequences_data()
{
    QTest::addColumn<StreamSpec>("first");
    QTest::addColumn<StreamSpec>("second");
    const StreamKind T = StreamKind::TargetTruth;
    const StreamKind M = StreamKind::MeasurementNoise;
    const std::uint64_t hi = std::uint64_t(1) << 32;

    QTest::newRow("seed 1 / 2") << spec(1, 0, T, {0}) << spec(2, 0, T, {0});
    QTest::newRow("seed high word") << spec(1, 0, T, {0}) << spec(1 + hi, 0, T, {0});
    QTest::newRow("run 0 / 1") << spec(1, 0, T, {0}) << spec(1, 1, T, {0});
    QTest::newRow("run high word") << spec(1, 0, T, {0}) << spec(1, hi, T, {0});
    QTest::newRow("seed and run swapped") << spec(1, 2, T, {0}) << spec(2, 1, T, {0});
    QTest::newRow("kind truth / measurement") << spec(1, 0, T, {0, 0, 0}) << spec(1, 0, M, {0, 0, 0});
    QTest::newRow("kind policy / initial") << spec(1, 0, StreamKind::RandomPolicy, {0}) << spec(1, 0, StreamKind::InitialEstimate, {0});
    QTest::newRow("index 0 / 1") << spec(1, 0, T, {0}) << spec(1, 0, T, {1});
    QTest::newRow("index order") << spec(1, 0, M, {0, 1, 2}) << spec(1, 0, M, {0, 2, 1});
    QTest::newRow("receiver / transmitter index") << spec(1, 0, M, {0, 1, 0}) << spec(1, 0, M, {0, 0, 1});
    QTest::newRow("index count {0} / {0, 0}") << spec(1, 0, T, {0}) << spec(1, 0, T, {0, 0});
    QTest::newRow("no index / {0}") << spec(1, 0, T, {}) << spec(1, 0, T, {0});
    QTest::newRow("run 1 / seed high word") << spec(1, 1, T, {0}) << spec(1 + hi, 0, T, {0});
}

void TestRandomStreams::differentInputsGiveDifferentSequences()
{
    QFETCH(StreamSpec, first);
    QFETCH(StreamSpec, second);
    RandomStream a = makeStream(first);
    RandomStream b = makeStream(second);
    // Independent 53-bit streams: not one of the first draws coincides.
    int equal = 0;
    for (int k = 0; k < 64; ++k)
        equal += a.uniform() == b.uniform() ? 1 : 0;
    QCOMPARE(equal, 0);
    // Nor are they shifted copies of each other.
    RandomStream c = makeStream(first);
    RandomStream d = makeStream(second);
    std::vector<double> x, y;
    for (int k = 0; k < 256; ++k) {
        x.push_back(c.uniform());
        y.push_back(d.uniform());
    }
    for (int shift = 1; shift < 128; ++shift)
        QVERIFY2(x[std::size_t(shift)] != y[0] && y[std::size_t(shift)] != x[0], qPrintable(QString::number(shift)));
}

void TestRandomStreams::uniformIsUniformOnUnitInterval_data()
{
    QTest::addColumn<StreamSpec>("stream");
    QTest::newRow("seed 1, truth") << spec(1, 0, StreamKind::TargetTruth, {0});
    QTest::newRow("seed 2024, measurement noise") << spec(2024, 11, StreamKind::MeasurementNoise, {0, 1, 1});
}

void TestRandomStreams::uniformIsUniformOnUnitInterval()
{
    QFETCH(StreamSpec, stream);
    RandomStream r = makeStream(stream);
    constexpr int n = 1000000;
    double sum = 0.0, sumSq = 0.0;
    double lo = 1.0, hi = 0.0;
    int bins[10] = {};
    for (int k = 0; k < n; ++k) {
        const double u = r.uniform();
        QVERIFY(u >= 0.0 && u < 1.0);
        sum += u;
        sumSq += (u - 0.5) * (u - 0.5);
        lo = std::min(lo, u);
        hi = std::max(hi, u);
        ++bins[int(u * 10.0)];
    }
    const double mean = sum / n;
    const double var = sumSq / n - (mean - 0.5) * (mean - 0.5);
    // Standard errors: sqrt(1/12 / n) for the mean, sqrt((1/80 - 1/144) / n) for the variance.
    const double seMean = std::sqrt(1.0 / 12.0 / n);
    const double seVar = std::sqrt((1.0 / 80.0 - 1.0 / 144.0) / n);
    QVERIFY2(std::abs(mean - 0.5) < 5.0 * seMean, qPrintable(QString::number(mean, 'g', 10)));
    QVERIFY2(std::abs(var - 1.0 / 12.0) < 5.0 * seVar, qPrintable(QString::number(var, 'g', 10)));
    // The extremes reach close to both ends, and each tenth holds a tenth (binomial SE).
    QVERIFY(lo < 1e-4 && hi > 1.0 - 1e-4);
    const double seBin = std::sqrt(n * 0.1 * 0.9);
    for (int b = 0; b < 10; ++b)
        QVERIFY2(std::abs(bins[b] - 0.1 * n) < 5.0 * seBin, qPrintable(QStringLiteral("bin %1: %2").arg(b).arg(bins[b])));
}

void TestRandomStreams::uniformOnIntervalStaysInside()
{
    RandomStream r(5, 0, StreamKind::RandomPolicy, {0});
    const double lo = -0.3490658503988659; // -20 deg, the paper's turn limit
    const double hi = 0.3490658503988659;
    double sum = 0.0;
    constexpr int n = 100000;
    for (int k = 0; k < n; ++k) {
        const double v = r.uniform(lo, hi);
        QVERIFY(v >= lo && v < hi);
        sum += v;
    }
    const double se = (hi - lo) * std::sqrt(1.0 / 12.0 / n);
    QVERIFY(std::abs(sum / n) < 5.0 * se);
}

void TestRandomStreams::normalIsStandardNormal_data()
{
    QTest::addColumn<StreamSpec>("stream");
    QTest::newRow("seed 1, measurement noise") << spec(1, 0, StreamKind::MeasurementNoise, {0, 0, 0});
    QTest::newRow("seed 77, truth, run 5") << spec(77, 5, StreamKind::TargetTruth, {2});
}

void TestRandomStreams::normalIsStandardNormal()
{
    QFETCH(StreamSpec, stream);
    RandomStream r = makeStream(stream);
    constexpr int n = 1000000; // an even count: whole Box-Muller pairs
    double sum = 0.0, sumSq = 0.0, sumCube = 0.0, sumFourth = 0.0, sumPairProduct = 0.0;
    int inside = 0;
    double previous = 0.0;
    for (int k = 0; k < n; ++k) {
        const double x = r.normal();
        QVERIFY(std::isfinite(x));
        sum += x;
        sumSq += x * x;
        sumCube += x * x * x;
        sumFourth += x * x * x * x;
        inside += std::abs(x) < 1.96 ? 1 : 0;
        if (k % 2 == 1)
            sumPairProduct += previous * x; // the two values of one pair
        previous = x;
    }
    const double mean = sum / n;
    const double var = sumSq / n - mean * mean;
    const double fraction = double(inside) / n;
    const double p = std::erf(1.96 / std::sqrt(2.0)); // P(|X| < 1.96) = 0.9500042
    // Standard errors of the sample moments of N(0, 1): mean 1/sqrt(n), variance sqrt(2/n),
    // third moment sqrt(15/n), fourth moment sqrt(96/n), a proportion sqrt(p (1-p) / n), and
    // the mean product of a pair's two (independent) values sqrt(1 / (n/2)).
    const double sn = std::sqrt(double(n));
    QVERIFY2(std::abs(mean) < 5.0 / sn, qPrintable(QString::number(mean, 'g', 10)));
    QVERIFY2(std::abs(var - 1.0) < 5.0 * std::sqrt(2.0) / sn, qPrintable(QString::number(var, 'g', 10)));
    QVERIFY2(std::abs(sumCube / n) < 5.0 * std::sqrt(15.0) / sn, qPrintable(QString::number(sumCube / n, 'g', 10)));
    QVERIFY2(std::abs(sumFourth / n - 3.0) < 5.0 * std::sqrt(96.0) / sn, qPrintable(QString::number(sumFourth / n, 'g', 10)));
    QVERIFY2(std::abs(fraction - p) < 5.0 * std::sqrt(p * (1.0 - p) / n), qPrintable(QString::number(fraction, 'g', 10)));
    QVERIFY2(std::abs(sumPairProduct / (n / 2)) < 5.0 / std::sqrt(n / 2.0),
             qPrintable(QString::number(sumPairProduct / (n / 2), 'g', 10)));
}

void TestRandomStreams::firstValuesFollowDocumentedDerivation_data()
{
    QTest::addColumn<StreamSpec>("stream");
    QTest::addColumn<quint64>("firstEngineOutput");
    QTest::addColumn<double>("firstUniform");
    QTest::addColumn<double>("firstNormal");
    QTest::addColumn<double>("secondNormal");

    // The literals below come from a separate, from-the-standard implementation of
    // std::seed_seq::generate ([rand.util.seedseq]) and std::mt19937_64 ([rand.eng.mers])
    // (checked against the standard's 10000th-output value 9981545732273789042), not from
    // running the project; the test re-derives them again below with the standard library.
    QTest::newRow("seed 1, run 0, truth, {0}")
        << spec(1, 0, StreamKind::TargetTruth, {0}) << quint64(0xf9a390d76e6f09daull) << 0x1.f34721aedcde1p-1
        << -2.412512435632709 << -1.252894677498518;
    QTest::newRow("seed 1, run 3, measurement noise, {0, 1, 2}")
        << spec(1, 3, StreamKind::MeasurementNoise, {0, 1, 2}) << quint64(0x82d38d942eddb0c5ull)
        << 0x1.05a71b285dbb6p-1 << 0.8897843489471052 << -0.7995218691916799;
    QTest::newRow("seed 1, run 2^32 + 5, random policy, {7}")
        << spec(1, (std::uint64_t(1) << 32) + 5, StreamKind::RandomPolicy, {7}) << quint64(0x5ea037af7b23d6b2ull)
        << 0x1.7a80debdec8f4p-2 << 0.9184979966831002 << -0.2815406745134812;
    QTest::newRow("seed 2^40 + 1, run 0, initial estimate, {}")
        << spec((std::uint64_t(1) << 40) + 1, 0, StreamKind::InitialEstimate, {}) << quint64(0x5d1ed728da70e7b4ull)
        << 0x1.747b5ca369c38p-2 << -0.8527835977623722 << -0.42082459030707564;
}

void TestRandomStreams::firstValuesFollowDocumentedDerivation()
{
    QFETCH(StreamSpec, stream);
    QFETCH(quint64, firstEngineOutput);
    QFETCH(double, firstUniform);
    QFETCH(double, firstNormal);
    QFETCH(double, secondNormal);

    // The standard library, seeded as documented, gives the pinned engine output.
    std::mt19937_64 engine = referenceEngine(stream);
    std::mt19937_64 copy = engine;
    QCOMPARE(quint64(copy()), firstEngineOutput);

    // Uniforms: the top 53 bits of each output, to the bit.
    RandomStream project = makeStream(stream);
    for (int k = 0; k < 100; ++k) {
        const double expected = referenceUniform(engine);
        const double actual = project.uniform();
        if (k == 0)
            QVERIFY2(expected == firstUniform, qPrintable(QString::number(expected, 'g', 17)));
        QVERIFY2(actual == expected, qPrintable(QStringLiteral("draw %1: %2, derived %3").arg(k).arg(actual, 0, 'g', 17).arg(expected, 0, 'g', 17)));
    }

    // Normals: Box-Muller on the first two uniforms u1, u2, with 1 - u1 in the logarithm:
    // r = sqrt(-2 ln(1 - u1)), then r cos(2 pi u2) and, on the next call, r sin(2 pi u2).
    std::mt19937_64 normalEngine = referenceEngine(stream);
    const double u1 = referenceUniform(normalEngine);
    const double u2 = referenceUniform(normalEngine);
    const double radius = std::sqrt(-2.0 * std::log(1.0 - u1));
    const double angle = 2.0 * 3.14159265358979323846 * u2;
    RandomStream normals = makeStream(stream);
    const double n1 = normals.normal();
    const double n2 = normals.normal();
    QVERIFY2(std::abs(n1 - radius * std::cos(angle)) <= 1e-14 * radius, qPrintable(QString::number(n1, 'g', 17)));
    QVERIFY2(std::abs(n2 - radius * std::sin(angle)) <= 1e-14 * radius, qPrintable(QString::number(n2, 'g', 17)));
    QVERIFY2(std::abs(n1 - firstNormal) <= 1e-14 * radius, qPrintable(QString::number(n1, 'g', 17)));
    QVERIFY2(std::abs(n2 - secondNormal) <= 1e-14 * radius, qPrintable(QString::number(n2, 'g', 17)));
    // A pair takes exactly two engine outputs: the third normal starts from the third uniform.
    const double u3 = referenceUniform(normalEngine);
    const double u4 = referenceUniform(normalEngine);
    const double n3 = normals.normal();
    const double expected3 = std::sqrt(-2.0 * std::log(1.0 - u3)) * std::cos(2.0 * 3.14159265358979323846 * u4);
    QVERIFY2(std::abs(n3 - expected3) <= 1e-14 * (1.0 + std::abs(expected3)), qPrintable(QString::number(n3, 'g', 17)));
}

QTEST_GUILESS_MAIN(TestRandomStreams)
#include "tst_randomstreams.moc"
