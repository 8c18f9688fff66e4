#pragma once
// msts-studio and msts-studio-bench answer --help and --version without a display: a
// QApplication needs one, a QCoreApplication does not (so they work over ssh and in scripts).
#include <cstring>

namespace msts::ui {

// True when the arguments ask only for text: --help, --help-all, -h, -?, --version, -v.
inline bool asksOnlyForText(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        for (const char *option : {"-h", "--help", "--help-all", "-?", "-v", "--version"})
            if (std::strcmp(argv[i], option) == 0)
                return true;
    return false;
}

} // namespace msts::ui
