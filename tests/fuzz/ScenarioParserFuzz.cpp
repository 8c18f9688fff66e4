// libFuzzer target: any bytes as a scenario file. parseScenario must return (errors or a
// scenario, never crash, hang or exhaust memory), and an accepted scenario must survive
// load-save-load unchanged (RoundTrip.h).
#include "RoundTrip.h"
#include "policy/PolicyRegistry.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray json(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const std::string source = "fuzz.msts.json";
    msts::fuzz::checkRoundTrip(msts::parseScenario(json, source, msts::policyNames()), source);
    return 0;
}
