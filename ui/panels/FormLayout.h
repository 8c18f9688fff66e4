#pragma once
// How the side panels lay out their forms: titled sections of labelled rows whose labels line up
// across sections, in a scrolling page, each field with a tooltip that explains it.
#include <QLabel>
#include <QList>
#include <QString>

class QFormLayout;
class QGroupBox;
class QScrollArea;

namespace msts::ui::panels {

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
