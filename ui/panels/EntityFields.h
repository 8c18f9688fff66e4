#pragma once
// What the property editor's pages share: the position limit, lookups of a field of the entity a
// page shows, the position and name tooltips, and the page's layout.
#include "FormLayout.h"
#include "SchemaFields.h"

#include "model/Scenario.h"

#include <QObject>
#include <QString>
#include <QVBoxLayout>

namespace msts::ui::panels {


// A field of the shown entity, or nullptr when another kind is shown.
template <typename Entity, typename Lookup, typename T>
auto member(Lookup lookup, T Entity::*field)
{
    return [lookup, field](Scenario &s) -> T * {
        Entity *e = lookup(s);
        return e ? &(e->*field) : nullptr;
    };
}

// Component i of a vector field (position_m, velocity_mps, process_noise) of the shown entity.
template <typename Entity, typename Lookup, typename V>
auto component(Lookup lookup, V Entity::*field, int i)
{
    return [lookup, field, i](Scenario &s) -> double * {
        Entity *e = lookup(s);
        return e ? &(e->*field)[i] : nullptr;
    };
}

inline QString positionTip(const QString &axis, const QString &key, const QString &what, const QString &paper)
{
    return fieldToolTip(QObject::tr("Position %1").arg(axis), key,
                        QObject::tr("%1 coordinate of %2, shown in km (the file stores metres). x is east, "
                                    "y is north of the map origin.")
                            .arg(axis == QLatin1String("x") ? QObject::tr("East") : QObject::tr("North"), what),
                        QObject::tr("%1 in %2").arg(axis, validText(scenariofile::schemaField(
                                                                scenariofile::SchemaObject::Receiver, "position_m"),
                                                            kShownKm)),
                        paper);
}

inline QString nameTip(const QString &what)
{
    return fieldToolTip(QObject::tr("Name"), QStringLiteral("name"),
                        QObject::tr("The %1's name, used on the map, in charts and in the output files.").arg(what),
                        QObject::tr("not empty, unique across transmitters, receivers and targets; applied "
                                    "when you press Return or leave the field"));
}

inline QVBoxLayout *pageLayout(QWidget *page)
{
    auto *layout = new QVBoxLayout(page);
    layout->setContentsMargins(0, 0, 4, 0);
    layout->setSpacing(8);
    return layout;
}

} // namespace msts::ui::panels
