// VocalTract: the speaker's mid-sagittal vocal tract around the simulated tongue — where the
// tongue's surface sits among the fixed outlines of the speaker's anatomy (the model file's
// SpeakerAnatomy), and the semi-polar grid that cuts them (docs/architecture.md). Built once per model; outline(x) then gives
// the outline for any tongue configuration x.
//   inner contour: larynx front → anterior laryngopharynx (Maeda) → the tongue's posterior
//     surface below its root node → the tongue's upper surface root → tip → the lower incisor's
//     tip; the tongue part is the curve through its surface nodes that contact acts on too
//     (biomech/SurfaceCurve.h: centripetal Catmull–Rom, 4 points per element edge);
//   outer contour: larynx rear → pharynx → velum → palate → upper incisor tip (the contact wall);
//   glottis: the larynx segment (front → rear).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "glossa/acoustics/MidSagittal_to_AreaFunction.h"
#include "glossa/biomech/TongueModel.h"

namespace glossa::synth {

class VocalTract {
public:
    explicit VocalTract(const biomech::TongueModel& model);  // throws std::invalid_argument

    const acoustics::SagittalGrid& grid() const { return grid_; }
    acoustics::MidSagittalOutline outline(const std::vector<Eigen::Vector2d>& x) const;
    // The area function of the tract with the tongue at x and the given lip tube (and, when
    // asked, each grid line's cut: where an occlusion lies).
    acoustics::AreaFunction areaFunction(const std::vector<Eigen::Vector2d>& x, const LipTube& lips,
                                         std::vector<acoustics::SagittalCut>* cuts = nullptr) const;
    const std::vector<int>& tongueNodes() const { return tongue_; }  // TongueSurface::tract

private:
    acoustics::SagittalGrid grid_;
    acoustics::Polyline below_tongue_, beyond_tip_, outer_;
    acoustics::Point2 glottis_inner_, glottis_outer_;
    std::vector<int> tongue_;
};

}  // namespace glossa::synth
