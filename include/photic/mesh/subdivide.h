// Loop subdivision (Loop 1987), used to make the dense benchmark meshes
// (bunny_s1 ~278K faces, bunny_s2 ~1.1M faces) from the bundled bunny.
#pragma once
#include "photic/mesh/TriMesh.h"

namespace photic {

// One or more rounds of Loop subdivision; each round multiplies the face count by 4.
// Boundary edges use the standard boundary rules (cubic B-spline along the boundary).
TriMesh loopSubdivide(const TriMesh& mesh, int rounds = 1);

}  // namespace photic
