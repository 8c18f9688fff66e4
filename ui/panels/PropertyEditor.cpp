#include "PropertyEditor.h"

#include "PanelSupport.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace msts::ui {

using panels::ChoiceBox;
using panels::fieldToolTip;
using panels::FormSection;
using panels::makeInteger;
using panels::makeNumber;
using panels::NumberSpinBox;

namespace {

constexpr double kPositionLimitKm = 10000.0; // FORMATS.md: positions within 1e7 m

// A field of the shown entity, or nullptr when another kind is shown.
template <typename Entity, typename Lookup, typename T>
auto member(Lookup lookup, T Entity::*field)
{
    return [lookup, field](Scenario &s) -> T * {
        Entity *e = lookup(s);
        return e ? &(e->*field) : nullptr;
    };
}

// Component i of a vector field (position_m, velocity_mps, process_noise) of the shown entity.
template <typename Entity, typename Lookup, typename V>
auto component(Lookup lookup, V Entity::*field, int i)
{
    return [lookup, field, i](Scenario &s) -> double * {
        Entity *e = lookup(s);
        return e ? &(e->*field)[i] : nullptr;
    };
}

QString positionTip(const QString &axis, const QString &key, const QString &what, const QString &paper)
{
    return fieldToolTip(QObject::tr("Position %1").arg(axis), key,
                        QObject::tr("%1 coordinate of %2, shown in km (the file stores metres). x is east, "
                                    "y is north of the map origin.")
                            .arg(axis == QLatin1String("x") ? QObject::tr("East") : QObject::tr("North"), what),
                        QObject::tr("|%1| ≤ 10 000 km").arg(axis), paper);
}

QString nameTip(const QString &what)
{
    return fieldToolTip(QObject::tr("Name"), QStringLiteral("name"),
                        QObject::tr("The %1's name, used on the map, in charts and in the output files.").arg(what),
                        QObject::tr("not empty, unique across transmitters, receivers and targets; applied "
                                    "when you press Return or leave the field"));
}

QVBoxLayout *pageLayout(QWidget *page)
{
    auto *layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 0, 4, 0);
    layout->setSpacing(8);
    return layout;
}

QString kindName(EntityKind kind)
{
    switch (kind) {
    case EntityKind::Transmitter:
        return PropertyEditor::tr("Transmitter");
    case EntityKind::Receiver:
        return PropertyEditor::tr("UAV receiver");
    case EntityKind::Target:
        break;
    }
    return PropertyEditor::tr("Target");
}

} // namespace

PropertyEditor::PropertyEditor(ScenarioDocument *document, QWidget *parent)
    : QWidget(parent)
    , m_document(document)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    layout->setSpacing(6);

    m_title = new QLabel;
    m_title->setObjectName(QStringLiteral("propertyTitle"));
    m_title->setTextFormat(Qt::RichText);
    m_title->setWordWrap(true);
    layout->addWidget(m_title);

    m_message = new panels::ValidationMessage;
    m_transmitterBinder = new panels::ScenarioBinder(document, m_message, this);
    m_receiverBinder = new panels::ScenarioBinder(document, m_message, this);
    m_targetBinder = new panels::ScenarioBinder(document, m_message, this);
    for (panels::ScenarioBinder *b : {m_transmitterBinder, m_receiverBinder, m_targetBinder})
        b->setSubject([this] { return m_entity ? m_document->nameOf(*m_entity) : QString(); });

    m_pages = new QStackedWidget;
    m_hint = new QLabel(tr("Nothing selected.\n\nSelect a transmitter, a UAV or a target in the Scenario "
                           "tree or on the map to edit its properties."));
    m_hint->setObjectName(QStringLiteral("propertyHint"));
    m_multi = new QLabel;
    m_multi->setObjectName(QStringLiteral("propertyMulti"));
    for (QLabel *l : {m_hint, m_multi}) {
        l->setWordWrap(true);
        l->setAlignment(Qt::AlignHCenter | Qt::AlignTop);
        l->setMargin(12);
        l->setForegroundRole(QPalette::PlaceholderText);
        m_pages->addWidget(l);
    }
    m_transmitterPage = buildTransmitterPage();
    m_receiverPage = buildReceiverPage();
    m_targetPage = buildTargetPage();
    m_pages->addWidget(m_transmitterPage);
    m_pages->addWidget(m_receiverPage);
    m_pages->addWidget(m_targetPage);
    layout->addWidget(m_pages, 1);
    layout->addWidget(m_message);

    connect(m_document, &ScenarioDocument::scenarioChanged, this, &PropertyEditor::refresh);
    connect(m_document, &ScenarioDocument::selectionChanged, this, &PropertyEditor::refresh);
    refresh();
}

Transmitter *PropertyEditor::transmitter(Scenario &s) const
{
    if (!m_entity || m_entity->kind != EntityKind::Transmitter || m_entity->index >= int(s.transmitters.size()))
        return nullptr;
    return &s.transmitters[m_entity->index];
}

Receiver *PropertyEditor::receiver(Scenario &s) const
{
    if (!m_entity || m_entity->kind != EntityKind::Receiver || m_entity->index >= int(s.receivers.size()))
        return nullptr;
    return &s.receivers[m_entity->index];
}

Target *PropertyEditor::target(Scenario &s) const
{
    if (!m_entity || m_entity->kind != EntityKind::Target || m_entity->index >= int(s.targets.size()))
        return nullptr;
    return &s.targets[m_entity->index];
}

QWidget *PropertyEditor::buildTransmitterPage()
{
    auto *content = new QWidget;
    QVBoxLayout *layout = pageLayout(content);
    QList<QLabel *> labels;
    panels::ScenarioBinder *b = m_transmitterBinder;
    auto tx = [this](Scenario &s) { return transmitter(s); };

    FormSection identity(tr("Name and motion"), &labels);
    auto *name =
        identity.row(QStringLiteral("transmitter.name"), tr("Name"), new QLineEdit, nameTip(tr("transmitter")));
    b->bindText(name, tr("name"), member(tx, &Transmitter::name));
    auto *px = identity.row(QStringLiteral("transmitter.position_m.x"), tr("Position x"),
                            makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
                            positionTip(QStringLiteral("x"), QStringLiteral("position_m[0]"), tr("the transmitter"),
                                        tr("0 km (the origin)")));
    b->bindNumber(px, tr("position x"), component(tx, &Transmitter::positionM, 0), 3);
    auto *py = identity.row(QStringLiteral("transmitter.position_m.y"), tr("Position y"),
                            makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
                            positionTip(QStringLiteral("y"), QStringLiteral("position_m[1]"), tr("the transmitter"),
                                        tr("0 km (the origin)")));
    b->bindNumber(py, tr("position y"), component(tx, &Transmitter::positionM, 1), 3);
    const QString velocityMeaning =
        tr("Constant velocity of the transmitter, %1 component (east x, north y). 0 and 0: ground based.");
    auto *vx = identity.row(
        QStringLiteral("transmitter.velocity_mps.x"), tr("Velocity x"), makeNumber(-1e4, 1e4, 3, tr("m/s")),
        fieldToolTip(tr("Velocity x"), QStringLiteral("velocity_mps[0]"), velocityMeaning.arg(tr("east")),
                     tr("any finite number"), tr("0 (ground based)")));
    b->bindNumber(vx, tr("velocity x"), component(tx, &Transmitter::velocityMps, 0));
    auto *vy = identity.row(
        QStringLiteral("transmitter.velocity_mps.y"), tr("Velocity y"), makeNumber(-1e4, 1e4, 3, tr("m/s")),
        fieldToolTip(tr("Velocity y"), QStringLiteral("velocity_mps[1]"), velocityMeaning.arg(tr("north")),
                     tr("any finite number"), tr("0 (ground based)")));
    b->bindNumber(vy, tr("velocity y"), component(tx, &Transmitter::velocityMps, 1));
    layout->addWidget(identity.group());

    FormSection radar(tr("Radar"), &labels);
    auto *power = radar.row(
        QStringLiteral("transmitter.avg_power_w"), tr("Average power"), makeNumber(0.0, 1e9, 3, tr("W")),
        fieldToolTip(tr("Average power"), QStringLiteral("avg_power_w"),
                     tr("Average transmitted power P_t in the radar equation."), tr("(0, 1e9] W"), tr("15 W")));
    b->bindNumber(power, tr("average power"), member(tx, &Transmitter::avgPowerW));
    auto *carrier =
        radar.row(QStringLiteral("transmitter.carrier_hz"), tr("Carrier"), makeNumber(0.001, 1000.0, 6, tr("GHz"), 0.1),
                  fieldToolTip(tr("Carrier frequency"), QStringLiteral("carrier_hz"),
                               tr("Carrier frequency f_c, shown in GHz (the file stores Hz). Sets the "
                                  "wavelength and so the Doppler accuracy."),
                               tr("1 MHz to 1 THz (0.001 to 1000 GHz)"), tr("10 GHz")));
    b->bindNumber(carrier, tr("carrier"), member(tx, &Transmitter::carrierHz), 9);
    auto *gain =
        radar.row(QStringLiteral("transmitter.gain_db"), tr("Antenna gain"), makeNumber(-50.0, 80.0, 2, tr("dB")),
                  fieldToolTip(tr("Antenna gain"), QStringLiteral("gain_db"), tr("Transmit antenna gain G_t."),
                               tr("[-50, 80] dB"), tr("40 dB")));
    b->bindNumber(gain, tr("gain"), member(tx, &Transmitter::gainDb));
    auto *losses = radar.row(QStringLiteral("transmitter.losses_db"), tr("Losses"), makeNumber(0.0, 100.0, 2, tr("dB")),
                             fieldToolTip(tr("System losses"), QStringLiteral("losses_db"),
                                          tr("Losses L in the radar equation (lower the SNR of every channel of this "
                                             "transmitter)."),
                                          tr("[0, 100] dB"), tr("0 dB")));
    b->bindNumber(losses, tr("losses"), member(tx, &Transmitter::lossesDb));
    layout->addWidget(radar.group());

    FormSection pulses(tr("Pulses"), &labels);
    auto *count = pulses.row(QStringLiteral("transmitter.pulses"), tr("Pulses"), makeInteger(1, 1000000),
                             fieldToolTip(tr("Pulses per measurement"), QStringLiteral("pulses"),
                                          tr("Number of pulses N_p integrated for each measurement."),
                                          tr("an integer in [1, 1 000 000]"), tr("31")));
    b->bindInteger(count, tr("pulses"), member(tx, &Transmitter::pulses));
    auto *ipp =
        pulses.row(QStringLiteral("transmitter.ipp_s"), tr("Pulse interval"), makeNumber(0.0, 1000.0, 4, tr("ms"), 0.1),
                   fieldToolTip(tr("Inter-pulse period"), QStringLiteral("ipp_s"),
                                tr("Time between pulses T_ipp, shown in ms (the file stores seconds)."),
                                tr("(0, 1000] ms, and α × T_ipp ≥ 10"), tr("1 ms")));
    b->bindNumber(ipp, tr("pulse interval"), member(tx, &Transmitter::ippS), -3);
    auto *alpha = pulses.row(QStringLiteral("transmitter.pulse_alpha_per_s"), tr("Pulse α"),
                             makeNumber(0.0, 1e12, 2, tr("1/s"), 1000.0),
                             fieldToolTip(tr("Pulse shape α"), QStringLiteral("pulse_alpha_per_s"),
                                          tr("Gaussian pulse parameter α: larger is a shorter pulse, finer delay "
                                             "accuracy. Scientific input works (1e5)."),
                                          tr("> 0 /s, and α × T_ipp ≥ 10"), tr("1e5 /s")));
    b->bindNumber(alpha, tr("pulse alpha"), member(tx, &Transmitter::pulseAlphaPerS));
    auto *product = pulses.row(QStringLiteral("transmitter.alpha_times_ipp"), tr("α × interval"), new QLabel,
                               fieldToolTip(tr("α × T_ipp"), QStringLiteral("pulse_alpha_per_s * ipp_s"),
                                            tr("The pulse must be short against its interval: the validator requires "
                                               "α × T_ipp ≥ 10."),
                                            tr("≥ 10"), tr("100")));
    b->onRefresh([this, product](Scenario &s) {
        if (const Transmitter *t = transmitter(s)) {
            const double v = t->pulseAlphaPerS * t->ippS;
            product->setText(tr("%1 (needs ≥ 10)").arg(QLocale().toString(v, 'g', 6)));
        }
    });
    layout->addWidget(pulses.group());
    layout->addStretch(1);
    panels::alignLabelColumns(labels);
    auto *page = panels::makeScrollPage(content);
    page->setObjectName(QStringLiteral("transmitterPage"));
    return page;
}

QWidget *PropertyEditor::buildReceiverPage()
{
    auto *content = new QWidget;
    QVBoxLayout *layout = pageLayout(content);
    QList<QLabel *> labels;
    panels::ScenarioBinder *b = m_receiverBinder;
    auto rx = [this](Scenario &s) { return receiver(s); };

    FormSection identity(tr("Name and start"), &labels);
    auto *name = identity.row(QStringLiteral("receiver.name"), tr("Name"), new QLineEdit, nameTip(tr("receiver")));
    b->bindText(name, tr("name"), member(rx, &Receiver::name));
    auto *px = identity.row(QStringLiteral("receiver.position_m.x"), tr("Position x"),
                            makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
                            positionTip(QStringLiteral("x"), QStringLiteral("position_m[0]"),
                                        tr("the receiver's start"), tr("10 km (both UAVs)")));
    b->bindNumber(px, tr("position x"), component(rx, &Receiver::positionM, 0), 3);
    auto *py = identity.row(QStringLiteral("receiver.position_m.y"), tr("Position y"),
                            makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
                            positionTip(QStringLiteral("y"), QStringLiteral("position_m[1]"),
                                        tr("the receiver's start"), tr("20 km (UAV 1) and 10 km (UAV 2)")));
    b->bindNumber(py, tr("position y"), component(rx, &Receiver::positionM, 1), 3);
    layout->addWidget(identity.group());

    FormSection motion(tr("Motion"), &labels);
    auto *mobile =
        motion.row(QStringLiteral("receiver.mobile"), tr("Mobile"), new QCheckBox(tr("Steered by the policy")),
                   fieldToolTip(tr("Mobile"), QStringLiteral("mobile"),
                                tr("Checked: the UAV flies at its speed and the heading policy steers it "
                                   "each step. Unchecked: a static receiver that stays at its position."),
                                tr("true or false"), tr("true")));
    b->bindBool(mobile, tr("mobile"), member(rx, &Receiver::mobile));
    auto *heading =
        motion.row(QStringLiteral("receiver.heading_deg"), tr("Heading"), makeNumber(-360.0, 360.0, 2, tr("°"), 5.0),
                   fieldToolTip(tr("Initial heading"), QStringLiteral("heading_deg"),
                                tr("Heading at the start, in degrees counter-clockwise from east (0 = east, "
                                   "90 = north). The policy changes it from step 1."),
                                tr("any angle"), tr("0°")));
    b->bindNumber(heading, tr("heading"), member(rx, &Receiver::headingDeg));
    auto *speed =
        motion.row(QStringLiteral("receiver.speed_mps"), tr("Speed"), makeNumber(0.0, 1000.0, 3, tr("m/s")),
                   fieldToolTip(tr("Speed"), QStringLiteral("speed_mps"), tr("Constant ground speed V of the UAV."),
                                tr("(0, 1000] m/s when mobile; ≥ 0 when static"), tr("80√2 ≈ 113.137 m/s")));
    b->bindNumber(speed, tr("speed"), member(rx, &Receiver::speedMps));
    auto *turn = motion.row(QStringLiteral("receiver.max_turn_deg_per_step"), tr("Max turn"),
                            makeNumber(0.0, 180.0, 2, tr("°/step")),
                            fieldToolTip(tr("Turn limit"), QStringLiteral("max_turn_deg_per_step"),
                                         tr("Largest heading change C per time step: the policy chooses within ± this "
                                            "of the previous heading."),
                                         tr("(0, 180] ° per step"), tr("20° per step")));
    b->bindNumber(turn, tr("max turn"), member(rx, &Receiver::maxTurnDegPerStep));
    layout->addWidget(motion.group());

    FormSection radio(tr("Radio"), &labels);
    auto *gain = radio.row(QStringLiteral("receiver.gain_db"), tr("Antenna gain"), makeNumber(-50.0, 80.0, 2, tr("dB")),
                           fieldToolTip(tr("Antenna gain"), QStringLiteral("gain_db"), tr("Receive antenna gain G_r."),
                                        tr("[-50, 80] dB"), tr("30 dB")));
    b->bindNumber(gain, tr("gain"), member(rx, &Receiver::gainDb));
    auto *noise = radio.row(
        QStringLiteral("receiver.noise_figure_db"), tr("Noise figure"), makeNumber(0.0, 50.0, 2, tr("dB")),
        fieldToolTip(tr("Noise figure"), QStringLiteral("noise_figure_db"),
                     tr("Receiver noise figure F: the noise power is k T₀ B F."), tr("[0, 50] dB"), tr("5 dB")));
    b->bindNumber(noise, tr("noise figure"), member(rx, &Receiver::noiseFigureDb));
    layout->addWidget(radio.group());
    layout->addStretch(1);
    panels::alignLabelColumns(labels);
    auto *page = panels::makeScrollPage(content);
    page->setObjectName(QStringLiteral("receiverPage"));
    return page;
}

QWidget *PropertyEditor::buildTargetPage()
{
    auto *content = new QWidget;
    QVBoxLayout *layout = pageLayout(content);
    QList<QLabel *> labels;
    panels::ScenarioBinder *b = m_targetBinder;
    auto tg = [this](Scenario &s) { return target(s); };

    FormSection identity(tr("Name and start"), &labels);
    auto *name = identity.row(QStringLiteral("target.name"), tr("Name"), new QLineEdit, nameTip(tr("target")));
    b->bindText(name, tr("name"), member(tg, &Target::name));
    auto *px = identity.row(
        QStringLiteral("target.position_m.x"), tr("Position x"),
        makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
        positionTip(QStringLiteral("x"), QStringLiteral("position_m[0]"), tr("the target's start"), tr("0 km")));
    b->bindNumber(px, tr("position x"), component(tg, &Target::positionM, 0), 3);
    auto *py = identity.row(
        QStringLiteral("target.position_m.y"), tr("Position y"),
        makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, tr("km")),
        positionTip(QStringLiteral("y"), QStringLiteral("position_m[1]"), tr("the target's start"), tr("50 km")));
    b->bindNumber(py, tr("position y"), component(tg, &Target::positionM, 1), 3);
    layout->addWidget(identity.group());

    FormSection motion(tr("Motion and signature"), &labels);
    auto *heading =
        motion.row(QStringLiteral("target.heading_deg"), tr("Heading"), makeNumber(-360.0, 360.0, 2, tr("°"), 5.0),
                   fieldToolTip(tr("Initial heading"), QStringLiteral("heading_deg"),
                                tr("Course at the start, in degrees counter-clockwise from east. The target "
                                   "then moves with near-constant velocity (random accelerations of Q)."),
                                tr("any angle"), tr("85°")));
    b->bindNumber(heading, tr("heading"), member(tg, &Target::headingDeg));
    auto *speed = motion.row(QStringLiteral("target.speed_mps"), tr("Speed"), makeNumber(0.0, 1e4, 3, tr("m/s")),
                             fieldToolTip(tr("Initial speed"), QStringLiteral("speed_mps"), tr("Speed at the start."),
                                          tr("[0, 10 000] m/s"), tr("100 m/s")));
    b->bindNumber(speed, tr("speed"), member(tg, &Target::speedMps));
    auto *rcs = motion.row(QStringLiteral("target.rcs_m2"), tr("RCS"), makeNumber(0.0, 1e6, 3, tr("m²")),
                           fieldToolTip(tr("Radar cross-section"), QStringLiteral("rcs_m2"),
                                        tr("Bistatic radar cross-section σ, taken as constant."), tr("(0, 1e6] m²"),
                                        tr("100 m²")));
    b->bindNumber(rcs, tr("RCS"), member(tg, &Target::rcsM2));
    auto *weight = motion.row(QStringLiteral("target.weight"), tr("Weight"), makeNumber(0.0, 1e6, 3, QString(), 0.1),
                              fieldToolTip(tr("Weight"), QStringLiteral("weight"),
                                           tr("Weight w_t of this target in the policy's cost when several targets are "
                                              "tracked (MODEL.md sec. 8)."),
                                           tr("> 0"), tr("1 (one target)")));
    b->bindNumber(weight, tr("weight"), member(tg, &Target::weight));
    layout->addWidget(motion.group());

    FormSection noise(tr("True process noise Q per step"), &labels);
    const QStringList axes{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("vx"), QStringLiteral("vy")};
    const QStringList varianceUnits{tr("m²"), tr("m²"), tr("m²/s²"), tr("m²/s²")};
    const QStringList paperQ{QStringLiteral("50"), QStringLiteral("50"), QStringLiteral("3"), QStringLiteral("3")};
    for (int i = 0; i < 4; ++i) {
        auto *q =
            noise.row(QStringLiteral("target.process_noise.%1").arg(i), tr("Q %1").arg(axes[i]),
                      makeNumber(0.0, 1e12, 4, varianceUnits[i]),
                      fieldToolTip(tr("Process noise, %1").arg(axes[i]), QStringLiteral("process_noise[%1]").arg(i),
                                   tr("Diagonal entry of the covariance Q of the random accelerations that move "
                                      "the true target each step (state order x, y, vx, vy)."),
                                   tr("≥ 0 %1").arg(varianceUnits[i]),
                                   tr("Q = diag(50, 50, 3, 3): %1 %2").arg(paperQ[i], varianceUnits[i])));
        b->bindNumber(q, tr("process noise %1").arg(axes[i]), component(tg, &Target::processNoise, i));
    }
    layout->addWidget(noise.group());

    FormSection estimate(tr("Initial estimate"), &labels);
    auto *kind = estimate.row(QStringLiteral("target.initial_estimate"), tr("Start from"), new ChoiceBox,
                              fieldToolTip(tr("Initial estimate"), QStringLiteral("initial_estimate"),
                                           tr("Where this target's filter starts: as the filter section says "
                                              "(inherit), at the truth, drawn from N(truth, P₀) (perturbed), or at "
                                              "given values [x, y, vx, vy]."),
                                           tr("absent (inherit), \"truth\", \"perturbed\" or 4 numbers"), tr("truth")));
    kind->addItem(tr("Inherit from filter"), QStringLiteral("inherit"));
    kind->addItem(tr("Truth"), QStringLiteral("truth"));
    kind->addItem(tr("Perturbed: N(truth, P₀)"), QStringLiteral("perturbed"));
    kind->addItem(tr("Explicit values"), QStringLiteral("explicit"));
    b->bindChoice(
        kind, tr("initial estimate"),
        [this](Scenario &s) -> QVariant {
            const Target *t = target(s);
            if (!t || !t->initialEstimate)
                return QStringLiteral("inherit");
            switch (t->initialEstimate->kind) {
            case InitialEstimateKind::Truth:
                return QStringLiteral("truth");
            case InitialEstimateKind::Perturbed:
                return QStringLiteral("perturbed");
            case InitialEstimateKind::Explicit:
                break;
            }
            return QStringLiteral("explicit");
        },
        [this](Scenario &s, const QVariant &value) {
            Target *t = target(s);
            if (!t)
                return;
            const QString v = value.toString();
            if (v == QLatin1String("inherit")) {
                t->initialEstimate.reset();
            } else if (v == QLatin1String("explicit")) {
                // Start from what the filter would have used: editing is then a small change.
                InitialEstimate e{InitialEstimateKind::Explicit, t->initialState()};
                if (!t->initialEstimate && s.filter.initialEstimate.kind == InitialEstimateKind::Explicit)
                    e.value = s.filter.initialEstimate.value;
                t->initialEstimate = e;
            } else {
                t->initialEstimate = InitialEstimate{v == QLatin1String("truth") ? InitialEstimateKind::Truth
                                                                                 : InitialEstimateKind::Perturbed,
                                                     Vec4::Zero()};
            }
        });
    const QStringList estimateUnits{tr("km"), tr("km"), tr("m/s"), tr("m/s")};
    QList<NumberSpinBox *> values;
    for (int i = 0; i < 4; ++i) {
        const bool isPosition = i < 2;
        auto *box = estimate.row(
            QStringLiteral("target.initial_estimate.%1").arg(i), tr("Estimate %1").arg(axes[i]),
            isPosition ? makeNumber(-kPositionLimitKm, kPositionLimitKm, 3, estimateUnits[i])
                       : makeNumber(-1e5, 1e5, 3, estimateUnits[i]),
            fieldToolTip(tr("Initial estimate, %1").arg(axes[i]), QStringLiteral("initial_estimate[%1]").arg(i),
                         tr("The filter's initial state x̂₀ for this target, used with \"Explicit "
                            "values\"; otherwise shows where the filter starts (its mean)."),
                         isPosition ? tr("|%1| ≤ 10 000 km").arg(axes[i]) : tr("any finite number")));
        b->bindNumber(
            box, tr("initial estimate %1").arg(axes[i]),
            [this, i](Scenario &s) -> std::optional<double> {
                const Target *t = target(s);
                if (!t)
                    return std::nullopt;
                const InitialEstimate &e = t->initialEstimate ? *t->initialEstimate : s.filter.initialEstimate;
                return e.kind == InitialEstimateKind::Explicit ? e.value[i] : t->initialState()[i];
            },
            [this, i](Scenario &s, double v) {
                Target *t = target(s);
                if (t && t->initialEstimate && t->initialEstimate->kind == InitialEstimateKind::Explicit)
                    t->initialEstimate->value[i] = v;
            },
            isPosition ? 3 : 0);
        values.push_back(box);
    }
    b->onRefresh([this, kind, values](Scenario &s) {
        const Target *t = target(s);
        const bool explicitHere = t && t->initialEstimate && t->initialEstimate->kind == InitialEstimateKind::Explicit;
        for (NumberSpinBox *box : values)
            box->setEnabled(explicitHere);
        const InitialEstimateKind inherited = s.filter.initialEstimate.kind;
        kind->setItemText(0, inherited == InitialEstimateKind::Truth       ? tr("Inherit from filter (truth)")
                             : inherited == InitialEstimateKind::Perturbed ? tr("Inherit from filter (perturbed)")
                                                                           : tr("Inherit from filter (explicit)"));
    });
    layout->addWidget(estimate.group());
    layout->addStretch(1);
    panels::alignLabelColumns(labels);
    auto *page = panels::makeScrollPage(content);
    page->setObjectName(QStringLiteral("targetPage"));
    return page;
}

void PropertyEditor::refresh()
{
    const QList<EntityRef> &selection = m_document->selection();
    std::optional<EntityRef> shown;
    if (selection.size() == 1 && selection.front().index < m_document->count(selection.front().kind))
        shown = selection.front();
    const bool subjectChanged = shown != m_entity;
    m_entity = shown;

    if (!shown) {
        m_message->dismiss();
        m_title->setVisible(!selection.isEmpty()); // the dock's title says "Properties" already
        if (selection.isEmpty()) {
            m_pages->setCurrentWidget(m_hint);
            return;
        }
        int counts[3] = {0, 0, 0};
        QStringList names;
        for (const EntityRef &e : selection) {
            ++counts[static_cast<int>(e.kind)];
            if (e.index < m_document->count(e.kind))
                names << m_document->nameOf(e);
        }
        auto counted = [](int n, const QString &one, const QString &many) { return n == 1 ? one : many.arg(n); };
        QStringList parts;
        if (const int n = counts[static_cast<int>(EntityKind::Transmitter)])
            parts << counted(n, tr("1 transmitter"), tr("%1 transmitters"));
        if (const int n = counts[static_cast<int>(EntityKind::Receiver)])
            parts << counted(n, tr("1 UAV receiver"), tr("%1 UAV receivers"));
        if (const int n = counts[static_cast<int>(EntityKind::Target)])
            parts << counted(n, tr("1 target"), tr("%1 targets"));
        m_title->setText(tr("<b>%1 items selected</b>").arg(selection.size()));
        m_multi->setText(tr("%1: %2.\n\nSelect a single item to edit its properties. On the map, the "
                            "selected items can be moved together.")
                             .arg(parts.join(tr(", ")), names.join(tr(", "))));
        m_pages->setCurrentWidget(m_multi);
        return;
    }

    m_title->show();
    m_title->setText(tr("<b>%1</b> &nbsp;<span style=\"color:#6b7280\">%2</span>")
                         .arg(m_document->nameOf(*shown).toHtmlEscaped(), kindName(shown->kind)));
    switch (shown->kind) {
    case EntityKind::Transmitter:
        m_pages->setCurrentWidget(m_transmitterPage);
        m_transmitterBinder->refresh(subjectChanged);
        break;
    case EntityKind::Receiver:
        m_pages->setCurrentWidget(m_receiverPage);
        m_receiverBinder->refresh(subjectChanged);
        break;
    case EntityKind::Target:
        m_pages->setCurrentWidget(m_targetPage);
        m_targetBinder->refresh(subjectChanged);
        break;
    }
}

} // namespace msts::ui
