// libFuzzer target: the input is a few `--set KEY=VALUE` strings, one per line, applied to the
// paper's scenario (scenarios/paper-2010.msts.json, read once). The parser must reject bad
// overrides with errors, never crash, and an accepted result must survive load-save-load.
#include "RoundTrip.h"
#include "policy/PolicyRegistry.h"

#include <QFile>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace {

// More lines than this go into the last override: a few are enough to combine a creating
// override with one that edits what it created, and a bound keeps each input fast.
constexpr std::size_t kMaxOverrides = 8;

const QByteArray &paperScenario()
{
    static const QByteArray text = [] {
        QFile file(QStringLiteral(MSTS_PAPER_SCENARIO));
        if (!file.open(QIODevice::ReadOnly))
            msts::fuzz::fail("cannot read the base scenario", QByteArrayLiteral(MSTS_PAPER_SCENARIO));
        return file.readAll();
    }();
    return text;
}

std::vector<std::string> splitOverrides(const std::string &input)
{
    std::vector<std::string> overrides;
    std::size_t start = 0;
    while (overrides.size() + 1 < kMaxOverrides) {
        const std::size_t end = input.find('\n', start);
        if (end == std::string::npos)
            break;
        overrides.push_back(input.substr(start, end - start));
        start = end + 1;
    }
    overrides.push_back(input.substr(start));
    return overrides;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string input(reinterpret_cast<const char *>(data), size);
    const std::string source = "paper-2010.msts.json";
    msts::fuzz::checkRoundTrip(msts::parseScenario(paperScenario(), source, msts::policyNames(), splitOverrides(input)),
                               source);
    return 0;
}
