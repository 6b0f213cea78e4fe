// MidSagittal_to_AreaFunction: the vocal tract's mid-sagittal outline → its area function, after
// Maeda (1990) "Compensatory articulation during speech" (semi-polar grid, α-β law, lip tube):
//  1. every grid line cuts the outline: from the outermost crossing of the inner contour (tongue,
//     laryngopharynx, floor of the mouth) to the first crossing of the outer one (larynx,
//     pharynx, velum, palate, incisor) beyond it; a line the tongue has reached gives d = 0.
//     Between two grid lines, the lines of the family they span (ends, α and β interpolated)
//     cut the outline through every point of the inner contour — the points of the tongue's
//     surface curve, which are where wall contact acts (biomech/WallContact.h) — so that the
//     tract closes where, and only where, that surface meets a wall, not only on grid lines;
//  2. the sagittal width is the cut corrected for the line's obliquity to the midline,
//     w = d·|sin ∠(cut, midline)| (the cos correction of the GIPSA code, Soquet et al. 2002);
//  3. A = scale·α·w^β (cm, cm²; Heinz & Stevens 1964; Maeda's α, β per grid line), except in
//     the laryngeal tube just above the glottis, which has its own law (Soquet et al. 2002);
//  4. the midline runs through the cuts' midpoints; each stretch between two cuts becomes two
//     half sections with the areas of its two cuts, so an occlusion at one line is a zero area
//     (a mean over the stretch would never close);
//  5. the lips: a tube of the given length with the area of an ellipse of the given opening
//     (Maeda: A = π·(h/2)·(w/2)), as two equal sections.
// The first cut is the glottis itself (a given segment across the larynx), not a grid line.
#pragma once
#include <vector>

#include "glossa/LipTube.h"
#include "glossa/Point2.h"
#include "glossa/SagittalGrid.h"
#include "glossa/acoustics/AreaFunction.h"

namespace glossa::acoustics {

using glossa::Point2;  // core's (core/glossa/Point2.h), the grid's too (core/glossa/SagittalGrid.h)
using glossa::SagittalGrid;
using glossa::SagittalGridLine;
using Polyline = std::vector<Point2>;

struct MidSagittalOutline {
    Polyline inner, outer;                // each from the larynx up to the mouth
    Point2 glottis_inner, glottis_outer;  // the glottis: the area function's first cut
};

// One cut, for figures and tests: on grid line `line` (fraction 0), or on the line of the family
// between `line` and the next one at `fraction` ∈ (0, 1) of the way (through an inner-contour point).
struct SagittalCut {
    int line = -1;        // grid line index; -1 for the glottis
    Point2 inner, outer;  // where the contours cross it (equal when closed)
    double width_m = 0, area_m2 = 0;
    double fraction = 0;
};

// The area function glottis → lips. Grid lines that do not cross both contours are left out
// (below the glottis, beyond the incisors). Throws std::invalid_argument when fewer than two
// lines cut the outline.
AreaFunction midSagittalToAreaFunction(const SagittalGrid& grid, const MidSagittalOutline& outline, const LipTube& lips,
                                       std::vector<SagittalCut>* cuts = nullptr);

}  // namespace glossa::acoustics
