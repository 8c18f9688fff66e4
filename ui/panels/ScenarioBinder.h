#pragma once
// Keeps form widgets and the document's scenario in step: loads the widgets without emitting
// edits, and turns a user's change into an edited copy of the scenario that is validated before
// it becomes an undo step.
#include "ScenarioDocument.h"

#include <QObject>
#include <QString>
#include <QVariant>

#include <functional>
#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QLineEdit;

namespace msts::ui::panels {

class IntegerSpinBox;
class NumberSpinBox;
class ValidationMessage;

// Connects form widgets to fields of the document's scenario. Getters read the scenario given to
// them (a copy of the document's, to read only); setters change an edited copy, which is
// validated and pushed with document->edit(..., "Set <label> of <subject>", PropertyMerge).
// A getter that returns nothing (no such field for the current subject) leaves its widget alone.
class ScenarioBinder : public QObject {
    Q_OBJECT

public:
    ScenarioBinder(ScenarioDocument *document, ValidationMessage *message, QObject *parent);

    // The name after "Set <label> of" in undo texts (the entity's name); none: "Set <label>".
    void setSubject(std::function<QString()> subject) { m_subject = std::move(subject); }

    // unitPower: the widget shows value / 10^unitPower (3: metres shown in km; 9: Hz in GHz;
    // -3: seconds in ms). Values written back are rounded to the shown decimals in that unit.
    void bindNumber(NumberSpinBox *box, const QString &label, std::function<std::optional<double>(Scenario &)> get,
                    std::function<void(Scenario &, double)> set, int unitPower = 0);
    void bindNumber(NumberSpinBox *box, const QString &label, std::function<double *(Scenario &)> field,
                    int unitPower = 0);
    void bindInteger(IntegerSpinBox *box, const QString &label, std::function<int *(Scenario &)> field);
    void bindBool(QCheckBox *box, const QString &label, std::function<std::optional<bool>(Scenario &)> get,
                  std::function<void(Scenario &, bool)> set);
    void bindBool(QCheckBox *box, const QString &label, std::function<bool *(Scenario &)> field);
    // Committed when editing finishes (Return or focus out), not per keystroke: a half-typed
    // name is often a duplicate or empty.
    void bindText(QLineEdit *edit, const QString &label, std::function<std::string *(Scenario &)> field);
    // A choice by item data (findData).
    void bindChoice(QComboBox *box, const QString &label, std::function<QVariant(Scenario &)> get,
                    std::function<void(Scenario &, const QVariant &)> set);
    // Runs at the end of every refresh (enabled states, derived labels, fields with custom logic).
    void onRefresh(std::function<void(Scenario &)> hook) { m_hooks.push_back(std::move(hook)); }

    // Loads every bound widget from the document without emitting edits; dismisses a refusal.
    // subjectChanged (another entity is shown): overwrite even a text field being typed in.
    void refresh(bool subjectChanged = false);
    bool isRefreshing() const { return m_refreshing; }

    // Validates `edited` and, when it adds no error, pushes it as one mergeable undo step;
    // otherwise shows the reasons, highlights `field` and leaves the document unchanged.
    // `discrete` (a check box, a choice): the step never merges with the next edit.
    bool commit(const Scenario &edited, const QString &label, QWidget *field, bool discrete = false);

    // A copy of the document's scenario to edit.
    Scenario scenarioCopy() const { return m_document->scenario(); }

private:
    ScenarioDocument *m_document;
    ValidationMessage *m_message;
    std::function<QString()> m_subject;
    std::vector<std::function<void(Scenario &, bool)>> m_loaders;
    std::vector<std::function<void(Scenario &)>> m_hooks;
    bool m_refreshing = false;
};

} // namespace msts::ui::panels
