#pragma once
//! \file write_triangle_mesh.h
//! \brief Serializing a triangle mesh as OBJ or PLY (chosen by the output's extension), for
//! lq-smooth, whose output is an input mesh of the pipeline (not a stage file).

#include <string>

#include <Eigen/Core>

namespace lq::formats {

//! \brief The file format an output path asks for.
enum class MeshFormat { Obj, Ply };

//! \brief Format from the extension (.obj or .ply, any case).
//! \throw InputError naming the path for any other extension.
MeshFormat mesh_format_for(const std::string& path);

//! \brief The bytes of the mesh in `format`: OBJ (formats::obj_bytes: `v x y z` with 17
//! significant digits, `f a b c` 1-based) or PLY (binary little-endian unless `ascii`; double
//! x y z, list uchar int vertex_indices; no lq_schema comment: this is an input mesh, not a stage
//! file). Doubles round-trip exactly through both.
//! \param[in] V #V by 3 positions (model units); \param[in] F #F by 3 vertex indices.
std::string triangle_mesh_bytes(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, MeshFormat format, bool ascii,
                       const std::string& header_comment);

}  // namespace lq::formats
