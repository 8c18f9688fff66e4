#include "FilterPanel.h"

#include "PanelSupport.h"
#include "SchemaFields.h"
#include "StateAxes.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QVBoxLayout>

namespace msts::ui::panels {

namespace {

} // namespace

FilterPanel::FilterPanel(ScenarioBinder *b, QList<QLabel *> *alignedLabels, QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(8); // as between the page's other sections

    FormSection filter(tr("Filter (EKF)"), alignedLabels);
    addInitialEstimate(filter, b);
    addNoiseAndCovariance(filter, b);
    layout->addWidget(filter.group());

    FormSection metrics(tr("Metrics"), alignedLabels);
    auto *divergence =
        metrics.row(QStringLiteral("metrics.divergence_m"), tr("Divergence"),
                    makeNumber(field(SchemaObject::Metrics, "divergence_m"), 3, Shown{tr("km"), 3, 1e4}, 0.5),
                    fieldToolTip(tr("Divergence threshold"), QStringLiteral("metrics.divergence_m"),
                                 tr("A run counts as diverged when any step's position error exceeds "
                                    "this. Shown in km (the file stores metres)."),
                                 validText(field(SchemaObject::Metrics, "divergence_m"), Shown{tr("km"), 3, 1e4}),
                                 paperText(field(SchemaObject::Metrics, "divergence_m"))));
    b->bindNumber(
        divergence, tr("divergence threshold"), [](Scenario &s) { return &s.divergenceM; }, 3);
    layout->addWidget(metrics.group());
}

void FilterPanel::addInitialEstimate(FormSection &filter, ScenarioBinder *b)
{
    auto *start = filter.row(QStringLiteral("filter.initial_estimate"), tr("Start from"), new ChoiceBox,
                             fieldToolTip(tr("Initial estimate"), QStringLiteral("filter.initial_estimate"),
                                          tr("Where each target's filter starts unless the target says otherwise: at "
                                             "the truth, drawn from N(truth, P₀), or at given values."),
                                          tr("\"truth\", \"perturbed\" or [x, y, vx, vy]"), tr("truth")));
    start->addItem(tr("Truth"), estimateChoiceKey(InitialEstimateKind::Truth));
    start->addItem(tr("Perturbed: N(truth, P₀)"), estimateChoiceKey(InitialEstimateKind::Perturbed));
    start->addItem(tr("Explicit values"), estimateChoiceKey(InitialEstimateKind::Explicit));
    b->bindChoice(
        start, tr("initial estimate"),
        [](Scenario &s) -> QVariant { return estimateChoiceKey(s.filter.initialEstimate.kind); },
        [](Scenario &s, const QVariant &v) {
            const QString k = v.toString();
            InitialEstimate &e = s.filter.initialEstimate;
            if (estimateKindOfChoice(k) == InitialEstimateKind::Explicit) {
                if (e.kind != InitialEstimateKind::Explicit && !s.targets.empty())
                    e.value = s.targets.front().initialState();
                e.kind = InitialEstimateKind::Explicit;
            } else {
                e.kind = estimateKindOfChoice(k);
                e.value = Vec4::Zero();
            }
        });
    const QStringList estimateUnits{tr("km"), tr("km"), tr("m/s"), tr("m/s")};
    QList<NumberSpinBox *> estimateBoxes;
    for (int i = 0; i < 4; ++i) {
        const bool isPosition = i < 2;
        auto *box =
            filter.row(QStringLiteral("filter.initial_estimate.%1").arg(i), tr("Estimate %1").arg(axes()[i]),
                       isPosition ? makeNumber(field(SchemaObject::Filter, "initial_estimate"), 3, kShownKm)
                                  : makeNumber(-1e5, 1e5, 3, estimateUnits[i]),
                       fieldToolTip(tr("Initial estimate, %1").arg(axes()[i]),
                                    QStringLiteral("filter.initial_estimate[%1]").arg(i),
                                    tr("The filter's initial state x̂₀, used with \"Explicit values\"."),
                                    isPosition ? validText(field(SchemaObject::Filter, "initial_estimate"), kShownKm)
                                               : tr("any finite number"),
                                    paperText(field(SchemaObject::Filter, "initial_estimate"))));
        b->bindNumber(
            box, tr("initial estimate %1").arg(axes()[i]),
            [i](Scenario &s) -> std::optional<double> {
                return s.filter.initialEstimate.kind == InitialEstimateKind::Explicit
                           ? s.filter.initialEstimate.value[i]
                           : 0.0;
            },
            [i](Scenario &s, double v) {
                if (s.filter.initialEstimate.kind == InitialEstimateKind::Explicit)
                    s.filter.initialEstimate.value[i] = v;
            },
            isPosition ? 3 : 0);
        estimateBoxes.push_back(box);
    }
    // The explicit start values are rare: shown only when chosen.
    QFormLayout *filterForm = filter.form();
    b->onRefresh([estimateBoxes, filterForm](Scenario &s) {
        for (NumberSpinBox *box : estimateBoxes)
            filterForm->setRowVisible(box, s.filter.initialEstimate.kind == InitialEstimateKind::Explicit);
    });
}

void FilterPanel::addNoiseAndCovariance(FormSection &filter, ScenarioBinder *b)
{
    for (int i = 0; i < 4; ++i) {
        auto *q = filter.row(
            QStringLiteral("filter.process_noise.%1").arg(i), tr("Q %1").arg(axes()[i]),
            makeNumber(field(SchemaObject::Filter, "process_noise"), 4, Shown{varianceUnits()[i], 0, 1e12}),
            fieldToolTip(tr("Filter process noise, %1").arg(axes()[i]),
                         QStringLiteral("filter.process_noise[%1]").arg(i),
                         tr("Diagonal of the Q the filter assumes per step (may differ from the "
                            "targets' true Q, to study mismatch)."),
                         validText(field(SchemaObject::Filter, "process_noise"), Shown{varianceUnits()[i], 0, 1e12}),
                         paperText(field(SchemaObject::Filter, "process_noise"))));
        b->bindNumber(q, tr("filter process noise %1").arg(axes()[i]),
                      [i](Scenario &s) { return &s.filter.processNoise[i]; });
    }
    for (int i = 0; i < 4; ++i) {
        auto *p = filter.row(
            QStringLiteral("filter.initial_covariance.%1").arg(i), tr("P₀ %1").arg(axes()[i]),
            makeNumber(field(SchemaObject::Filter, "initial_covariance"), 4, Shown{varianceUnits()[i], 0, 1e12}),
            fieldToolTip(
                tr("Initial covariance, %1").arg(axes()[i]), QStringLiteral("filter.initial_covariance[%1]").arg(i),
                tr("Diagonal of P₀|₀, the filter's initial uncertainty (and the spread of a "
                   "perturbed start)."),
                validText(field(SchemaObject::Filter, "initial_covariance"), Shown{varianceUnits()[i], 0, 1e12}),
                paperText(field(SchemaObject::Filter, "initial_covariance"))));
        b->bindNumber(p, tr("initial covariance %1").arg(axes()[i]),
                      [i](Scenario &s) { return &s.filter.initialCovariance[i]; });
    }
}

} // namespace msts::ui::panels
