#pragma once
// The names of the target state's components, in the state's order (x, y, vx, vy), and the units
// of their variances, as the forms label them.
#include <QString>
#include <QStringList>

namespace msts::ui::panels {

inline const QStringList &axes()
{
    static const QStringList a{QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("vx"), QStringLiteral("vy")};
    return a;
}

inline const QStringList &varianceUnits()
{
    static const QStringList u{QStringLiteral("m²"), QStringLiteral("m²"), QStringLiteral("m²/s²"),
                               QStringLiteral("m²/s²")};
    return u;
}

} // namespace msts::ui::panels
