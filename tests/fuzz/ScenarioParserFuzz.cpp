// libFuzzer target: any bytes as a scenario file. parseScenario must return (errors or a
// scenario, never crash, hang or exhaust memory), and an accepted scenario must survive
// load-save-load unchanged (RoundTrip.h).
#include "RoundTrip.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const QByteArray json(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    msts::fuzz::checkRoundTrip(msts::parseScenario(json, "fuzz.msts.json"));
    return 0;
}
