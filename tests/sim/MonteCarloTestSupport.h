#pragma once
// Helpers shared by the Monte Carlo tests (tst_montecarlostats, tst_montecarlo, tst_montecarlomerge):
// a shortened paper scenario, a study or shard of it and its folder, a CSV's lines, and a relative
// comparison that prints both values.
#include "output/MonteCarloWriter.h"
#include "sim/MonteCarlo.h"
#include "TestSupport.h"

#include <QByteArray>
#include <QList>
#include <QString>
#include <QTest>
#include <QtGlobal>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace msts::test {

inline QList<QByteArray> lines(const QByteArray &csv)
{
    QList<QByteArray> out = csv.split('\n');
    if (!out.isEmpty() && out.back().isEmpty())
        out.pop_back();
    return out;
}

inline Scenario shortScenario(double durationS)
{
    Scenario s = test::paperScenario();
    s.time.durationS = durationS;
    return s;
}

// A whole study, or with a shard given, a shard (keeping its block sums).
inline MonteCarloOutcome study(const Scenario &s, std::int64_t runs, const std::vector<std::string> &policies,
                               int threads, std::optional<MonteCarloShard> shard = std::nullopt)
{
    MonteCarloOptions options;
    options.runs = runs;
    options.policies = policies;
    options.threads = threads;
    options.shard = shard.value_or(MonteCarloShard{});
    options.keepBlockSums = shard.has_value();
    return runMonteCarlo(s, options);
}

inline MonteCarloProvenance provenanceOf(const Scenario &s, const MonteCarloOutcome &outcome,
                                         MonteCarloShard shard = {})
{
    MonteCarloProvenance p;
    p.scenario = s;
    p.policies = outcome.data.policies;
    p.runs = outcome.data.runs;
    p.threads = outcome.threads;
    p.wallTimeS = outcome.wallTimeS;
    p.shard = shard;
    return p;
}

inline bool writeStudy(const Scenario &s, const MonteCarloOutcome &outcome, const QString &dir)
{
    std::string error;
    const bool ok = writeMonteCarloStudy(dir.toStdString(), outcome.data, summarizeMonteCarlo(outcome.data),
                                         provenanceOf(s, outcome), error);
    if (!ok)
        qWarning("%s", error.c_str());
    return ok;
}

inline bool close(double actual, double expected, double relative)
{
    return std::abs(actual - expected) <= relative * std::max(1.0, std::abs(expected));
}

#define VERIFY_CLOSE(actual, expected, relative)                                                                       \
    do {                                                                                                               \
        const double a_ = (actual), e_ = (expected);                                                                   \
        QVERIFY2(msts::test::close(a_, e_, relative),                                                                  \
                 qPrintable(QStringLiteral("%1 != %2").arg(a_, 0, 'g', 17).arg(e_, 0, 'g', 17)));                      \
    } while (false)

} // namespace msts::test
