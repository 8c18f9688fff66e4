#include "policy/HeadingPolicy.h"

namespace msts {

const char *costKindName(CostKind kind)
{
    switch (kind) {
    case CostKind::Trace:
        return "trace";
    case CostKind::LogDet:
        return "logdet";
    case CostKind::LogDetPrior:
        return "logdet_prior";
    case CostKind::None:
        break;
    }
    return "";
}

} // namespace msts
