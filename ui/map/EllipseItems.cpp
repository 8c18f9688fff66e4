#include "EllipseItems.h"

#include "MapCoordinates.h"

#include <Eigen/Eigenvalues>

#include <QPainterPath>

#include <cmath>

namespace msts::ui::map {
namespace {

constexpr int kCovarianceSegments = 96;
// A range ellipse can be hundreds of km across and is looked at closely near the target: chords
// of 1/1440 of the perimeter stay within a metre of the curve at 150 km.
constexpr int kRangeEllipseSegments = 1440;

} // namespace

// --- CovarianceEllipseItem ---

CovarianceEllipseItem::CovarianceEllipseItem(int target)
    : m_target(target)
{
    setZValue(zorder::Covariance);
}

void CovarianceEllipseItem::setEllipse(const Vec2 &centreM, const Mat2 &covarianceM2, double sigma)
{
    // P = V diag(l) V^T: the sigma-ellipse is centre + sigma V diag(sqrt l) [cos t, sin t]^T.
    const Eigen::SelfAdjointEigenSolver<Mat2> eig(0.5 * (covarianceM2 + covarianceM2.transpose()));
    if (eig.info() != Eigen::Success || !centreM.allFinite()) {
        setVisible(false);
        return;
    }
    const Vec2 axes = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt() * sigma;
    const Mat2 scaled = eig.eigenvectors() * axes.asDiagonal();
    QPainterPath p;
    for (int s = 0; s <= kCovarianceSegments; ++s) {
        const double t = 2.0 * kPi * s / kCovarianceSegments;
        const QPointF q = toScene(centreM + scaled * Vec2(std::cos(t), std::sin(t)));
        if (s == 0)
            p.moveTo(q);
        else
            p.lineTo(q);
    }
    p.closeSubpath();
    setOverlayPath(p);
    setVisible(true);
}

// --- RangeEllipseItem ---

RangeEllipseItem::RangeEllipseItem()
{
    setZValue(zorder::RangeEllipse);
}

void RangeEllipseItem::setEllipse(const Vec2 &transmitterM, const Vec2 &receiverM, const Vec2 &throughM)
{
    // Foci p_j and r_i; the range sum d_t + d_r = 2a through the point; b^2 = a^2 - c^2.
    const double rangeSumM = (throughM - transmitterM).norm() + (throughM - receiverM).norm();
    const Vec2 baseline = receiverM - transmitterM;
    const double c = 0.5 * baseline.norm();
    const double a = 0.5 * rangeSumM;
    if (!(a > c + 1e-6) || !std::isfinite(a)) {
        setVisible(false);
        return;
    }
    const double b = std::sqrt(a * a - c * c);
    const Vec2 centre = 0.5 * (transmitterM + receiverM);
    const Vec2 u = c > 0.0 ? Vec2(baseline / (2.0 * c)) : Vec2(1.0, 0.0);
    const Vec2 v(-u.y(), u.x());
    QPainterPath p;
    for (int s = 0; s <= kRangeEllipseSegments; ++s) {
        const double t = 2.0 * kPi * s / kRangeEllipseSegments;
        const QPointF q = toScene(centre + a * std::cos(t) * u + b * std::sin(t) * v);
        if (s == 0)
            p.moveTo(q);
        else
            p.lineTo(q);
    }
    p.closeSubpath();
    setOverlayPath(p);
    setVisible(true);
}

} // namespace msts::ui::map
