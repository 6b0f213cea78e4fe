// Point2: a point of the mid-sagittal plane (m; x towards the lips, y up), the one 2D point type
// of the values the stages pass each other (the speaker's grid, the tract's outlines, the area
// function's cuts). Inside the FEM tongue, positions are Eigen vectors (biomech/), converted at
// its edge.
#pragma once

namespace glossa {

struct Point2 {
    double x_m = 0, y_m = 0;
};

}  // namespace glossa
