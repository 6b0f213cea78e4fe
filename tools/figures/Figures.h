// Figures: glossa's drawings, each an SVG document (SvgPlot) in mm, s, Hz, cm² — built from the
// value types the stages already produce and from the files glossa writes, so that `glossa
// render --svg/--html` and `glossa plot` draw the same things the same way.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "PngImage.h"
#include "SvgPlot.h"
#include "glossa/acoustics/AreaFunction.h"
#include "glossa/acoustics/FormantTrack.h"
#include "glossa/acoustics/Sound_to_Spectrogram.h"
#include "glossa/biomech/TongueModel.h"
#include "glossa/biomech/TongueSimulation.h"
#include "glossa/biomech/TongueSurface.h"

namespace glossa::tools {

// The fixed mid-sagittal outlines around the tongue (mm): the model's contact walls (incisor,
// palate, velum, pharynx; lower incisor and floor of the mouth), its other outlines
// (laryngopharynx, larynx) and the lip tube at rest ahead of the incisors.
struct TractWall {
    std::string name;
    Points points_mm;
};
std::vector<TractWall> tractWalls(const biomech::TongueModel& model);

struct Interval {
    double start_s = 0, end_s = 0;
    std::string label;
};

// The tongue's upper surface (root → tip, mm) at every frame, with the segments and where the
// landmarks TT, TB, TD, TR lie on the surface.
struct SurfaceMotion {
    std::vector<double> time_s;
    std::vector<Points> surface_mm;
    std::vector<Interval> segments;
    std::array<int, 4> landmark_points{};  // indices into each surface, biomech::TongueSurface order
};
SurfaceMotion surfaceMotion(const std::vector<biomech::TongueFrame>& frames, const biomech::TongueSurface& surf,
                            std::vector<Interval> segments);
// From a `--contours` CSV (time_s,point,x_mm,y_mm) and the model whose surface it samples.
SurfaceMotion readSurfaceMotion(const std::string& contours_csv, const biomech::TongueSurface& surf,
                                std::vector<Interval> segments);
// The intervals of a TextGrid's first interval tier.
std::vector<Interval> readIntervals(const std::string& textgrid);
// Each non-silent segment with its kinematic target: the frame within it where the tongue surface
// moves slowest (the frame nearest its midpoint if none is slower), the instant its contour is drawn at.
struct TargetFrame {
    size_t segment = 0, frame = 0;
};
std::vector<TargetFrame> targetFrames(const SurfaceMotion& m);

// Walls, the contour at each segment's target instant (labelled), the landmarks' trajectories
// over the utterance, axes in mm, a 10-mm scale bar and a legend.
std::string tractFigureSvg(const std::vector<TractWall>& walls, const SurfaceMotion& m, const std::string& title);
// Two such panels side by side on the same scale (e.g. normal and fast rate).
std::string compareFigureSvg(const std::vector<TractWall>& walls, const SurfaceMotion& a, const std::string& title_a,
                             const SurfaceMotion& b, const std::string& title_b);
// The model at rest: mesh, muscle fibres, fixed and hyoid nodes, walls, the area-function grid.
std::string modelFigureSvg(const biomech::TongueModel& model);

// Praat's spectrogram painting: dB re the loudest cell, +6 dB/octave above 1 kHz
// (pre-emphasis), the top `dynamic_range_db` from white to black. Rows: top = highest band.
Image spectrogramImage(const acoustics::Spectrogram& sg, double dynamic_range_db = 50, double preemphasis_db_oct = 6);
// Spectrogram 0–5 kHz with the formant track's dots over it and, when given, the segments below.
std::string spectrogramFigureSvg(const acoustics::Spectrogram& sg, const acoustics::FormantTrack* formants,
                                 const std::vector<Interval>& segments, const std::string& title);
// The area function over time: time × distance from the glottis, area as colour (cm²).
std::string areaFigureSvg(const acoustics::AreaFunctionSequence& seq, const std::string& title);
// Landmark tracks `time_s,<NAME>_x_mm,<NAME>_y_mm,…` (other columns ignored): paths and speeds.
std::string motionFigureSvg(const std::string& motion_csv, const std::string& title);

// The colour of an area between 0 and max (a perceptually ordered ramp, dark → light).
std::array<uint8_t, 3> areaColour(double fraction);

}  // namespace glossa::tools
