#pragma once
// What the policy panel says about each registered heading policy, and which of its settings
// apply (MODEL.md sec. 7): one row a policy, so that a new policy is one more row.
#include <QString>

#include <string_view>

namespace msts::ui::panels {

struct PolicyEntry {
    std::string_view name;   // policy.name, as the registry knows it
    const char *label;       // the combo box's text (translated in the "PolicyPanel" context)
    const char *description; // one or two sentences under the combo box
    bool searches;           // the solver and grid points apply (ECM, MII)
    bool sampled;            // mia_samples applies (MIA)
    bool weighted;           // ecm_weights apply (ECM)
    bool standoff;           // standoff_m applies (the optimising policies)
};

// nullptr for a name the catalogue does not describe (a policy registered later: every setting
// applies to it, and it is shown by its name).
const PolicyEntry *policyEntry(std::string_view name);

QString policyLabel(const QString &name);
QString policyDescription(const QString &name);

} // namespace msts::ui::panels
