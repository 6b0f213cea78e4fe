// The tongue-motion files of `glossa simulate` and `glossa render --motion` (one format, one writer):
//   MOTION:   time_s,TT_x_mm,TT_y_mm,TB_x_mm,TB_y_mm,TD_x_mm,TD_y_mm,TR_x_mm,TR_y_mm,area_cm2,penetration_mm,contact_force_n
//   CONTOURS: time_s,point,x_mm,y_mm (the tongue's upper surface, root → tip)
//   FORCES:   time_s,<MUSCLE>_n,…,contact_n (each muscle's summed fibre tension and the total
//             contact force, N)
#pragma once
#include <string>
#include <vector>

#include "glossa/biomech/TongueSimulation.h"
#include "glossa/biomech/TongueSurface.h"

namespace glossa::biomech {

std::string motionCsv(const std::vector<TongueFrame>& frames, const TongueSurface& surf, const Mesh& mesh);
std::string contoursCsv(const std::vector<TongueFrame>& frames, const TongueSurface& surf);
std::string forcesCsv(const std::vector<TongueFrame>& frames, const TongueModel& model);
// Each muscle's peak force over the frames against its maximum, one line per muscle.
std::string peakForcesReport(const std::vector<TongueFrame>& frames, const TongueModel& model);

}  // namespace glossa::biomech
