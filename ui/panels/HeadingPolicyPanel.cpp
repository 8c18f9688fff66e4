#include "HeadingPolicyPanel.h"

#include "PanelSupport.h"
#include "PolicyCatalog.h"
#include "PolicyPanel.h"
#include "SchemaFields.h"
#include "StateAxes.h"
#include "policy/PolicyRegistry.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

namespace msts::ui::panels {

namespace {

// The solver's name in the file (the combo box's data).
QString solverKey(SolverKind kind)
{
    const std::string_view name = scenariofile::nameOf(kind);
    return QString::fromLatin1(name.data(), static_cast<qsizetype>(name.size()));
}

} // namespace

HeadingPolicyPanel::HeadingPolicyPanel(ScenarioBinder *b, QList<QLabel *> *alignedLabels, QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(8); // as between the page's other sections

    FormSection policy(tr("Heading policy"), alignedLabels);
    addPolicyChoice(policy, b);
    addSearchSettings(policy, b);
    addMiaSamples(policy, b, alignedLabels);
    addStandoffAndHorizon(policy, b);
    layout->addWidget(policy.group());
    layout->addWidget(addEcmWeights(b, alignedLabels));
    b->onRefresh([this](Scenario &s) { showWhatApplies(s); });
}

void HeadingPolicyPanel::addPolicyChoice(FormSection &policy, ScenarioBinder *b)
{
    // The policy's label is long ("MIA — closed-form approximation (fast)"): the combo spans the
    // form's width, under the group's title, instead of sitting in the narrow field column.
    auto *name = new ChoiceBox;
    name->setObjectName(QStringLiteral("policy.name"));
    name->setToolTip(fieldToolTip(tr("Heading policy"), QStringLiteral("policy.name"),
                                  tr("How the mobile UAVs choose their headings each step (MODEL.md sec. 7)."),
                                  tr("a registered policy"), tr("ECM, MII, MIA (L = 10), random, fixed")));
    policy.form()->addRow(name);
    for (const std::string &n : policyNames())
        name->addItem(policyLabel(QString::fromStdString(n)), QString::fromStdString(n));
    b->bindChoice(
        name, tr("policy"), [](Scenario &s) -> QVariant { return QString::fromStdString(s.policy.name); },
        [](Scenario &s, const QVariant &v) { s.policy.name = v.toString().toStdString(); });
    m_description = new QLabel;
    m_description->setObjectName(QStringLiteral("policyDescription"));
    m_description->setWordWrap(true);
    m_description->setForegroundRole(QPalette::PlaceholderText);
    policy.form()->addRow(m_description);
}

void HeadingPolicyPanel::addSearchSettings(FormSection &policy, ScenarioBinder *b)
{
    m_solver = policy.row(QStringLiteral("policy.solver"), tr("Solver"), new ChoiceBox,
                              fieldToolTip(tr("Solver"), QStringLiteral("policy.solver"),
                                           tr("How ECM and MII search the headings: an exhaustive grid over each UAV's "
                                              "turn range, or bound-constrained quasi-Newton with the analytic "
                                              "gradient. Auto: the grid up to 2 mobile UAVs, quasi-Newton above."),
                                           tr("grid, quasi-newton or auto"),
                                           paperText(field(SchemaObject::Policy, "solver"))));
    m_solver->addItem(tr("Auto"), solverKey(SolverKind::Auto));
    m_solver->addItem(tr("Grid (exhaustive)"), solverKey(SolverKind::Grid));
    m_solver->addItem(tr("Quasi-Newton (gradient)"), solverKey(SolverKind::QuasiNewton));
    b->bindChoice(
        m_solver, tr("solver"), [](Scenario &s) -> QVariant { return solverKey(s.policy.solver); },
        [](Scenario &s, const QVariant &v) {
            s.policy.solver = scenariofile::solverNamed(v.toString().toStdString()).value_or(SolverKind::Auto);
        });
    m_grid = policy.row(QStringLiteral("policy.grid_points"), tr("Grid points"),
                        makeInteger(field(SchemaObject::Policy, "grid_points"), tr("per UAV")),
                        fieldToolTip(tr("Grid points"), QStringLiteral("policy.grid_points"),
                                     tr("Headings G tried per mobile UAV across ± its turn limit. The grid "
                                        "evaluates G^N points for N mobile UAVs."),
                                     validText(field(SchemaObject::Policy, "grid_points"), Shown{}),
                                     paperText(field(SchemaObject::Policy, "grid_points"))));
    b->bindInteger(m_grid, tr("grid points"), [](Scenario &s) { return &s.policy.gridPoints; });
}

void HeadingPolicyPanel::addMiaSamples(FormSection &policy, ScenarioBinder *b, QList<QLabel *> *alignedLabels)
{
    auto *samplesRow = new QWidget;
    samplesRow->setObjectName(QStringLiteral("policy.mia_samples.row"));
    auto *samplesLayout = new QHBoxLayout(samplesRow);
    samplesLayout->setContentsMargins(0, 0, 0, 0);
    m_samplesAuto = new QCheckBox(tr("Auto"));
    m_samplesAuto->setObjectName(QStringLiteral("policy.mia_samples.auto"));
    // From 1: the least valid count depends on the transmitters, and the validator says so.
    m_samples = makeInteger(1, static_cast<int>(field(SchemaObject::Policy, "mia_samples").range.hi));
    m_samples->setObjectName(QStringLiteral("policy.mia_samples"));
    samplesLayout->addWidget(m_samplesAuto);
    samplesLayout->addWidget(m_samples, 1);
    const QString samplesTip = fieldToolTip(tr("MIA samples"), QStringLiteral("policy.mia_samples"),
                                            tr("Headings L sampled per UAV to fit MIA's closed-form model. Auto: "
                                               "max(10, 4M + 2) for M transmitters."),
                                            tr("auto, or an integer in [4M + 1, 1000]"), tr("L = 10"));
    m_samplesAuto->setToolTip(samplesTip);
    m_samples->setToolTip(samplesTip);
    alignedLabels->push_back(panels::addRow(policy.form(), tr("MIA samples"), samplesRow, samplesTip));
    b->bindBool(
        m_samplesAuto, tr("MIA samples"), [](Scenario &s) -> std::optional<bool> { return s.policy.miaSamples == 0; },
        [](Scenario &s, bool automatic) {
            s.policy.miaSamples = automatic ? 0 : s.policy.resolvedMiaSamples(int(s.transmitters.size()));
        });
    b->bindInteger(m_samples, tr("MIA samples"),
                   [](Scenario &s) { return s.policy.miaSamples > 0 ? &s.policy.miaSamples : nullptr; });
}

void HeadingPolicyPanel::addStandoffAndHorizon(FormSection &policy, ScenarioBinder *b)
{
    m_standoff = policy.row(QStringLiteral("policy.standoff_m"), tr("Standoff"),
                            makeNumber(field(SchemaObject::Policy, "standoff_m"), 3, Shown{tr("km"), 3, 1e4}, 0.5),
                            fieldToolTip(tr("Standoff distance"), QStringLiteral("policy.standoff_m"),
                                         tr("Minimum distance d_min between each UAV's next position and the "
                                            "predicted target, for the optimising policies (MODEL.md 7.6). 0 is "
                                            "off. Keeps UAVs from overflying the target, where the EKF can "
                                            "diverge. Shown in km (the file stores metres)."),
                                         validText(field(SchemaObject::Policy, "standoff_m"), Shown{tr("km"), 3, 1e4}),
                                         paperText(field(SchemaObject::Policy, "standoff_m"))));
    b->bindNumber(
        m_standoff, tr("standoff"), [](Scenario &s) { return &s.policy.standoffM; }, 3);
    m_horizon = policy.row(QStringLiteral("policy.horizon_steps"), tr("Horizon steps"),
                           makeInteger(field(SchemaObject::Policy, "horizon_steps")),
                           fieldToolTip(tr("Receding horizon"), QStringLiteral("policy.horizon_steps"),
                                        tr("Steps H that ECM and MII plan ahead (MODEL.md 7.7): they choose the "
                                           "turns of the next H steps, fly the first and plan again. 1 is the "
                                           "paper's greedy policy. While a run is paused the map draws each "
                                           "UAV's plan ahead of it as a dashed line."),
                                        validText(field(SchemaObject::Policy, "horizon_steps"), Shown{}),
                                        paperText(field(SchemaObject::Policy, "horizon_steps"))));
    b->bindInteger(m_horizon, tr("horizon"), [](Scenario &s) { return &s.policy.horizonSteps; });
}

QGroupBox *HeadingPolicyPanel::addEcmWeights(ScenarioBinder *b, QList<QLabel *> *alignedLabels)
{
    FormSection weights(tr("ECM weights W"), alignedLabels);
    weights.group()->setObjectName(QStringLiteral("policy.ecm_weights"));
    for (int i = 0; i < 4; ++i) {
        auto *w = weights.row(
            QStringLiteral("policy.ecm_weights.%1").arg(i), tr("Weight %1").arg(axes()[i]),
            makeNumber(field(SchemaObject::Policy, "ecm_weights"), 4, Shown{QString(), 0, 1e6}, 0.1),
            fieldToolTip(tr("ECM weight, %1").arg(axes()[i]), QStringLiteral("policy.ecm_weights[%1]").arg(i),
                         tr("Diagonal of W in ECM's cost tr(W P): weighs the %1 error against the "
                            "others (position against velocity).")
                             .arg(axes()[i]),
                         validText(field(SchemaObject::Policy, "ecm_weights"), Shown{QString(), 0, 1e6}),
                         paperText(field(SchemaObject::Policy, "ecm_weights"))));
        b->bindNumber(w, tr("ECM weight %1").arg(axes()[i]), [i](Scenario &s) { return &s.policy.ecmWeights[i]; });
    }
    m_weights = weights.group();
    return m_weights;
}

void HeadingPolicyPanel::showWhatApplies(const Scenario &s)
{
    // What applies to which policy (MODEL.md sec. 7): the search settings to ECM and MII, the
    // samples to MIA, the weights to ECM, the standoff to every optimising policy. A policy
    // registered later is given everything.
    const PolicyEntry *entry = policyEntry(s.policy.name);
    const bool searches = !entry || entry->searches;
    m_solver->setEnabled(searches);
    m_grid->setEnabled(searches && s.policy.solver != SolverKind::QuasiNewton);
    const bool sampled = !entry || entry->sampled;
    m_samplesAuto->setEnabled(sampled);
    m_samples->setEnabled(sampled && s.policy.miaSamples > 0);
    if (s.policy.miaSamples == 0)
        m_samples->setValue(s.policy.resolvedMiaSamples(int(s.transmitters.size())));
    m_weights->setEnabled(!entry || entry->weighted);
    m_standoff->setEnabled(!entry || entry->standoff);
    // Only ECM and MII plan ahead; another policy keeps 1 (a larger value is the validator's error).
    m_horizon->setEnabled(!entry || entry->searches || s.policy.horizonSteps != 1);
    m_description->setText(policyDescription(QString::fromStdString(s.policy.name)));

    const int mobile = s.mobileReceiverCount();
    // Say what auto resolves to for this team (the grid up to 2 mobile UAVs).
    const QString uavs = mobile == 1 ? tr("1 mobile UAV") : tr("%1 mobile UAVs").arg(mobile);
    m_solver->setItemText(0, mobile <= 2 ? tr("Auto → grid") : tr("Auto → quasi-Newton"));
    m_solver->setItemData(0,
                          mobile <= 2 ? tr("Auto: the grid here (%1; quasi-Newton above 2)").arg(uavs)
                                      : tr("Auto: quasi-Newton here (%1; the grid up to 2)").arg(uavs),
                          Qt::ToolTipRole);
}

} // namespace msts::ui::panels
