#pragma once
// The ellipses the map draws over a run: the estimate's covariance ellipse and each bistatic
// channel's range ellipse.
#include "MapStyle.h"
#include "OverlayPathItem.h"

#include "model/Geometry.h"

#include <QColor>

namespace msts::ui::map {

class CovarianceEllipseItem final : public OverlayPathItem {
public:
    enum { Type = itemtype::CovarianceEllipse };
    explicit CovarianceEllipseItem(int target);
    int type() const override { return Type; }
    int target() const { return m_target; }
    // The sigma-ellipse of a 2x2 position covariance (East-North, m^2) about centreM.
    void setEllipse(const Vec2 &centreM, const Mat2 &covarianceM2, double sigma);

private:
    int m_target;
};

// The ellipse of constant bistatic range d_t + d_r with foci transmitter and receiver.
class RangeEllipseItem final : public OverlayPathItem {
public:
    enum { Type = itemtype::RangeEllipse };
    RangeEllipseItem();
    int type() const override { return Type; }
    // Hides itself when the geometry is degenerate (the point lies on the baseline).
    void setEllipse(const Vec2 &transmitterM, const Vec2 &receiverM, const Vec2 &throughM);
};

// One bistatic channel for a range ellipse.
struct RangeChannel {
    Vec2 transmitterM = Vec2::Zero();
    Vec2 receiverM = Vec2::Zero();
    Vec2 targetM = Vec2::Zero();
    QColor color;
};

} // namespace msts::ui::map
