// The tongue's free surface and EMA-like landmarks on it, from the rest mesh.
// Contour: the boundary path of the mesh from the root (most posterior boundary node) over the
// dorsum (the path through the highest node) to the tip (most anterior boundary node).
// Tract face: the nodes the vocal tract sees, lowest first — the boundary below the root that
// faces the pharynx (while each next node is at least 1 mm lower), then the contour root → tip.
// The area function reads the curve through them (SurfaceCurve.h), and contact acts on it.
// Landmarks, like EMA sensors glued on the mid-line: TT = the tip node; TB and TD = the contour
// nodes nearest 20 mm and 40 mm of arc length behind the tip; TR = the root node.
#pragma once
#include <array>
#include <map>
#include <vector>

#include "glossa/biomech/Mesh.h"

namespace glossa::biomech {

struct TongueSurface {
    std::vector<int> contour;        // node indices, root → tip
    std::vector<int> tract;          // node indices, posterior base (lowest first) → root → tip
    std::array<int, 4> landmarks{};  // TT, TB, TD, TR node indices
    static constexpr const char* kLandmarkNames[4] = {"TT", "TB", "TD", "TR"};
};

TongueSurface findTongueSurface(const Mesh& mesh);

// The mesh's boundary as adjacency: for every boundary node, its two neighbours along the
// boundary (edges that belong to one quadrilateral only).
std::map<int, std::vector<int>> boundaryNeighbours(const Mesh& mesh);

}  // namespace glossa::biomech
