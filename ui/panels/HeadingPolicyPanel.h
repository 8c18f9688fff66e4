#pragma once
// The heading policy and its parameters: the policy, its solver and grid, MIA's samples, the
// standoff, the horizon and ECM's weights. Only the settings that apply to the chosen policy are
// enabled (MODEL.md sec. 7).
#include "model/Scenario.h"

#include <QList>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QGroupBox;
class QLabel;

namespace msts::ui::panels {

class FormSection;
class IntegerSpinBox;
class NumberSpinBox;
class ScenarioBinder;

class HeadingPolicyPanel : public QWidget {
    Q_OBJECT

public:
    // Binds its fields through `binder`; their labels are appended to `alignedLabels`, for the
    // page to give every section one label width.
    HeadingPolicyPanel(ScenarioBinder *binder, QList<QLabel *> *alignedLabels, QWidget *parent = nullptr);

private:
    void addPolicyChoice(FormSection &policy, ScenarioBinder *b);
    void addSearchSettings(FormSection &policy, ScenarioBinder *b); // ECM's and MII's solver and grid
    void addMiaSamples(FormSection &policy, ScenarioBinder *b, QList<QLabel *> *alignedLabels);
    void addStandoffAndHorizon(FormSection &policy, ScenarioBinder *b);
    QGroupBox *addEcmWeights(ScenarioBinder *b, QList<QLabel *> *alignedLabels);
    void showWhatApplies(const Scenario &s); // enables the settings of the chosen policy

    QLabel *m_description = nullptr;
    QComboBox *m_solver = nullptr;
    IntegerSpinBox *m_grid = nullptr;
    QCheckBox *m_samplesAuto = nullptr;
    IntegerSpinBox *m_samples = nullptr;
    NumberSpinBox *m_standoff = nullptr;
    IntegerSpinBox *m_horizon = nullptr; // policy.horizon_steps
    QGroupBox *m_weights = nullptr;
};

} // namespace msts::ui::panels
