#pragma once
// Why an edit was refused: the message under a form, the highlight on the refused field, and
// the validation errors an edit would add.
#include "model/Scenario.h"

#include <QLabel>
#include <QPalette>
#include <QPointer>
#include <QStringList>

namespace msts::ui::panels {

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

} // namespace msts::ui::panels
