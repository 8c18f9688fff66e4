#include "policy/PolicyObjectives.h"

#include <Eigen/Cholesky>
#include <limits>

namespace msts {

std::vector<Mat4> informationAt(const PolicyContext &context, const std::vector<double> &headingsRad,
                                std::vector<int> *usableChannels)
{
    std::vector<Mat4> phi(context.targets.size(), Mat4::Zero());
    if (usableChannels)
        usableChannels->assign(context.targets.size(), 0);
    for (int t = 0; t < context.targetCount(); ++t)
        for (int i = 0; i < context.receiverCount(); ++i) {
            int usable = 0;
            phi[t] += context.receiverInformation(t, i, headingsRad[i], nullptr, &usable);
            if (usableChannels)
                (*usableChannels)[t] += usable;
        }
    return phi;
}

double ecmTargetCost(const PolicyContext &context, int target, const Mat4 &phi)
{
    const Mat4 B = context.targets[target].information + phi;
    const Mat4 nextCovariance = context.A * B.llt().solve(context.A.transpose()); // A B^-1 A^T
    const Vec4 &w = context.ecmWeights;
    return (w.asDiagonal() * nextCovariance).trace() + (w.asDiagonal() * context.Q).trace();
}

double ecmInformationCost(const PolicyContext &context, std::span<const Mat4> phiPerTarget)
{
    double total = 0.0;
    for (int t = 0; t < context.targetCount(); ++t)
        total += context.targets[t].weight * ecmTargetCost(context, t, phiPerTarget[t]);
    return total;
}

double miiInformationCost(const PolicyContext &context, std::span<const Mat4> phiPerTarget,
                          const std::vector<char> &priorForms)
{
    double total = 0.0;
    for (int t = 0; t < context.targetCount(); ++t)
        total += context.targets[t].weight * miiTargetLogDet(context, t, phiPerTarget[t], priorForms[t] != 0);
    return total;
}

double ecmCost(const PolicyContext &context, const std::vector<double> &headingsRad, std::vector<double> *gradient)
{
    if (gradient)
        gradient->assign(headingsRad.size(), 0.0);
    double total = 0.0;
    const Mat4 W = context.ecmWeights.asDiagonal();
    std::vector<Mat4> dPhi(gradient ? context.receivers.size() : 0, Mat4::Zero()); // no allocation without
    for (int t = 0; t < context.targetCount(); ++t) {
        Mat4 phi = Mat4::Zero();
        for (int i = 0; i < context.receiverCount(); ++i)
            phi += context.receiverInformation(t, i, headingsRad[i], gradient ? &dPhi[i] : nullptr);
        const double weight = context.targets[t].weight;
        total += weight * ecmTargetCost(context, t, phi);
        if (!gradient)
            continue;
        const Mat4 B = context.targets[t].information + phi;
        const Eigen::LLT<Mat4> llt(B);
        const Mat4 BinvAt = llt.solve(context.A.transpose()); // B^-1 A^T
        const Mat4 WABinv = W * BinvAt.transpose();           // W A B^-1
        for (int i = 0; i < context.receiverCount(); ++i)
            (*gradient)[i] -= weight * (WABinv * dPhi[i] * BinvAt).trace();
    }
    return total;
}

double miiTargetLogDet(const PolicyContext &context, int target, const Mat4 &phi, bool priorForm)
{
    const Mat4 M = priorForm ? Mat4(context.targets[target].information + phi) : phi;
    const Eigen::LLT<Mat4> llt(M);
    if (llt.info() != Eigen::Success)
        return -std::numeric_limits<double>::infinity();
    const Vec4 diagonal = llt.matrixLLT().diagonal();
    if (!(diagonal.minCoeff() > 0.0))
        return -std::numeric_limits<double>::infinity();
    return 2.0 * diagonal.array().log().sum();
}

std::vector<char> miiPriorForms(const PolicyContext &context)
{
    std::vector<int> usable;
    informationAt(context, context.previousHeadings(), &usable);
    std::vector<char> prior(context.targets.size(), 0);
    for (int t = 0; t < context.targetCount(); ++t)
        prior[t] = usable[t] < 2 ? 1 : 0;
    return prior;
}

double miiCost(const PolicyContext &context, const std::vector<double> &headingsRad,
               const std::vector<char> &priorForms, std::vector<double> *gradient)
{
    if (gradient)
        gradient->assign(headingsRad.size(), 0.0);
    double total = 0.0;
    std::vector<Mat4> dPhi(gradient ? context.receivers.size() : 0, Mat4::Zero()); // no allocation without
    for (int t = 0; t < context.targetCount(); ++t) {
        Mat4 phi = Mat4::Zero();
        for (int i = 0; i < context.receiverCount(); ++i)
            phi += context.receiverInformation(t, i, headingsRad[i], gradient ? &dPhi[i] : nullptr);
        const double weight = context.targets[t].weight;
        const double logDet = miiTargetLogDet(context, t, phi, priorForms[t] != 0);
        total += weight * logDet;
        if (!gradient || !std::isfinite(logDet))
            continue;
        const Mat4 M = priorForms[t] ? Mat4(context.targets[t].information + phi) : phi;
        const Eigen::LLT<Mat4> llt(M);
        for (int i = 0; i < context.receiverCount(); ++i)
            (*gradient)[i] += weight * llt.solve(dPhi[i]).trace(); // tr(M^-1 dPhi_i)
    }
    return total;
}

} // namespace msts
