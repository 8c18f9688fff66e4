#pragma once
// The app's colours, one place for the charts and the map: UAV i has the same colour in every
// view. Based on the Okabe-Ito palette (distinguishable with the common colour-vision
// deficiencies), calm on a white background.
#include "policy/PolicyRegistry.h"

#include <QColor>

#include <algorithm>
#include <array>
#include <optional>
#include <string>

namespace msts::ui {

// A qualitative colour for the i-th of a list (UAVs, policies); cycles after 8, a shade darker
// each cycle.
inline QColor seriesColor(int i)
{
    static const std::array<QColor, 8> colors{
        QColor(0x00, 0x72, 0xB2), // blue
        QColor(0xD5, 0x5E, 0x00), // vermillion
        QColor(0x00, 0x9E, 0x73), // bluish green
        QColor(0xCC, 0x79, 0xA7), // reddish purple
        QColor(0xE6, 0x9F, 0x00), // orange
        QColor(0x56, 0xB4, 0xE9), // sky blue
        QColor(0x8C, 0x6D, 0x31), // ochre
        QColor(0x6A, 0x3D, 0x9A), // violet
    };
    const int n = static_cast<int>(colors.size());
    const int index = ((i % n) + n) % n;
    const int cycle = i >= 0 ? i / n : 0;
    return cycle == 0 ? colors[index] : colors[index].darker(100 + 25 * cycle);
}

// Receiver (UAV) i, in scenario order.
inline QColor receiverColor(int i) { return seriesColor(i); }

// Target t: dark, saturated tones apart in hue (red, purple, gold, blue-grey), none of them a
// UAV's: two targets must never be told apart by shade alone.
inline QColor targetColor(int t)
{
    static const std::array<QColor, 4> colors{
        QColor(0xC6, 0x28, 0x28), // red
        QColor(0x6A, 0x1B, 0x9A), // purple
        QColor(0x9E, 0x7A, 0x00), // dark gold
        QColor(0x37, 0x47, 0x4F), // blue-grey
    };
    const int n = static_cast<int>(colors.size());
    const int cycle = t >= 0 ? t / n : 0;
    const QColor c = colors[((t % n) + n) % n];
    return cycle == 0 ? c : c.darker(100 + 30 * cycle);
}

// Transmitter j.
inline QColor transmitterColor(int j)
{
    static const std::array<QColor, 3> colors{QColor(0x55, 0x55, 0x55), QColor(0x2F, 0x6B, 0x4F), QColor(0x80, 0x5B, 0x10)};
    const int n = static_cast<int>(colors.size());
    return colors[((j % n) + n) % n];
}

// Policy number i of policyNames() (so a policy keeps its colour whichever are compared).
inline QColor policyColor(int i) { return seriesColor(i); }
// A policy by name (an unregistered name gets the colour after the registered ones).
// A registered policy's colour; a receding-horizon variant ("ecm@h10") a tone of its policy's:
// lighter up to 5 steps ahead (H = 5: 65% lighter), darker beyond (H = 10: 90% darker), so that a
// study's horizons read as one family and stay apart.
inline QColor policyColor(const std::string &name)
{
    const auto &names = policyNames();
    const std::optional<PolicyVariant> variant = policyVariant(name);
    const std::string base = variant ? variant->name : name;
    const QColor color = policyColor(static_cast<int>(std::find(names.begin(), names.end(), base) - names.begin()));
    if (!variant || variant->horizonSteps <= 1)
        return color;
    const int h = variant->horizonSteps;
    return h <= 5 ? color.lighter(100 + 13 * h) : color.darker(100 + 9 * std::min(h, 15));
}

// Target t's line where policies are compared (one colour per policy): solid, dash-dot, dotted.
// Dashed is kept for the bounds.
inline Qt::PenStyle targetPenStyle(int t)
{
    static const std::array<Qt::PenStyle, 3> styles{Qt::SolidLine, Qt::DashDotLine, Qt::DotLine};
    return styles[static_cast<std::size_t>(((t % 3) + 3) % 3)];
}

// Secondary marks (a bound, a reference), drawn dashed: a lighter tone of the main colour, and
// for the app's dark neutral tones a mid grey (lighter() barely changes them).
inline QColor referenceColor(const QColor &main)
{
    if (main.valueF() < 0.35)
        return QColor::fromHsvF(main.hsvHueF() < 0 ? 0 : main.hsvHueF(), main.hsvSaturationF() * 0.6, 0.58);
    return main.lighter(140);
}

} // namespace msts::ui
