#pragma once
// Help > Keyboard Shortcuts: every action of the window that has a shortcut, by menu, made from
// the actions themselves (so the sheet is never out of date), plus the map's mouse and keys.
#include <QString>

class QMainWindow;
class QWidget;

namespace msts::ui::window {

// The sheet as HTML: one table row per shortcut.
QString shortcutSheetHtml(const QMainWindow *window);

void showShortcutSheet(QMainWindow *window);

} // namespace msts::ui::window
