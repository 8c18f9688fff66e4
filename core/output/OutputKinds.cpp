#include "output/OutputKinds.h"

#include "output/MonteCarloWriter.h"
#include "output/RunWriter.h"
#include "policy/PolicyRegistry.h"

#include <QRegularExpression>

namespace msts {
namespace {

bool isRunFile(const QString &name)
{
    for (const char *file : {RunWriter::kTracksFile, RunWriter::kPlatformsFile, RunWriter::kMeasurementsFile,
                             RunWriter::kDecisionsFile})
        if (name == QLatin1String(file))
            return true;
    return false;
}

bool isStudyFile(const QString &name)
{
    return name == QLatin1String(MonteCarloFiles::kSummaryFile) || name == QLatin1String(MonteCarloFiles::kPerStepFile) ||
           name == QLatin1String(MonteCarloFiles::kPairedFile);
}

bool isShardFile(const QString &name)
{
    return name == QLatin1String(MonteCarloFiles::kBlocksFile) || name == QLatin1String(MonteCarloFiles::kRunsFile);
}

// The names PaperFigures.cpp's paperFigureFiles() gives, for any registered policy.
bool isFiguresFile(const QString &name)
{
    static const QRegularExpression comparison(QStringLiteral("^comparison-rmse\\.(png|svg)$"));
    static const QRegularExpression perPolicy(QStringLiteral("^(.+)-(trajectories|headings|error)\\.(png|svg)$"));
    if (comparison.match(name).hasMatch())
        return true;
    const QRegularExpressionMatch m = perPolicy.match(name);
    return m.hasMatch() && policyVariant(m.captured(1).toStdString()).has_value();
}

} // namespace

const OutputKind &runOutputKind()
{
    static const OutputKind kind{"msts-run", 1, isRunFile};
    return kind;
}

const OutputKind &monteCarloStudyKind()
{
    static const OutputKind kind{MonteCarloFiles::kStudyFormat, 1, isStudyFile};
    return kind;
}

const OutputKind &monteCarloShardKind()
{
    static const OutputKind kind{MonteCarloFiles::kShardFormat, 1, isShardFile};
    return kind;
}

const OutputKind &figuresOutputKind()
{
    static const OutputKind kind{"msts-figures", 1, isFiguresFile};
    return kind;
}

std::vector<const OutputKind *> runOutputKinds() { return {&runOutputKind()}; }

std::vector<const OutputKind *> monteCarloOutputKinds() { return {&monteCarloStudyKind(), &monteCarloShardKind()}; }

std::vector<const OutputKind *> figuresOutputKinds() { return {&figuresOutputKind()}; }

std::vector<const OutputKind *> allOutputKinds()
{
    return {&runOutputKind(), &monteCarloStudyKind(), &monteCarloShardKind(), &figuresOutputKind()};
}

} // namespace msts
