#pragma once
//! \file vertex_roles.h
//! \brief Which quad vertices move on the surface, which along a curve, which stay put.

#include <vector>

#include "lq/mesh/quad_mesh.h"
#include "lq/mesh/mesh_types.h"
#include "lq/relax/feature_curves.h"
#include "lq/relax/input_surface.h"

namespace lq::relax {

enum class VertexRole { Surface, Curve, Fixed };

//! \brief The role of every quad vertex, and for curve vertices their curve and segment.
struct VertexRoles {
  std::vector<VertexRole> role;
  std::vector<int> curve, segment;
};

//! \brief Classify the vertices of `quads`, given each vertex's closest input point `feet`
//! (InputSurface::closest). A vertex is on a curve (or at a corner) when it lies within
//! `tolerance` (model units) of it. Quad mesh boundary vertices must be on an input boundary
//! curve to move; vertices of non-quad faces and isolated vertices stay put.
VertexRoles classify_vertices(const QuadMesh& quads, const TriMesh& input, const std::vector<SurfacePoint>& feet,
                              const FeatureCurves& curves, double tolerance);

}  // namespace lq::relax
