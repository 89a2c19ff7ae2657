// The per-vertex gradient of a piecewise-linear function as one sparse linear
// operator (SPEC 1.4). For a vertex v with tangent frame (u_v, w_v):
//
//   ∇g_v = Σ_{T ∋ v} ŵ_T · R_{T→v} ∇g_T,     ∇g_T = Σ_{i∈T} g_i (N_T × e_i) / (2 A_T)
//
// with e_i the edge opposite corner i (counter-clockwise), R_{T→v} the rotation
// about N_T × n_v taking the face plane onto the vertex tangent plane, and ŵ_T
// the mixed Voronoi area of v's corner in T normalised over v's faces. Every
// factor is geometric, so the whole sum is precomputed once per mesh into
//
//   (∇g_v · u_v, ∇g_v · w_v) = Σ_j (cu_vj, cw_vj) g_j
//
// and a frame's work is a sparse matrix–vector product over arrays.
#pragma once
#include <cstddef>
#include <vector>

namespace photic {

struct VertexGradientOperator {
  // CSR rows, one per vertex: entries rowStart[v] .. rowStart[v+1].
  std::vector<int> rowStart;
  std::vector<int> column;
  // (cu, cw) interleaved: coefficient[2*k], coefficient[2*k+1]. Double
  // precision keeps the operator exact for linear functions; single precision
  // was measured to save only ~5 % of a frame.
  std::vector<double> coefficient;

  std::size_t rows() const { return rowStart.empty() ? 0 : rowStart.size() - 1; }

  // Gradient components of g (one value per vertex) at vertex v.
  void applyAt(const double* g, int v, double& gu, double& gw) const {
    double su = 0, sw = 0;
    const int end = rowStart[v + 1];
    for (int k = rowStart[v]; k < end; ++k) {
      const double gj = g[column[k]];
      su += coefficient[2 * k] * gj;
      sw += coefficient[2 * k + 1] * gj;
    }
    gu = su;
    gw = sw;
  }
};

}  // namespace photic
