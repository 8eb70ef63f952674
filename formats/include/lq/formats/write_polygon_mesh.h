#pragma once
//! \file write_polygon_mesh.h
//! \brief Serializing polygon meshes (the quad meshes of lq-extract) as OBJ and PLY.

#include <string>

#include "lq/mesh/quad_mesh.h"

namespace lq::formats {

//! \brief OBJ text: a comment line, `v x y z` (17 significant digits), `f a b c d` (1-based).
std::string obj_bytes(const QuadMesh& mesh, const std::string& comment);
//! \brief PLY bytes: double x y z, `list uchar int vertex_indices`, `comment lq_schema <schema>`.
//! \throw InputError if a face has more than 255 vertices (the list length is a uchar).
std::string polygon_ply_bytes(const QuadMesh& mesh, const std::string& schema, bool ascii);

}  // namespace lq::formats
