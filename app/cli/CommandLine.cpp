#include "CommandLine.h"

#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"

#include <algorithm>
#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <iostream>

namespace msts::cli {

std::string ParsedArguments::value(const std::string &name, const std::string &fallback) const
{
    const auto it = values.find(name);
    return it == values.end() || it->second.empty() ? fallback : it->second.back();
}

std::vector<std::string> ParsedArguments::all(const std::string &name) const
{
    const auto it = values.find(name);
    return it == values.end() ? std::vector<std::string>{} : it->second;
}

ParsedArguments parseArguments(const std::vector<std::string> &arguments, const std::vector<OptionSpec> &options)
{
    std::vector<OptionSpec> specs = options;
    specs.push_back({"help", "", "", false});
    specs.push_back({"version", "", "", false});
    ParsedArguments parsed;
    bool optionsEnded = false;
    for (std::size_t a = 0; a < arguments.size(); ++a) {
        const std::string &arg = arguments[a];
        if (optionsEnded || arg.size() < 2 || arg[0] != '-') {
            parsed.positional.push_back(arg);
            continue;
        }
        if (arg == "--") {
            optionsEnded = true;
            continue;
        }
        std::string name;
        std::string inlineValue;
        bool hasInlineValue = false;
        if (arg == "-h") {
            name = "help";
        } else if (arg.rfind("--", 0) == 0) {
            const std::size_t eq = arg.find('=');
            name = arg.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
            if (eq != std::string::npos) {
                inlineValue = arg.substr(eq + 1);
                hasInlineValue = true;
            }
        } else {
            parsed.error = "unknown option '" + arg + "'";
            return parsed;
        }
        const auto spec = std::find_if(specs.begin(), specs.end(), [&](const OptionSpec &s) { return s.name == name; });
        if (spec == specs.end()) {
            parsed.error = "unknown option '--" + name + "'";
            return parsed;
        }
        std::string value;
        if (spec->valueName.empty()) {
            if (hasInlineValue) {
                parsed.error = "option '--" + name + "' takes no value";
                return parsed;
            }
        } else if (hasInlineValue) {
            value = inlineValue;
        } else if (a + 1 < arguments.size()) {
            value = arguments[++a];
        } else {
            parsed.error = "option '--" + name + "' needs a value (" + spec->valueName + ")";
            return parsed;
        }
        if (!spec->repeatable && !spec->valueName.empty() && parsed.isSet(name)) {
            parsed.error = "option '--" + name + "' given more than once";
            return parsed;
        }
        parsed.values[name].push_back(value);
    }
    return parsed;
}

std::string optionsHelp(const std::vector<OptionSpec> &options)
{
    std::vector<OptionSpec> all = options;
    all.push_back({"help", "", "Show this help and exit.", false});
    std::vector<std::string> left;
    std::size_t width = 0;
    for (const OptionSpec &o : all) {
        std::string l = "  --" + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
        width = std::max(width, l.size());
        left.push_back(l);
    }
    std::string text = "Options:\n";
    for (std::size_t k = 0; k < all.size(); ++k)
        text += left[k] + std::string(width - left[k].size() + 3, ' ') + all[k].help + "\n";
    return text;
}

std::string versionText() { return std::string("msts ") + MSTS_VERSION; }

std::string format(const char *pattern, ...)
{
    va_list args;
    va_start(args, pattern);
    va_list copy;
    va_copy(copy, args);
    const int size = std::vsnprintf(nullptr, 0, pattern, copy);
    va_end(copy);
    std::string out(size > 0 ? static_cast<std::size_t>(size) : 0, '\0');
    if (size > 0)
        std::vsnprintf(out.data(), out.size() + 1, pattern, args);
    va_end(args);
    return out;
}

bool parseInteger(const std::string &text, long long &value)
{
    const char *end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    return !text.empty() && result.ec == std::errc{} && result.ptr == end;
}

bool parseNumber(const std::string &text, double &value)
{
    const char *end = text.data() + text.size();
    const auto result = std::from_chars(text.data(), end, value);
    return !text.empty() && result.ec == std::errc{} && result.ptr == end;
}

bool parsePolicyList(const std::string &text, std::vector<std::string> &policies, std::string &error)
{
    policies.clear();
    std::size_t begin = 0;
    while (true) {
        const std::size_t comma = text.find(',', begin);
        const std::string name = text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
        if (name.empty()) {
            error = "--policies: an empty policy name in '" + text + "'";
            return false;
        }
        if (!policyVariant(name)) {
            error = "--policies: unknown policy '" + name + "' (known: " + joinedPolicyNames() +
                    "; ecm and mii also with a receding horizon of N steps, 1 to 50, as ecm@hN)";
            return false;
        }
        for (const std::string &p : policies)
            if (p == name) {
                error = "--policies: '" + name + "' given twice";
                return false;
            }
        policies.push_back(name);
        if (comma == std::string::npos)
            return true;
        begin = comma + 1;
    }
}

bool parseThreadCount(const std::string &text, int &threads, std::string &error)
{
    long long value = 0;
    if (!parseInteger(text, value) || value < 1 || value > 4096) {
        error = "--threads: must be an integer from 1 to 4096 (got '" + text + "')";
        return false;
    }
    threads = static_cast<int>(value);
    return true;
}

bool collectScenarioOverrides(const ParsedArguments &args, std::vector<std::string> &overrides, std::string &error)
{
    overrides = args.all("set");
    if (args.isSet("seed")) {
        long long seed = 0;
        if (!parseInteger(args.value("seed"), seed) || seed < 0) {
            error = "--seed: must be a non-negative integer (got '" + args.value("seed") + "')";
            return false;
        }
        overrides.push_back("seed=" + args.value("seed"));
    }
    if (args.isSet("duration-s")) {
        double duration = 0.0;
        if (!parseNumber(args.value("duration-s"), duration)) {
            error = "--duration-s: must be a number of seconds (got '" + args.value("duration-s") + "')";
            return false;
        }
        overrides.push_back("time.duration_s=" + args.value("duration-s"));
    }
    if (args.isSet("policy")) {
        const std::string name = args.value("policy");
        if (!isPolicyName(name)) {
            error = "--policy: unknown policy '" + name + "' (known: " + joinedPolicyNames() + ")";
            return false;
        }
        overrides.push_back("policy.name=" + name);
    }
    return true;
}

std::string joinedPolicyNames()
{
    std::string names;
    for (const std::string &n : policyNames())
        names += (names.empty() ? "" : ", ") + n;
    return names;
}

void printScenarioErrors(const std::string &path, const ScenarioLoadResult &result)
{
    for (const ScenarioError &e : result.errors)
        printErr(e.message + "\n");
    if (result.errors.empty())
        printErr(path + ": invalid scenario\n");
}

void printOut(const std::string &text) { std::cout << text << std::flush; }
void printErr(const std::string &text) { std::cerr << text << std::flush; }

std::string nonFiniteWarning(const std::vector<NonFiniteColumn> &columns)
{
    std::int64_t total = 0;
    std::string named;
    for (const NonFiniteColumn &column : columns) {
        total += column.cells;
        named += format("%s%s %lld", named.empty() ? "" : ", ", column.column.c_str(),
                        static_cast<long long>(column.cells));
    }
    if (total == 0)
        return {};
    return format("warning: %lld non-finite values written as empty cells (%s)\n", static_cast<long long>(total),
                  named.c_str());
}

int answerStandardOptions(const ParsedArguments &args, const std::string &command, const std::string &help)
{
    if (!args.error.empty()) {
        printErr("msts " + command + ": " + args.error + " (see msts " + command + " --help)\n");
        return kExitUsage;
    }
    if (args.isSet("help")) {
        printOut(help);
        return kExitOk;
    }
    if (args.isSet("version")) {
        printOut(versionText() + "\n");
        return kExitOk;
    }
    return -1;
}

} // namespace msts::cli
