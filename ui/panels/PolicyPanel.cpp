#include "PolicyPanel.h"

#include "PanelSupport.h"
#include "policy/PolicyRegistry.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QVBoxLayout>

#include <cmath>

namespace msts::ui {

using panels::ChoiceBox;
using panels::fieldToolTip;
using panels::FormSection;
using panels::makeInteger;
using panels::makeNumber;
using panels::NumberSpinBox;

namespace {

QString policyDescription(const QString &name)
{
    if (name == QLatin1String("ecm"))
        return PolicyPanel::tr("Minimises the weighted trace of the next predicted covariance (paper eq. 17-19), "
                               "searching the headings on a grid or by quasi-Newton.");
    if (name == QLatin1String("mii"))
        return PolicyPanel::tr("Maximises the information increase ln det Φ (paper eq. 21) by a brute-force grid "
                               "or quasi-Newton search.");
    if (name == QLatin1String("mia"))
        return PolicyPanel::tr("MII approximated in closed form from L sampled headings per UAV (paper Sec. III-C): "
                               "nearly the same tracks, much faster.");
    if (name == QLatin1String("random"))
        return PolicyPanel::tr("Each UAV turns by a uniform random angle within its turn limit (a baseline).");
    if (name == QLatin1String("fixed"))
        return PolicyPanel::tr("The receivers do not move (a baseline).");
    return PolicyPanel::tr("A registered policy.");
}

bool isKnownPolicy(const std::string &name)
{
    return name == "ecm" || name == "mii" || name == "mia" || name == "random" || name == "fixed";
}

const QStringList &axes()
{
    static const QStringList a{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("vx"), QStringLiteral("vy")};
    return a;
}

const QStringList &varianceUnits()
{
    static const QStringList u{QStringLiteral("m²"), QStringLiteral("m²"), QStringLiteral("m²/s²"),
                               QStringLiteral("m²/s²")};
    return u;
}

QString solverKey(SolverKind kind)
{
    switch (kind) {
    case SolverKind::Grid:
        return QStringLiteral("grid");
    case SolverKind::QuasiNewton:
        return QStringLiteral("quasi-newton");
    case SolverKind::Auto:
        break;
    }
    return QStringLiteral("auto");
}

QString estimateKey(InitialEstimateKind kind)
{
    switch (kind) {
    case InitialEstimateKind::Truth:
        return QStringLiteral("truth");
    case InitialEstimateKind::Perturbed:
        return QStringLiteral("perturbed");
    case InitialEstimateKind::Explicit:
        break;
    }
    return QStringLiteral("explicit");
}

} // namespace

QString PolicyPanel::policyLabel(const QString &name)
{
    if (name == QLatin1String("ecm"))
        return tr("ECM — error covariance minimisation");
    if (name == QLatin1String("mii"))
        return tr("MII — information increase (brute force)");
    if (name == QLatin1String("mia"))
        return tr("MIA — closed-form approximation (fast)");
    if (name == QLatin1String("random"))
        return tr("Random headings");
    if (name == QLatin1String("fixed"))
        return tr("Fixed sensors (no motion)");
    return name;
}

PolicyPanel::PolicyPanel(ScenarioDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    auto *outer = new QVBoxLayout(this);
    outer->setContentsMargins(6, 6, 6, 6);
    outer->setSpacing(6);
    m_message = new panels::ValidationMessage;
    m_binder = new panels::ScenarioBinder(document, m_message, this);
    panels::ScenarioBinder *b = m_binder;

    auto *content = new QWidget;
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(0, 0, 4, 0);
    layout->setSpacing(8);
    QList<QLabel *> labels;

    // --- Heading policy ---
    FormSection policy(tr("Heading policy"), &labels);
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
    auto *description = new QLabel;
    description->setObjectName(QStringLiteral("policyDescription"));
    description->setWordWrap(true);
    description->setForegroundRole(QPalette::PlaceholderText);
    policy.form()->addRow(description);

    auto *solver = policy.row(QStringLiteral("policy.solver"), tr("Solver"), new ChoiceBox,
                              fieldToolTip(tr("Solver"), QStringLiteral("policy.solver"),
                                           tr("How ECM and MII search the headings: an exhaustive grid over each UAV's "
                                              "turn range, or bound-constrained quasi-Newton with the analytic "
                                              "gradient. Auto: the grid up to 2 mobile UAVs, quasi-Newton above."),
                                           tr("grid, quasi-newton or auto"), tr("grid (low dimension)")));
    solver->addItem(tr("Auto"), QStringLiteral("auto"));
    solver->addItem(tr("Grid (exhaustive)"), QStringLiteral("grid"));
    solver->addItem(tr("Quasi-Newton (gradient)"), QStringLiteral("quasi-newton"));
    b->bindChoice(
        solver, tr("solver"), [](Scenario &s) -> QVariant { return solverKey(s.policy.solver); },
        [](Scenario &s, const QVariant &v) {
            const QString k = v.toString();
            s.policy.solver = k == QLatin1String("grid")           ? SolverKind::Grid
                              : k == QLatin1String("quasi-newton") ? SolverKind::QuasiNewton
                                                                   : SolverKind::Auto;
        });
    auto *grid = policy.row(QStringLiteral("policy.grid_points"), tr("Grid points"), makeInteger(2, 721, tr("per UAV")),
                            fieldToolTip(tr("Grid points"), QStringLiteral("policy.grid_points"),
                                         tr("Headings G tried per mobile UAV across ± its turn limit. The grid "
                                            "evaluates G^N points for N mobile UAVs."),
                                         tr("an integer in [2, 721]; with the grid solver G^N ≤ 1e7"), tr("41")));
    b->bindInteger(grid, tr("grid points"), [](Scenario &s) { return &s.policy.gridPoints; });

    auto *samplesRow = new QWidget;
    samplesRow->setObjectName(QStringLiteral("policy.mia_samples.row"));
    auto *samplesLayout = new QHBoxLayout(samplesRow);
    samplesLayout->setContentsMargins(0, 0, 0, 0);
    auto *samplesAuto = new QCheckBox(tr("Auto"));
    samplesAuto->setObjectName(QStringLiteral("policy.mia_samples.auto"));
    auto *samples = makeInteger(1, 1000);
    samples->setObjectName(QStringLiteral("policy.mia_samples"));
    samplesLayout->addWidget(samplesAuto);
    samplesLayout->addWidget(samples, 1);
    const QString samplesTip = fieldToolTip(tr("MIA samples"), QStringLiteral("policy.mia_samples"),
                                            tr("Headings L sampled per UAV to fit MIA's closed-form model. Auto: "
                                               "max(10, 4M + 2) for M transmitters."),
                                            tr("auto, or an integer in [4M + 1, 1000]"), tr("L = 10"));
    samplesAuto->setToolTip(samplesTip);
    samples->setToolTip(samplesTip);
    labels.push_back(panels::addRow(policy.form(), tr("MIA samples"), samplesRow, samplesTip));
    b->bindBool(
        samplesAuto, tr("MIA samples"), [](Scenario &s) -> std::optional<bool> { return s.policy.miaSamples == 0; },
        [](Scenario &s, bool automatic) {
            s.policy.miaSamples = automatic ? 0 : s.policy.resolvedMiaSamples(int(s.transmitters.size()));
        });
    b->bindInteger(samples, tr("MIA samples"),
                   [](Scenario &s) { return s.policy.miaSamples > 0 ? &s.policy.miaSamples : nullptr; });

    auto *standoff =
        policy.row(QStringLiteral("policy.standoff_m"), tr("Standoff"), makeNumber(0.0, 1e4, 3, tr("km"), 0.5),
                   fieldToolTip(tr("Standoff distance"), QStringLiteral("policy.standoff_m"),
                                tr("Minimum distance d_min between each UAV's next position and the "
                                   "predicted target, for the optimising policies (MODEL.md 7.6). 0 is "
                                   "off. Keeps UAVs from overflying the target, where the EKF can "
                                   "diverge. Shown in km (the file stores metres)."),
                                tr("≥ 0 km"), tr("0 (off); 2 km avoids divergence")));
    b->bindNumber(
        standoff, tr("standoff"), [](Scenario &s) { return &s.policy.standoffM; }, 3);
    auto *horizon = policy.row(QStringLiteral("policy.horizon_steps"), tr("Horizon steps"), makeInteger(1, 1000),
                               fieldToolTip(tr("Receding horizon"), QStringLiteral("policy.horizon_steps"),
                                            tr("Steps ahead ECM would plan over (MODEL.md 7.7). Not implemented yet, "
                                               "so it stays 1."),
                                            tr("1"), tr("1")));
    horizon->setEnabled(false);
    b->bindInteger(horizon, tr("horizon"), [](Scenario &s) { return &s.policy.horizonSteps; });
    layout->addWidget(policy.group());

    FormSection weights(tr("ECM weights W"), &labels);
    weights.group()->setObjectName(QStringLiteral("policy.ecm_weights"));
    for (int i = 0; i < 4; ++i) {
        auto *w = weights.row(QStringLiteral("policy.ecm_weights.%1").arg(i), tr("Weight %1").arg(axes()[i]),
                              makeNumber(0.0, 1e6, 4, QString(), 0.1),
                              fieldToolTip(tr("ECM weight, %1").arg(axes()[i]),
                                           QStringLiteral("policy.ecm_weights[%1]").arg(i),
                                           tr("Diagonal of W in ECM's cost tr(W P): weighs the %1 error against the "
                                              "others (position against velocity).")
                                               .arg(axes()[i]),
                                           tr("≥ 0, not all four 0"), tr("W = diag(1, 1, 1, 1)")));
        b->bindNumber(w, tr("ECM weight %1").arg(axes()[i]), [i](Scenario &s) { return &s.policy.ecmWeights[i]; });
    }
    layout->addWidget(weights.group());

    // --- Time ---
    FormSection time(tr("Time"), &labels);
    auto *step = time.row(QStringLiteral("time.step_s"), tr("Time step"), makeNumber(0.0, 60.0, 3, tr("s"), 0.5),
                          fieldToolTip(tr("Time step"), QStringLiteral("time.step_s"),
                                       tr("Δt between decisions and measurements."),
                                       tr("(0, 60] s; the duration must be a whole number of steps"), tr("1 s")));
    b->bindNumber(step, tr("time step"), [](Scenario &s) { return &s.time.stepS; });
    auto *duration =
        time.row(QStringLiteral("time.duration_s"), tr("Duration"), makeNumber(0.0, 1e8, 3, tr("s"), 100.0),
                 fieldToolTip(tr("Duration"), QStringLiteral("time.duration_s"), tr("Simulated time of a run."),
                              tr("> 0 s, a whole number of at most 1 000 000 steps"), tr("1500 s")));
    b->bindNumber(duration, tr("duration"), [](Scenario &s) { return &s.time.durationS; });
    auto *steps = time.row(QStringLiteral("time.steps"), tr("Steps"), new QLabel,
                           fieldToolTip(tr("Steps"), QStringLiteral("duration_s / step_s"),
                                        tr("Number of steps K of a run (derived)."), tr("1 to 1 000 000"), tr("1500")));
    auto *seed = time.row(QStringLiteral("seed"), tr("Seed"), makeNumber(0.0, 9007199254740991.0, 0, QString()),
                          fieldToolTip(tr("Random seed"), QStringLiteral("seed"),
                                       tr("Seeds every random stream (noise, perturbed start, random policy): the same "
                                          "seed gives the same run."),
                                       tr("an integer in [0, 2^53)"), tr("1")));
    b->bindNumber(
        seed, tr("seed"), [](Scenario &s) -> std::optional<double> { return static_cast<double>(s.seed); },
        [](Scenario &s, double v) { s.seed = static_cast<std::uint64_t>(std::llround(std::max(0.0, v))); });
    layout->addWidget(time.group());

    // --- Measurements and environment ---
    FormSection measurement(tr("Measurements and noise"), &labels);
    auto *kind = measurement.row(QStringLiteral("measurement.kind"), tr("Kind"), new ChoiceBox,
                                 fieldToolTip(tr("Measurement kind"), QStringLiteral("measurement.kind"),
                                              tr("Delay: each channel measures its bistatic delay and Doppler (paper "
                                                 "eq. 1). TDOA: delays relative to the direct path (paper footnote 1, "
                                                 "MODEL.md sec. 4)."),
                                              tr("delay or tdoa"), tr("delay")));
    kind->addItem(tr("Delay and Doppler"), QStringLiteral("delay"));
    kind->addItem(tr("TDOA and Doppler"), QStringLiteral("tdoa"));
    b->bindChoice(
        kind, tr("measurement kind"),
        [](Scenario &s) -> QVariant {
            return s.measurement.kind == MeasurementKind::Tdoa ? QStringLiteral("tdoa") : QStringLiteral("delay");
        },
        [](Scenario &s, const QVariant &v) {
            s.measurement.kind = v.toString() == QLatin1String("tdoa") ? MeasurementKind::Tdoa : MeasurementKind::Delay;
        });
    auto *noise = measurement.row(QStringLiteral("measurement.noise"), tr("Noise"), new QCheckBox(tr("On")),
                                  fieldToolTip(tr("Measurement noise"), QStringLiteral("measurement.noise"),
                                               tr("Unchecked: noise-free measurements, for exact checks and "
                                                  "demonstrations. The filter still uses R."),
                                               tr("true or false"), tr("true")));
    b->bindBool(noise, tr("measurement noise"), [](Scenario &s) { return &s.measurement.noise; });
    auto *floorDelay = measurement.row(
        QStringLiteral("measurement.floor_delay_s"), tr("Delay floor"), makeNumber(0.0, 1e9, 4, tr("ns"), 0.1),
        fieldToolTip(tr("Delay accuracy floor"), QStringLiteral("measurement.floor_delay_s"),
                     tr("Smallest delay standard deviation, whatever the SNR. Shown in "
                        "ns (the file stores seconds)."),
                     tr("≥ 0 ns"), tr("0 (none)")));
    b->bindNumber(
        floorDelay, tr("delay floor"), [](Scenario &s) { return &s.measurement.floorDelayS; }, -9);
    auto *floorDoppler = measurement.row(
        QStringLiteral("measurement.floor_doppler_hz"), tr("Doppler floor"), makeNumber(0.0, 1e6, 4, tr("Hz"), 0.1),
        fieldToolTip(tr("Doppler accuracy floor"), QStringLiteral("measurement.floor_doppler_hz"),
                     tr("Smallest Doppler standard deviation, whatever the SNR."), tr("≥ 0 Hz"), tr("0 (none)")));
    b->bindNumber(floorDoppler, tr("Doppler floor"), [](Scenario &s) { return &s.measurement.floorDopplerHz; });
    auto *temperature = measurement.row(
        QStringLiteral("environment.noise_temperature_k"), tr("Noise temp."), makeNumber(0.0, 1e4, 2, tr("K"), 10.0),
        fieldToolTip(tr("Noise temperature"), QStringLiteral("environment.noise_temperature_k"),
                     tr("Reference temperature T₀ of the receivers' thermal noise "
                        "k T₀ B F."),
                     tr("(0, 10 000] K"), tr("290 K")));
    b->bindNumber(temperature, tr("noise temperature"), [](Scenario &s) { return &s.noiseTemperatureK; });
    layout->addWidget(measurement.group());

    // --- Filter ---
    FormSection filter(tr("Filter (EKF)"), &labels);
    auto *start = filter.row(QStringLiteral("filter.initial_estimate"), tr("Start from"), new ChoiceBox,
                             fieldToolTip(tr("Initial estimate"), QStringLiteral("filter.initial_estimate"),
                                          tr("Where each target's filter starts unless the target says otherwise: at "
                                             "the truth, drawn from N(truth, P₀), or at given values."),
                                          tr("\"truth\", \"perturbed\" or [x, y, vx, vy]"), tr("truth")));
    start->addItem(tr("Truth"), QStringLiteral("truth"));
    start->addItem(tr("Perturbed: N(truth, P₀)"), QStringLiteral("perturbed"));
    start->addItem(tr("Explicit values"), QStringLiteral("explicit"));
    b->bindChoice(
        start, tr("initial estimate"),
        [](Scenario &s) -> QVariant { return estimateKey(s.filter.initialEstimate.kind); },
        [](Scenario &s, const QVariant &v) {
            const QString k = v.toString();
            InitialEstimate &e = s.filter.initialEstimate;
            if (k == QLatin1String("explicit")) {
                if (e.kind != InitialEstimateKind::Explicit && !s.targets.empty())
                    e.value = s.targets.front().initialState();
                e.kind = InitialEstimateKind::Explicit;
            } else {
                e.kind = k == QLatin1String("perturbed") ? InitialEstimateKind::Perturbed : InitialEstimateKind::Truth;
                e.value = Vec4::Zero();
            }
        });
    const QStringList estimateUnits{tr("km"), tr("km"), tr("m/s"), tr("m/s")};
    QList<NumberSpinBox *> estimateBoxes;
    for (int i = 0; i < 4; ++i) {
        const bool isPosition = i < 2;
        auto *box = filter.row(
            QStringLiteral("filter.initial_estimate.%1").arg(i), tr("Estimate %1").arg(axes()[i]),
            isPosition ? makeNumber(-1e4, 1e4, 3, estimateUnits[i]) : makeNumber(-1e5, 1e5, 3, estimateUnits[i]),
            fieldToolTip(tr("Initial estimate, %1").arg(axes()[i]),
                         QStringLiteral("filter.initial_estimate[%1]").arg(i),
                         tr("The filter's initial state x̂₀, used with \"Explicit values\"."),
                         isPosition ? tr("|%1| ≤ 10 000 km").arg(axes()[i]) : tr("any finite number")));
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
    for (int i = 0; i < 4; ++i) {
        auto *q = filter.row(QStringLiteral("filter.process_noise.%1").arg(i), tr("Q %1").arg(axes()[i]),
                             makeNumber(0.0, 1e12, 4, varianceUnits()[i]),
                             fieldToolTip(tr("Filter process noise, %1").arg(axes()[i]),
                                          QStringLiteral("filter.process_noise[%1]").arg(i),
                                          tr("Diagonal of the Q the filter assumes per step (may differ from the "
                                             "targets' true Q, to study mismatch)."),
                                          tr("≥ 0 %1").arg(varianceUnits()[i]), tr("Q = diag(50, 50, 3, 3)")));
        b->bindNumber(q, tr("filter process noise %1").arg(axes()[i]),
                      [i](Scenario &s) { return &s.filter.processNoise[i]; });
    }
    for (int i = 0; i < 4; ++i) {
        auto *p = filter.row(QStringLiteral("filter.initial_covariance.%1").arg(i), tr("P₀ %1").arg(axes()[i]),
                             makeNumber(0.0, 1e12, 4, varianceUnits()[i]),
                             fieldToolTip(tr("Initial covariance, %1").arg(axes()[i]),
                                          QStringLiteral("filter.initial_covariance[%1]").arg(i),
                                          tr("Diagonal of P₀|₀, the filter's initial uncertainty (and the spread of a "
                                             "perturbed start)."),
                                          tr("> 0 %1").arg(varianceUnits()[i]), tr("P₀ = I")));
        b->bindNumber(p, tr("initial covariance %1").arg(axes()[i]),
                      [i](Scenario &s) { return &s.filter.initialCovariance[i]; });
    }
    layout->addWidget(filter.group());

    FormSection metrics(tr("Metrics"), &labels);
    auto *divergence =
        metrics.row(QStringLiteral("metrics.divergence_m"), tr("Divergence"), makeNumber(0.0, 1e4, 3, tr("km"), 0.5),
                    fieldToolTip(tr("Divergence threshold"), QStringLiteral("metrics.divergence_m"),
                                 tr("A run counts as diverged when any step's position error exceeds "
                                    "this. Shown in km (the file stores metres)."),
                                 tr("> 0 km"), tr("5 km")));
    b->bindNumber(
        divergence, tr("divergence threshold"), [](Scenario &s) { return &s.divergenceM; }, 3);
    layout->addWidget(metrics.group());

    // --- Scenario ---
    FormSection about(tr("Scenario"), &labels);
    auto *scenarioName = about.row(QStringLiteral("name"), tr("Name"), new QLineEdit,
                                   fieldToolTip(tr("Scenario name"), QStringLiteral("name"),
                                                tr("Names the scenario in run outputs and charts. Applied when you "
                                                   "press Return or leave the field."),
                                                tr("a string; absent in a file means the file's name")));
    b->bindText(scenarioName, tr("scenario name"), [](Scenario &s) { return &s.name; });
    auto *scenarioDescription =
        about.row(QStringLiteral("description"), tr("Description"), new QLineEdit,
                  fieldToolTip(tr("Description"), QStringLiteral("description"),
                               tr("Free text: where the scenario comes from, what it shows."), tr("a string")));
    b->bindText(scenarioDescription, tr("description"), [](Scenario &s) { return &s.description; });
    layout->addWidget(about.group());
    layout->addStretch(1);
    panels::alignLabelColumns(labels);

    // What applies to which policy (MODEL.md sec. 7): the search settings to ECM and MII, the
    // samples to MIA, the weights to ECM, the standoff to every optimising policy. A policy
    // registered later is given everything.
    QGroupBox *weightsGroup = weights.group();
    QFormLayout *filterForm = filter.form();
    b->onRefresh([solver, grid, samplesAuto, samples, weightsGroup, standoff, description, steps, estimateBoxes,
                  filterForm](Scenario &s) {
        const std::string &p = s.policy.name;
        const bool known = isKnownPolicy(p);
        const bool searches = p == "ecm" || p == "mii" || !known;
        solver->setEnabled(searches);
        grid->setEnabled(searches && s.policy.solver != SolverKind::QuasiNewton);
        const bool sampled = p == "mia" || !known;
        samplesAuto->setEnabled(sampled);
        samples->setEnabled(sampled && s.policy.miaSamples > 0);
        if (s.policy.miaSamples == 0)
            samples->setValue(s.policy.resolvedMiaSamples(int(s.transmitters.size())));
        weightsGroup->setEnabled(p == "ecm" || !known);
        standoff->setEnabled(p == "ecm" || p == "mii" || p == "mia" || !known);
        description->setText(policyDescription(QString::fromStdString(p)));

        const int mobile = s.mobileReceiverCount();
        // Say what auto resolves to for this team (the grid up to 2 mobile UAVs).
        const QString uavs = mobile == 1 ? tr("1 mobile UAV") : tr("%1 mobile UAVs").arg(mobile);
        solver->setItemText(0, mobile <= 2 ? tr("Auto → grid") : tr("Auto → quasi-Newton"));
        solver->setItemData(0,
                            mobile <= 2 ? tr("Auto: the grid here (%1; quasi-Newton above 2)").arg(uavs)
                                        : tr("Auto: quasi-Newton here (%1; the grid up to 2)").arg(uavs),
                            Qt::ToolTipRole);

        steps->setText(tr("%L1").arg(s.time.steps()));
        // The explicit start values are rare: shown only when chosen.
        for (NumberSpinBox *box : estimateBoxes)
            filterForm->setRowVisible(box, s.filter.initialEstimate.kind == InitialEstimateKind::Explicit);
    });

    outer->addWidget(panels::makeScrollPage(content), 1);
    outer->addWidget(m_message);

    connect(m_document, &ScenarioDocument::scenarioChanged, this, &PolicyPanel::refresh);
    refresh();
}

void PolicyPanel::refresh()
{
    m_binder->refresh();
}

} // namespace msts::ui
