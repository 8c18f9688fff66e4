#pragma once
// What the side panels share: number fields that show their unit and accept scientific input,
// the message that says why an edit was refused, and the binder that keeps form widgets and the
// document's scenario in step: it loads the widgets without emitting edits, and turns a user's
// change into an edited copy of the scenario that is validated before it becomes an undo step.
#include "ScenarioDocument.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPalette>
#include <QPointer>
#include <QSpinBox>
#include <QStringList>
#include <QVariant>

#include <functional>
#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QGroupBox;
class QScrollArea;
class QFormLayout;
class QLineEdit;
class QWheelEvent;

namespace msts::ui::panels {

// A QDoubleSpinBox that shows no trailing zeros ("10 GHz", not "10.000000 GHz"), accepts
// scientific input ("1e5"), and ignores the mouse wheel unless it has focus (so scrolling a panel
// never edits a value by accident).
class NumberSpinBox : public QDoubleSpinBox {
    Q_OBJECT

public:
    explicit NumberSpinBox(QWidget *parent = nullptr);

    QString textFromValue(double value) const override;
    double valueFromText(const QString &text) const override;
    QValidator::State validate(QString &text, int &pos) const override;
    // Not as wide as the range's extreme ("1000000000000 m²/s²"): the docks are narrow and the
    // usual values are short. The layout still gives the field all the width there is.
    QSize minimumSizeHint() const override;

protected:
    void wheelEvent(QWheelEvent *event) override;

private:
    QString stripped(const QString &text) const;
};

class IntegerSpinBox : public QSpinBox {
    Q_OBJECT

public:
    explicit IntegerSpinBox(QWidget *parent = nullptr);

protected:
    void wheelEvent(QWheelEvent *event) override;
};

// A QComboBox that may shrink below its longest item (the panels are narrow docks) and ignores
// the mouse wheel unless it has focus.
class ChoiceBox : public QComboBox {
    Q_OBJECT

public:
    explicit ChoiceBox(QWidget *parent = nullptr);

protected:
    void wheelEvent(QWheelEvent *event) override;
};

// A number field with its range, shown decimals and unit suffix ("" for none).
NumberSpinBox *makeNumber(double minimum, double maximum, int decimals, const QString &suffix, double step = 1.0);
IntegerSpinBox *makeInteger(int minimum, int maximum, const QString &suffix = {});

// The red message under a form: which field's edit was refused and the validator's reasons. The
// refused field is highlighted until the message is dismissed.
class ValidationMessage : public QLabel {
    Q_OBJECT

public:
    explicit ValidationMessage(QWidget *parent = nullptr);

    void refuse(const QString &fieldLabel, const QStringList &reasons, QWidget *field);
    void dismiss();
    bool isShowingRefusal() const { return !m_reasons.isEmpty(); }
    QWidget *refusedField() const { return m_field; }

private:
    void unhighlight();

    QStringList m_reasons;
    QPointer<QWidget> m_field;
    QPalette m_fieldPalette;
    bool m_fieldHadOwnPalette = false;
};

// True while a widget shows a refused value (for tests and styling).
bool isMarkedRefused(const QWidget *field);

// Validation errors of `edited` that `current` does not already have, ready to show (without the
// "scenario: " prefix). Empty when the edit may be applied.
QStringList newValidationErrors(const Scenario &current, const Scenario &edited);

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
    void bindInteger(QSpinBox *box, const QString &label, std::function<int *(Scenario &)> field);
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

// Form building: a label with the field's tooltip (so hovering either explains it), and all
// labels of a page given one width so that columns line up across group boxes.
QFormLayout *makeForm(QWidget *parent);
QLabel *addRow(QFormLayout *form, const QString &label, QWidget *field, const QString &toolTip);
void alignLabelColumns(const QList<QLabel *> &labels);

// One titled group box with a form; rows record their labels for alignLabelColumns.
class FormSection {
public:
    FormSection(const QString &title, QList<QLabel *> *labels);

    QGroupBox *group() const { return m_group; }
    QFormLayout *form() const { return m_form; }

    // Adds a labelled row; the field's objectName becomes `key` (its FORMATS.md key path, e.g.
    // "receiver.speed_mps"), which is also shown in its tooltip.
    template <typename Field>
    Field *row(const QString &key, const QString &label, Field *field, const QString &toolTip)
    {
        field->setObjectName(key);
        m_labels->push_back(addRow(m_form, label, field, toolTip));
        return field;
    }

private:
    QGroupBox *m_group;
    QFormLayout *m_form;
    QList<QLabel *> *m_labels;
};

// A page of sections in a vertical scroll area (the docks are narrow and may be short).
QScrollArea *makeScrollPage(QWidget *content);

// A tooltip: what the field means, its JSON key, its valid range and the paper's value.
QString fieldToolTip(const QString &title, const QString &key, const QString &meaning, const QString &range,
                     const QString &paper = {});

} // namespace msts::ui::panels
