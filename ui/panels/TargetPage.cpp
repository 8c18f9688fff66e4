#include "EntityPages.h"

#include "EntityFields.h"
#include "ManoeuvreSection.h"
#include "PanelSupport.h"
#include "PropertyEditor.h"
#include "SchemaFields.h"
#include "StateAxes.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QScrollArea>
#include <QVBoxLayout>

namespace msts::ui::panels {
namespace {

// The page's texts are the property editor's.
QString tr(const char *text) { return PropertyEditor::tr(text); }

// The name and the start position.
QGroupBox *identitySection(ScenarioBinder *b, const std::function<Target *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection identity(tr("Name and start"), labels);
    auto *name = identity.row(QStringLiteral("target.name"), tr("Name"), new QLineEdit, nameTip(tr("target")));
    b->bindText(name, tr("name"), member(lookup, &Target::name));
    auto *px = identity.row(
        QStringLiteral("target.position_m.x"), tr("Position x"),
        makeNumber(field(SchemaObject::Target, "position_m"), 3, Shown{tr("km"), 3, 1e4}),
        positionTip(QStringLiteral("x"), QStringLiteral("position_m[0]"), tr("the target's start"), tr("0 km")));
    b->bindNumber(px, tr("position x"), component(lookup, &Target::positionM, 0), 3);
    auto *py = identity.row(
        QStringLiteral("target.position_m.y"), tr("Position y"),
        makeNumber(field(SchemaObject::Target, "position_m"), 3, Shown{tr("km"), 3, 1e4}),
        positionTip(QStringLiteral("y"), QStringLiteral("position_m[1]"), tr("the target's start"), tr("50 km")));
    b->bindNumber(py, tr("position y"), component(lookup, &Target::positionM, 1), 3);
    return identity.group();
}

// The course, speed, radar cross-section and weight.
QGroupBox *motionSection(ScenarioBinder *b, const std::function<Target *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection motion(tr("Motion and signature"), labels);
    auto *heading =
        motion.row(QStringLiteral("target.heading_deg"), tr("Heading"),
                   makeNumber(field(SchemaObject::Target, "heading_deg"), 2, Shown{tr("°"), 0, 360.0}, 5.0),
                   fieldToolTip(tr("Initial heading"), QStringLiteral("heading_deg"),
                                tr("Course at the start, in degrees counter-clockwise from east. The target "
                                   "then moves with near-constant velocity (random accelerations of Q)."),
                                validText(field(SchemaObject::Target, "heading_deg"), Shown{tr("°"), 0, 360.0}),
                                paperText(field(SchemaObject::Target, "heading_deg"))));
    b->bindNumber(heading, tr("heading"), member(lookup, &Target::headingDeg));
    auto *speed = motion.row(QStringLiteral("target.speed_mps"), tr("Speed"),
                             makeNumber(field(SchemaObject::Target, "speed_mps"), 3, Shown{tr("m/s"), 0, 1e4}),
                             fieldToolTip(tr("Initial speed"), QStringLiteral("speed_mps"), tr("Speed at the start."),
                                          validText(field(SchemaObject::Target, "speed_mps"), Shown{tr("m/s"), 0, 1e4}),
                                          paperText(field(SchemaObject::Target, "speed_mps"))));
    b->bindNumber(speed, tr("speed"), member(lookup, &Target::speedMps));
    auto *rcs = motion.row(QStringLiteral("target.rcs_m2"), tr("RCS"),
                           makeNumber(field(SchemaObject::Target, "rcs_m2"), 3, Shown{tr("m²"), 0, 1e6}),
                           fieldToolTip(tr("Radar cross-section"), QStringLiteral("rcs_m2"),
                                        tr("Bistatic radar cross-section σ, taken as constant."),
                                        validText(field(SchemaObject::Target, "rcs_m2"), Shown{tr("m²"), 0, 1e6}),
                                        paperText(field(SchemaObject::Target, "rcs_m2"))));
    b->bindNumber(rcs, tr("RCS"), member(lookup, &Target::rcsM2));
    auto *weight = motion.row(QStringLiteral("target.weight"), tr("Weight"),
                              makeNumber(field(SchemaObject::Target, "weight"), 3, Shown{QString(), 0, 1e6}, 0.1),
                              fieldToolTip(tr("Weight"), QStringLiteral("weight"),
                                           tr("Weight w_t of this target in the policy's cost when several targets are "
                                              "tracked (MODEL.md sec. 8)."),
                                           validText(field(SchemaObject::Target, "weight"), Shown{QString(), 0, 1e6}),
                                           paperText(field(SchemaObject::Target, "weight"))));
    b->bindNumber(weight, tr("weight"), member(lookup, &Target::weight));
    return motion.group();
}

// The true process noise Q.
QGroupBox *processNoiseSection(ScenarioBinder *b, const std::function<Target *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection noise(tr("True process noise Q per step"), labels);
    const QStringList paperQ{QStringLiteral("50"), QStringLiteral("50"), QStringLiteral("3"), QStringLiteral("3")};
    for (int i = 0; i < 4; ++i) {
        auto *q = noise.row(
            QStringLiteral("target.process_noise.%1").arg(i), tr("Q %1").arg(axes()[i]),
            makeNumber(field(SchemaObject::Target, "process_noise"), 4, Shown{varianceUnits()[i], 0, 1e12}),
            fieldToolTip(tr("Process noise, %1").arg(axes()[i]), QStringLiteral("process_noise[%1]").arg(i),
                         tr("Diagonal entry of the covariance Q of the random accelerations that move "
                            "the true target each step (state order x, y, vx, vy)."),
                         validText(field(SchemaObject::Target, "process_noise"), Shown{varianceUnits()[i], 0, 1e12}),
                         paperText(field(SchemaObject::Target, "process_noise"))));
        b->bindNumber(q, tr("process noise %1").arg(axes()[i]), component(lookup, &Target::processNoise, i));
    }
    return noise.group();
}

// The item of the "Start from" choice that `target`'s initial estimate is ("inherit" if none).
QString estimateChoiceOf(const Target *target)
{
    if (!target || !target->initialEstimate)
        return QStringLiteral("inherit");
    return estimateChoiceKey(target->initialEstimate->kind);
}

// Gives `target` of `s` the initial estimate of the "Start from" item `choice`.
void chooseEstimate(const Scenario &s, Target &target, const QString &choice)
{
    if (choice == QLatin1String("inherit")) {
        target.initialEstimate.reset();
    } else if (estimateKindOfChoice(choice) == InitialEstimateKind::Explicit) {
        // Start from what the filter would have used: editing is then a small change.
        InitialEstimate e{InitialEstimateKind::Explicit, target.initialState()};
        if (!target.initialEstimate && s.filter.initialEstimate.kind == InitialEstimateKind::Explicit)
            e.value = s.filter.initialEstimate.value;
        target.initialEstimate = e;
    } else {
        target.initialEstimate = InitialEstimate{estimateKindOfChoice(choice), Vec4::Zero()};
    }
}

// Where the target's filter starts.
QGroupBox *initialEstimateSection(ScenarioBinder *b, const std::function<Target *(Scenario &)> &lookup, QList<QLabel *> *labels)
{
    FormSection estimate(tr("Initial estimate"), labels);
    auto *kind = estimate.row(QStringLiteral("target.initial_estimate"), tr("Start from"), new ChoiceBox,
                              fieldToolTip(tr("Initial estimate"), QStringLiteral("initial_estimate"),
                                           tr("Where this target's filter starts: as the filter section says "
                                              "(inherit), at the truth, drawn from N(truth, P₀) (perturbed), or at "
                                              "given values [x, y, vx, vy]."),
                                           tr("absent (inherit), \"truth\", \"perturbed\" or 4 numbers"), tr("truth")));
    kind->addItem(tr("Inherit from filter"), QStringLiteral("inherit"));
    kind->addItem(tr("Truth"), estimateChoiceKey(InitialEstimateKind::Truth));
    kind->addItem(tr("Perturbed: N(truth, P₀)"), estimateChoiceKey(InitialEstimateKind::Perturbed));
    kind->addItem(tr("Explicit values"), estimateChoiceKey(InitialEstimateKind::Explicit));
    b->bindChoice(
        kind, tr("initial estimate"),
        [lookup](Scenario &s) -> QVariant { return estimateChoiceOf(lookup(s)); },
        [lookup](Scenario &s, const QVariant &value) {
            if (Target *t = lookup(s))
                chooseEstimate(s, *t, value.toString());
        });
    const QStringList estimateUnits{tr("km"), tr("km"), tr("m/s"), tr("m/s")};
    QList<NumberSpinBox *> values;
    for (int i = 0; i < 4; ++i) {
        const bool isPosition = i < 2;
        auto *box = estimate.row(
            QStringLiteral("target.initial_estimate.%1").arg(i), tr("Estimate %1").arg(axes()[i]),
            isPosition ? makeNumber(field(SchemaObject::Target, "initial_estimate"), 3, kShownKm)
                       : makeNumber(-1e5, 1e5, 3, estimateUnits[i]),
            fieldToolTip(tr("Initial estimate, %1").arg(axes()[i]), QStringLiteral("initial_estimate[%1]").arg(i),
                         tr("The filter's initial state x̂₀ for this target, used with \"Explicit "
                            "values\"; otherwise shows where the filter starts (its mean)."),
                         isPosition ? validText(field(SchemaObject::Target, "initial_estimate"), kShownKm)
                                    : tr("any finite number"),
                         paperText(field(SchemaObject::Target, "initial_estimate"))));
        b->bindNumber(
            box, tr("initial estimate %1").arg(axes()[i]),
            [lookup, i](Scenario &s) -> std::optional<double> {
                const Target *t = lookup(s);
                if (!t)
                    return std::nullopt;
                const InitialEstimate &e = t->initialEstimate ? *t->initialEstimate : s.filter.initialEstimate;
                return e.kind == InitialEstimateKind::Explicit ? e.value[i] : t->initialState()[i];
            },
            [lookup, i](Scenario &s, double v) {
                Target *t = lookup(s);
                if (t && t->initialEstimate && t->initialEstimate->kind == InitialEstimateKind::Explicit)
                    t->initialEstimate->value[i] = v;
            },
            isPosition ? 3 : 0);
        values.push_back(box);
    }
    b->onRefresh([lookup, kind, values](Scenario &s) {
        const Target *t = lookup(s);
        const bool explicitHere = t && t->initialEstimate && t->initialEstimate->kind == InitialEstimateKind::Explicit;
        for (NumberSpinBox *box : values)
            box->setEnabled(explicitHere);
        const InitialEstimateKind inherited = s.filter.initialEstimate.kind;
        kind->setItemText(0, inherited == InitialEstimateKind::Truth       ? tr("Inherit from filter (truth)")
                             : inherited == InitialEstimateKind::Perturbed ? tr("Inherit from filter (perturbed)")
                                                                           : tr("Inherit from filter (explicit)"));
    });
    return estimate.group();
}

} // namespace

QWidget *buildTargetPage(ScenarioBinder *b, std::function<Target *(Scenario &)> lookup)
{
    auto *content = new QWidget;
    QVBoxLayout *layout = pageLayout(content);
    QList<QLabel *> labels;
    layout->addWidget(identitySection(b, lookup, &labels));
    layout->addWidget(motionSection(b, lookup, &labels));
    layout->addWidget(processNoiseSection(b, lookup, &labels));
    layout->addWidget(initialEstimateSection(b, lookup, &labels));
    layout->addWidget(manoeuvreSection(b, lookup));
    layout->addStretch(1);
    alignLabelColumns(labels);
    auto *page = makeScrollPage(content);
    page->setObjectName(QStringLiteral("targetPage"));
    return page;
}

} // namespace msts::ui::panels
