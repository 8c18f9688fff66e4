#include "OutputCheck.h"

#include "CommandLine.h"

#include "output/AtomicFolder.h"

namespace msts::cli {

int checkOutputFolder(const std::string &command, const std::string &dir, const std::vector<const OutputKind *> &kinds)
{
    AtomicFolder folder(dir, kinds);
    if (folder.preflight())
        return -1;
    printErr("msts " + command + ": " + folder.errorString() + "\n");
    return folder.inTheWay() ? kExitUsage : kExitFailure;
}

} // namespace msts::cli
