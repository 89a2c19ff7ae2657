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
  // surface for large volumes. The last sample of each axis is always kept,
  // so a partial last cell is marched too (narrower) and the surface still
  // reaches the volume's border.
  int step = 1;
  // Taubin λ|μ smoothing passes (λ = 0.5, μ = −0.53) after extraction; 0: none.
  // Removes the voxel staircase of thresholded data without shrinking.
  int smoothingIterations = 0;
};

// Marching cubes with the cube polygons derived face by face: a sample counts
// as inside when its value is ≥ isovalue; the level crosses each grid edge
// whose ends differ, at one vertex per crossed edge shared by every cube
// round that edge, placed by linear interpolation along the edge (kept 10⁻³
// of the edge away from its ends, so a sample on the level gives no
// zero-area face) and mapped through Volume::worldPosition. A face whose two
// inside samples are diagonal is split by the asymptotic decider of its
// bilinear interpolant, which reads only that face, so neighbouring cubes
// agree and the surface is closed wherever it does not meet the volume's
// border (or a cube with a NaN or infinite sample, which is skipped); each
// cube's polygons are split into the triangles whose worst is best shaped,
// except a polygon that runs through both segments of one ambiguous face,
// fanned round an added vertex at its centroid (a diagonal there could be the
// neighbour's too and give an edge of four faces).
// It converges as O(h²) to the level set of a smooth field. Faces are
// counter-clockwise seen from the side of lower values: normals point from
// high values toward low (out of a CT bone, out of a head). The same mesh,
// vertex and face order included, for any thread count. An empty mesh where
// the level does not cross the data or a dimension is under 2 samples.
// Throws ParameterError for step < 1, smoothingIterations < 0, or values
// whose count is not the dimensions' product.
TriMesh isosurface(const Volume& volume, double isovalue, const IsosurfaceOptions& options = {});

// Taubin's λ|μ smoothing of a mesh's positions in place (faces unchanged):
// per iteration one umbrella (uniform Laplacian) step by λ, one by μ.
// Vertices on a boundary edge (one face) stay fixed.
void taubinSmooth(TriMesh& mesh, int iterations, double lambda = 0.5, double mu = -0.53);

}  // namespace photic
