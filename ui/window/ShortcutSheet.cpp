#include "ShortcutSheet.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace msts::ui::window {
namespace {

QString tr(const char *text)
{
    return QCoreApplication::translate("msts::ui::window::ShortcutSheet", text);
}

QString row(const QString &keys, const QString &what)
{
    return QStringLiteral("<tr><td style='padding-right:18px'><b>%1</b></td><td>%2</td></tr>")
        .arg(keys.toHtmlEscaped(), what.toHtmlEscaped());
}

QString actionText(const QAction *action)
{
    QString text = action->text();
    text.remove(QLatin1Char('&'));
    if (text.endsWith(QStringLiteral("...")))
        text.chop(3);
    return text;
}

} // namespace

QString shortcutSheetHtml(const QMainWindow *window)
{
    QString html = QStringLiteral("<table>");
    for (const QAction *menuAction : window->menuBar()->actions()) {
        const QMenu *menu = menuAction->menu();
        if (!menu)
            continue;
        QString rows;
        for (const QAction *action : menu->actions()) {
            QStringList keys;
            for (const QKeySequence &k : action->shortcuts())
                keys << k.toString(QKeySequence::NativeText);
            if (!keys.isEmpty())
                rows += row(keys.join(QStringLiteral(", ")), actionText(action));
        }
        if (!rows.isEmpty())
            html += QStringLiteral("<tr><td colspan=2><h4>%1</h4></td></tr>").arg(actionText(menuAction)) + rows;
    }
    html += QStringLiteral("<tr><td colspan=2><h4>%1</h4></td></tr>").arg(tr("Map"));
    html += row(tr("Wheel"), tr("Zoom around the cursor"));
    html += row(tr("Middle-drag, arrow keys"), tr("Pan"));
    html += row(tr("Drag an item"), tr("Move it (one undo step)"));
    html += row(tr("Drag the heading arrow"), tr("Set the heading; with Shift, the speed too"));
    html += row(tr("Shift-drag on the empty map"), tr("Select several"));
    html += row(tr("Delete"), tr("Delete the selection"));
    html += row(tr("Drawing a polygon: double-click, Enter"), tr("Close it"));
    html += row(tr("Drawing a polygon: Backspace"), tr("Forget the last vertex"));
    html += row(tr("Esc"), tr("Cancel the zone being drawn; back to Select"));
    html += row(tr("Ctrl+Z in a field"), tr("Commit the field, then undo"));
    return html + QStringLiteral("</table>");
}

void showShortcutSheet(QMainWindow *window)
{
    QDialog dialog(window);
    dialog.setWindowTitle(tr("Keyboard Shortcuts"));
    auto *layout = new QVBoxLayout(&dialog);
    auto *text = new QTextBrowser;
    text->setHtml(shortcutSheetHtml(window));
    text->setMinimumSize(460, 520);
    layout->addWidget(text);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(buttons);
    dialog.exec();
}

} // namespace msts::ui::window
