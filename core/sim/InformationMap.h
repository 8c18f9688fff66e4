#pragma once
// Where one more look would help most: the studio's information overlay. Over a square grid, the
// log-determinant of the next step's information, sum over targets of w_t ln det(P_t^-1 + Phi_t)
// (the posterior information MII's cost is built on, MODEL.md 7.2), that the team would reach if one receiver were at
// the grid point, flying its present velocity, while the others fly straight on and every target is predicted from its
// estimate. Built on PolicyContext, so the information terms are the policies' own.
#include "model/Scenario.h"
#include "sim/StepRecord.h"

#include <vector>

namespace msts {

struct InformationMapSpec {
    int receiver = 0;            // the receiver moved over the grid
    Vec2 centreM = Vec2::Zero(); // the grid's centre
    double halfWidthM = 20000.0; // half the grid's side
    int cells = 64;              // per side
};

struct InformationMap {
    Vec2 firstCellM = Vec2::Zero(); // the centre of cell (0, 0), the south-west corner
    double cellM = 1.0;             // the cells' side
    int cells = 0;                  // per side
    std::vector<double> values;     // [row * cells + column], row 0 southmost, column 0 westmost
    double minValue = 0.0;          // of the finite values
    double maxValue = 0.0;

    Vec2 cellCentreM(int column, int row) const { return firstCellM + cellM * Vec2(column, row); }
    double at(int column, int row) const { return values[static_cast<std::size_t>(row) * cells + column]; }
};

// The map at the step after `record` (a record of `scenario`'s shape with its step's platforms and
// estimates). An empty map when the receiver does not exist or the record has no tracks.
InformationMap informationMap(const Scenario &scenario, const StepRecord &record, const InformationMapSpec &spec);

// The grid a map of `record` is drawn on by default: centred on the first target's estimate, wide
// enough for every receiver and transmitter (1.2 times the farthest), within [5 km, 300 km].
InformationMapSpec defaultInformationMapSpec(const StepRecord &record, int receiver, int cells = 64);

} // namespace msts
