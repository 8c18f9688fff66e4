#include "FormLayout.h"

#include <QFormLayout>
#include <QGroupBox>
#include <QScrollArea>

namespace msts::ui::panels {

QFormLayout *makeForm(QWidget *parent)
{
    auto *form = new QFormLayout(parent);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::DontWrapRows);
    form->setLabelAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    form->setFormAlignment(Qt::AlignLeft | Qt::AlignTop);
    return form;
}

QLabel *addRow(QFormLayout *form, const QString &label, QWidget *field, const QString &toolTip)
{
    auto *l = new QLabel(label);
    l->setBuddy(field);
    l->setToolTip(toolTip);
    field->setToolTip(toolTip);
    form->addRow(l, field);
    return l;
}

void alignLabelColumns(const QList<QLabel *> &labels)
{
    int width = 0;
    for (const QLabel *l : labels)
        width = std::max(width, l->sizeHint().width());
    for (QLabel *l : labels)
        l->setMinimumWidth(width);
}

FormSection::FormSection(const QString &title, QList<QLabel *> *labels)
    : m_group(new QGroupBox(title))
    , m_form(makeForm(m_group))
    , m_labels(labels)
{
}

QScrollArea *makeScrollPage(QWidget *content)
{
    auto *scroll = new QScrollArea;
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    return scroll;
}

QString fieldToolTip(const QString &title, const QString &key, const QString &meaning, const QString &range,
                     const QString &paper)
{
    QString tip = QStringLiteral("<p><b>%1</b> &nbsp;<code>%2</code></p><p>%3</p>").arg(title, key, meaning);
    if (!range.isEmpty())
        tip += QObject::tr("<p>Valid: %1</p>").arg(range);
    if (!paper.isEmpty())
        tip += QObject::tr("<p>Paper: %1</p>").arg(paper);
    return tip;
}

} // namespace msts::ui::panels
