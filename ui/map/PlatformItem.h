#pragma once
// The map's symbols for transmitters, UAV receivers and targets. Each item sits at its scene
// position (metres, MapCoordinates.h) and draws itself in pixels (ItemIgnoresTransformations), so
// it keeps its on-screen size at any zoom. Items never change the scenario themselves: a drag
// asks the item's PlatformEditor (the MapScene), which edits the ScenarioDocument, whose
// scenarioChanged moves the item.
#include "MapStyle.h"
#include "ScenarioDocument.h"

#include <QGraphicsItem>
#include <QPainterPath>
#include <QString>

namespace msts::ui::map {

class HeadingHandle;
class PlatformEditor;

// What an item shows: the scenario while editing, the latest step while a run is shown.
struct PlatformDisplay {
    QString name;
    Vec2 positionM = Vec2::Zero();
    double headingDeg = 0.0;
    double speedMps = 0.0;
    bool mobile = true;
    QColor color;
    // A target whose track is in trouble ("diverged", "filter overconfident"): shown in its label,
    // which takes statusColor, and as a ring around the symbol. Empty: all is well.
    QString status;
    QColor statusColor;
};

class PlatformItem : public QGraphicsItem {
public:
    EntityRef entity() const { return m_entity; }
    void setEntityIndex(int index) { m_entity.index = index; }

    const PlatformDisplay &display() const { return m_display; }
    void setDisplay(const PlatformDisplay &display);
    // Editable: dragging moves the entity and the heading handle turns it; otherwise (a run is
    // shown) the item can only be selected.
    void setEditable(bool editable);
    bool isEditable() const { return m_editable; }

    HeadingHandle *headingHandle() const { return m_handle; } // nullptr for a transmitter

    // Where drags, double-clicks and context menus go (the MapScene); nullptr: nowhere.
    void setEditor(PlatformEditor *editor) { m_editor = editor; }
    PlatformEditor *editor() const { return m_editor; }

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter *painter, const QStyleOptionGraphicsItem *option, QWidget *widget) override;

protected:
    PlatformItem(EntityKind kind, int index, bool hasHeading);

    // The symbol, centred on (0, 0), in pixels, y down.
    virtual void paintSymbol(QPainter *painter) const = 0;
    virtual double symbolRadius() const { return 11.0; }

    QVariant itemChange(GraphicsItemChange change, const QVariant &value) override;
    void mousePressEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent *event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent *event) override;
    void contextMenuEvent(QGraphicsSceneContextMenuEvent *event) override;
    void hoverEnterEvent(QGraphicsSceneHoverEvent *event) override;
    void hoverLeaveEvent(QGraphicsSceneHoverEvent *event) override;

private:
    static double symbolRadiusForHandle(EntityKind kind);
    void updateGeometry();
    void updateToolTip();
    QString labelText() const; // the name, and the status when there is one

    EntityRef m_entity;
    PlatformDisplay m_display;
    HeadingHandle *m_handle = nullptr;
    PlatformEditor *m_editor = nullptr;
    QRectF m_labelRect;
    QRectF m_bounds;
    QPainterPath m_shape;
    bool m_editable = true;
    bool m_hovered = false;
    bool m_dragging = false;
    bool m_dragRefused = false;
    QPointF m_appliedDragM; // scene metres already sent to the document during this drag
};

// A ground (or moving) radar transmitter: a lattice tower with radiating arcs.
class TransmitterItem final : public PlatformItem {
public:
    enum { Type = itemtype::Transmitter };
    explicit TransmitterItem(int index)
        : PlatformItem(EntityKind::Transmitter, index, false)
    {
    }
    int type() const override { return Type; }

protected:
    void paintSymbol(QPainter *painter) const override;
    double symbolRadius() const override { return 12.0; }
};

// A UAV receiver: an aircraft pointing along its heading (a fixed receiver: a disc with a dish).
class ReceiverItem final : public PlatformItem {
public:
    enum { Type = itemtype::Receiver };
    explicit ReceiverItem(int index)
        : PlatformItem(EntityKind::Receiver, index, true)
    {
    }
    int type() const override { return Type; }

protected:
    void paintSymbol(QPainter *painter) const override;
    double symbolRadius() const override { return display().mobile ? 13.0 : 9.0; }
};

// A target: a diamond.
class TargetItem final : public PlatformItem {
public:
    enum { Type = itemtype::Target };
    explicit TargetItem(int index)
        : PlatformItem(EntityKind::Target, index, true)
    {
    }
    int type() const override { return Type; }

protected:
    void paintSymbol(QPainter *painter) const override;
    double symbolRadius() const override { return 10.0; }
};

} // namespace msts::ui::map
