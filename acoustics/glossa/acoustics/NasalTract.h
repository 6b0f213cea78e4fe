// NasalTract: the nasal cavity, from the velopharyngeal port to the nostrils, that both acoustic
// models (AreaFunction_to_TransferFunction, KellyLochbaumTract) attach to the vocal tract as a
// side branch where AreaFunction::nasal_port_position_m says, whenever the port is open.
//  - Geometry: an MRI area function, built into the library from acoustics/data/
//    nasal_tract_dang1994.csv (Dang, Honda & Suzuki 1994, subject 1: 19 × 0.6 cm = 11.4 cm; the
//    file says where the numbers come from). Its first section is the port: each frame's port
//    area replaces it (withPort), 0 disconnecting the branch exactly. The data's own 1.63 cm² is
//    the port of quiet breathing, the velum lowered.
//  - Losses: the oral tract's laws — viscous and thermal boundary layers, yielding walls — over
//    the cavity's wetted wall. That wall is far larger than a circle's: the septum and the
//    turbinates fold the cavity into narrow slits lined with thick mucosa (Dang et al. 1994). Each
//    section's perimeter is the circle's, 2√(πA), times perimeter_factor, chosen so that the wall
//    totals the mucosal surface of the nasal cavities, ≈ 160 cm² (Gizurarson 2012, Curr. Drug
//    Deliv. 9:566, "about 160 cm²"; 150–180 cm² in other reviews): 160 / 59.6 cm² (the shipped
//    sections as circles) = 2.69. The nasopharynx's wall is not counted in the 160 cm², so the
//    losses are if anything too small. The walls yield like the oral tract's (Maeda's soft-tissue
//    constants); the bone behind the nasal mucosa, which would stiffen them, is not modelled.
//  - Radiation at the nostrils: Flanagan's piston load of the last section's area, like the lips';
//    the sound radiated is the lips' and the nostrils' volume velocity summed.
//  - Not modelled: the paranasal sinuses (side cavities that add pole–zero pairs; Dang et al.
//    1994) and the asymmetry of the two passages (one tube carries both).
#pragma once
#include "glossa/acoustics/AreaFunction.h"

namespace glossa::acoustics {

// The mucosal surface of the two nasal cavities (Gizurarson 2012), m².
inline constexpr double kNasalMucosaArea_m2 = 160e-4;

struct NasalTract {
    AreaFunction cavity;            // port → nostrils (the port fields are unused)
    double perimeter_factor = 1.0;  // wetted perimeter / 2√(πA), every section
    // Whether the nose's walls yield (with TractAcoustics::yielding_walls and its constants);
    // false: the mucosa taken as rigid on its bone (viscous and thermal losses stay).
    bool yielding_walls = true;

    // The shipped nasal tract (Dang, Honda & Suzuki 1994, subject 1) with the perimeter factor
    // that gives it kNasalMucosaArea_m2 of wall.
    static NasalTract dang1994();

    double length_m() const { return cavity.totalLength_m(); }
    // The cavity with its first section (the port) at the given area.
    AreaFunction withPort(double port_area_m2) const;
    // Throws std::invalid_argument naming what is out of range.
    void validate() const;
};

}  // namespace glossa::acoustics
