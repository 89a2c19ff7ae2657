// The isosurface {x : v(x) = isovalue} of a sampled field as a triangle mesh
// whose vertices are shared between faces (the derivative stencils of the
// geometry stage need real connectivity), in world coordinates
// (docs/volumes.md, SPEC §1.7).
#pragma once
#include "photic/mesh/TriMesh.h"
#include "photic/volume/volume.h"

namespace photic {

struct IsosurfaceOptions {
  // Sample every step-th voxel along each axis (1: all); a coarser, faster
  // surface for large volumes.
  int step = 1;
  // Taubin λ|μ smoothing passes (λ = 0.5, μ = −0.53) after extraction; 0: none.
  // Removes the voxel staircase of thresholded data without shrinking.
  int smoothingIterations = 0;
};

// Marching tetrahedra: each grid cube split into six tetrahedra around its
// main diagonal (the same split in every cube, so neighbouring cubes' faces
// match), one vertex per grid edge the level crosses, placed by linear
// interpolation, so the surface is closed wherever it does not meet the
// volume's border and converges as O(h²) to the level set of a smooth field.
// Faces are counter-clockwise seen from the side of lower values: normals
// point from high values toward low (out of a CT bone, out of a head).
// An empty mesh where the level does not cross the data.
TriMesh isosurface(const Volume& volume, double isovalue, const IsosurfaceOptions& options = {});

// Taubin's λ|μ smoothing of a mesh's positions in place (faces unchanged).
void taubinSmooth(TriMesh& mesh, int iterations, double lambda = 0.5, double mu = -0.53);

}  // namespace photic
