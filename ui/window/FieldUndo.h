#pragma once
// Ctrl+Z and Ctrl+Shift+Z in a text or number field of the window undo and redo the document, as
// everywhere else (README): the field's own text undo would otherwise take the key and the
// document's history would not move. The field's edit is committed first (it loses the focus),
// then the key goes to the window's Undo or Redo.
#include <QObject>

class QWidget;

namespace msts::ui {
class ScenarioDocument;
}

namespace msts::ui::window {

class FieldUndo : public QObject {
    Q_OBJECT

public:
    // Watches the application's key events for `window`'s fields.
    FieldUndo(QWidget *window, ScenarioDocument *document);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    QWidget *m_window;
    ScenarioDocument *m_document;
};

} // namespace msts::ui::window
