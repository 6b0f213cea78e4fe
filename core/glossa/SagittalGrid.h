// SagittalGrid: Maeda's semi-polar grid of the mid-sagittal plane with its area laws (Maeda 1990;
// the laryngeal tube's law of Soquet et al. 2002) — part of the speaker's anatomy (the tongue
// model file, biomech/SpeakerAnatomy.h) and what the area function is cut along
// (acoustics/MidSagittal_to_AreaFunction.h): one type for both, here because neither stage
// includes the other.
#pragma once
#include <vector>

#include "glossa/Point2.h"

namespace glossa {

struct SagittalGridLine {
    Point2 inner, outer;         // the line's ends, inner (tongue side) → outer (wall side)
    double alpha = 1, beta = 1;  // A[cm²] = scale·α·w[cm]^β
};

struct SagittalGrid {
    std::vector<SagittalGridLine> lines;  // glottis → lips; empty: no area function
    double area_scale = 1;                // Maeda's ×1.4 for speaker PB
    // The laryngeal tube: cuts within this distance of the glottis (along the midline, the
    // glottis included) use the larynx law A[cm²] = α·w^β instead (Soquet et al. 2002, region 1;
    // a pharyngeal law there makes the epilarynx 3–4× too wide). Length 0: no larynx law.
    double larynx_length_m = 0, larynx_alpha = 1, larynx_beta = 1;
};

}  // namespace glossa
