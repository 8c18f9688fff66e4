#include "policy/PolicyRegistry.h"

#include "policy/EcmPolicy.h"
#include "policy/FixedPolicy.h"
#include "policy/MiaPolicy.h"
#include "policy/MiiPolicy.h"
#include "policy/RandomPolicy.h"

#include <algorithm>
#include <functional>

namespace msts {
namespace {

struct Registration {
    std::string name;
    std::function<std::unique_ptr<HeadingPolicy>(const PolicySetup &)> make;
};

template <typename Policy>
Registration registration(const char *name)
{
    return {name, [](const PolicySetup &setup) { return std::make_unique<Policy>(setup); }};
}

const std::vector<Registration> &registrations()
{
    static const std::vector<Registration> table{
        registration<EcmPolicy>("ecm"),
        registration<MiiPolicy>("mii"),
        registration<MiaPolicy>("mia"),
        registration<RandomPolicy>("random"),
        registration<FixedPolicy>("fixed"),
    };
    return table;
}

} // namespace

const std::vector<std::string> &policyNames()
{
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const Registration &r : registrations())
            n.push_back(r.name);
        return n;
    }();
    return names;
}

bool isPolicyName(const std::string &name)
{
    const auto &names = policyNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

std::optional<PolicyVariant> policyVariant(const std::string &label)
{
    const std::size_t at = label.find("@h");
    if (at == std::string::npos)
        return isPolicyName(label) ? std::optional<PolicyVariant>(PolicyVariant{label, 0}) : std::nullopt;
    const std::string name = label.substr(0, at);
    const std::string digits = label.substr(at + 2);
    if ((name != "ecm" && name != "mii") || digits.empty() || digits.size() > 2 ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }) || digits[0] == '0')
        return std::nullopt;
    const int steps = std::stoi(digits);
    if (steps > 50)
        return std::nullopt;
    return PolicyVariant{name, steps};
}

std::unique_ptr<HeadingPolicy> makePolicy(const std::string &name, const PolicySetup &setup)
{
    for (const Registration &r : registrations())
        if (r.name == name)
            return r.make(setup);
    return nullptr;
}

} // namespace msts
