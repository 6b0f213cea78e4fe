// TongueModel: the 2D tongue as glossa simulates it — mesh, tissue, muscles (macrofibres and
// element regions), boundary conditions and contact walls — and the speaker's anatomy around it
// (SpeakerAnatomy), read from the model file that biomech/data/make_tongue_model.py builds from the
// GIPSA-lab data (docs/tongue-model.md).
#pragma once
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "glossa/biomech/Material.h"
#include "glossa/biomech/Mesh.h"
#include "glossa/biomech/SpeakerAnatomy.h"

namespace glossa::biomech {

// A point of a macrofibre: a mesh node, a point embedded in an element (natural coordinates,
// moving with it), or a fixed anchor on a bone (styloid process, hyoid, mandible).
struct FiberPoint {
    enum class Kind { node, embedded, fixed };
    Kind kind = Kind::node;
    int node = -1;
    int element = -1;
    double xi = 0, eta = 0;
    Eigen::Vector2d fixed_m = Eigen::Vector2d::Zero();
};

struct Fiber {
    std::vector<FiberPoint> points;  // origin → insertion
};

struct Muscle {
    std::string name;
    double max_force_n = 0;     // the 3D model's maximal force (gipsa-tongue3d README)
    std::vector<int> elements;  // the region that stiffens when the muscle is active
    std::vector<Fiber> fibers;
};

struct Wall {
    std::string name;
    std::vector<Eigen::Vector2d> points_m;  // polyline
};

struct TongueModel {
    Mesh mesh;
    Material material;
    std::vector<int> fixed_nodes;  // attached to the mandible (jaw fixed)
    std::vector<int> hyoid_nodes;  // attached to the hyoid bone (on springs)
    std::vector<Muscle> muscles;
    std::vector<Wall> walls;                           // contact surfaces; the tract lies on their left
    double hyoid_stiffness_n_m = 400;                  // per hyoid node
    std::map<std::string, Eigen::Vector2d> landmarks;  // fixed anatomical points (incisor tip, glottis)
    std::vector<Wall> outlines;                        // vocal-tract outlines that are not contact surfaces
    SpeakerAnatomy anatomy;                            // what the area function needs, resolved from the above

    Eigen::Vector2d position(const FiberPoint& p, const std::vector<Eigen::Vector2d>& x) const;
    double fiberLength(const Fiber& f, const std::vector<Eigen::Vector2d>& x) const;
    const Muscle* muscle(const std::string& name) const;
};

// Reads a model file; any problem is an InputError at FILE:LINE.
TongueModel readTongueModel(const std::string& path);
// The same from the file's text (`path` for messages).
TongueModel parseTongueModel(const std::string& text, const std::string& path);

// The model shipped with glossa (biomech/data/tongue2d.json; installed: share/glossa/tongue2d.json,
// see glossa/DataFiles.h).
std::string defaultTongueModelPath();

}  // namespace glossa::biomech
