// Memory order of a mesh. Every per-frame pass walks vertex, edge and face
// arrays and gathers one-ring neighbours; when neighbours sit close in memory
// those gathers hit the cache. Scanned and subdivided meshes come in file
// order, so the loader renumbers them along a space-filling curve.
#pragma once
#include "photic/mesh/TriMesh.h"

namespace photic {

// Renumbers vertices in Morton (Z-curve) order of their positions, then sorts
// faces by their smallest new vertex index (ties keep file order). Corner
// order inside a face, and so orientation, is unchanged. Deterministic.
void reorderForLocality(TriMesh& mesh);

}  // namespace photic
