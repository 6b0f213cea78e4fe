// SpeakerAnatomy: what the area function needs of the speaker beside the tongue — Maeda's
// semi-polar grid with its area laws (Maeda 1990; the laryngeal tube's law of Soquet et al.
// 2002), the lips at rest, the glottis, the incisors and the fixed outlines around the tongue.
// The tongue model file holds them (its "area_function", "lips", "outlines", "walls" and
// "landmarks"); readTongueModel resolves them once, by name, into this value, so that the
// stages that cut the tract (synth/VocalTract) read fields, not names. SI units (m).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "glossa/LipTube.h"
#include "glossa/SagittalGrid.h"

namespace glossa::biomech {

struct SpeakerAnatomy {
    SagittalGrid grid;  // Maeda's grid with its area laws and the larynx law; no lines: no area function
    LipTube lips;       // the lip tube ahead of the incisors, at rest
    Eigen::Vector2d glottis_front_m = Eigen::Vector2d::Zero(), glottis_rear_m = Eigen::Vector2d::Zero();
    // The inner contour below the tongue: the anterior laryngopharynx, from its top down to the
    // larynx's front (outline "anterior_laryngopharynx").
    std::vector<Eigen::Vector2d> laryngopharynx_m;
    // The outer contour: upper incisor tip → palate → velum → pharynx (the contact wall
    // "incisor_palate_velum_pharynx", which TongueModel::walls also holds for contact).
    std::vector<Eigen::Vector2d> upper_wall_m;
    Eigen::Vector2d lower_incisor_tip_m = Eigen::Vector2d::Zero();  // end of the wall "lower_incisor_floor"
};

}  // namespace glossa::biomech
