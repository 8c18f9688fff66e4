#include "FieldUndo.h"

#include "ScenarioDocument.h"

#include <QAbstractSpinBox>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>

namespace msts::ui::window {

FieldUndo::FieldUndo(QWidget *window, ScenarioDocument *document)
    : QObject(window), m_window(window), m_document(document)
{
    qApp->installEventFilter(this);
}

bool FieldUndo::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() != QEvent::ShortcutOverride)
        return QObject::eventFilter(watched, event);
    const auto *key = static_cast<QKeyEvent *>(event);
    if (!key->matches(QKeySequence::Undo) && !key->matches(QKeySequence::Redo))
        return false;
    QWidget *focus = QApplication::focusWidget();
    if (!focus || watched != focus || focus->window() != m_window)
        return false;
    const bool field = qobject_cast<QLineEdit *>(focus) || qobject_cast<QAbstractSpinBox *>(focus) ||
                       qobject_cast<QAbstractSpinBox *>(focus->parentWidget());
    if (!field)
        return false;
    focus->clearFocus();           // editingFinished: the field's text becomes an edit of the document
    m_document->finishEditBurst(); // so that Undo takes back exactly that edit
    event->ignore();               // not the field's: the shortcut (the window's Undo or Redo) runs
    return true;
}

} // namespace msts::ui::window
