#include "PolicyCatalog.h"

#include <QCoreApplication>

#include <array>

namespace msts::ui::panels {

namespace {

constexpr std::array<PolicyEntry, 5> kPolicies{{
    {"ecm", QT_TRANSLATE_NOOP("PolicyPanel", "ECM — error covariance minimisation"),
     QT_TRANSLATE_NOOP("PolicyPanel", "Minimises the weighted trace of the next predicted covariance (paper eq. "
                                      "17-19), searching the headings on a grid or by quasi-Newton."),
     true, false, true, true},
    {"mii", QT_TRANSLATE_NOOP("PolicyPanel", "MII — information increase (brute force)"),
     QT_TRANSLATE_NOOP("PolicyPanel", "Maximises the information increase ln det Φ (paper eq. 21) by a brute-force "
                                      "grid or quasi-Newton search."),
     true, false, false, true},
    {"mia", QT_TRANSLATE_NOOP("PolicyPanel", "MIA — closed-form approximation (fast)"),
     QT_TRANSLATE_NOOP("PolicyPanel", "MII approximated in closed form from L sampled headings per UAV (paper Sec. "
                                      "III-C): nearly the same tracks, much faster."),
     false, true, false, true},
    {"random", QT_TRANSLATE_NOOP("PolicyPanel", "Random headings"),
     QT_TRANSLATE_NOOP("PolicyPanel", "Each UAV turns by a uniform random angle within its turn limit (a baseline)."),
     false, false, false, false},
    {"fixed", QT_TRANSLATE_NOOP("PolicyPanel", "Fixed sensors (no motion)"),
     QT_TRANSLATE_NOOP("PolicyPanel", "The receivers do not move (a baseline)."), false, false, false, false},
}};

} // namespace

const PolicyEntry *policyEntry(std::string_view name)
{
    for (const PolicyEntry &entry : kPolicies)
        if (entry.name == name)
            return &entry;
    return nullptr;
}

QString policyLabel(const QString &name)
{
    const PolicyEntry *entry = policyEntry(name.toStdString());
    return entry ? QCoreApplication::translate("PolicyPanel", entry->label) : name;
}

QString policyDescription(const QString &name)
{
    const PolicyEntry *entry = policyEntry(name.toStdString());
    return QCoreApplication::translate("PolicyPanel", entry ? entry->description : "A registered policy.");
}

} // namespace msts::ui::panels
