#pragma once
//! \file read_uv_obj.h
//! \brief Reading an integer-grid map that another program wrote: a triangle OBJ with per-corner
//! texture coordinates (`f v/vt` or `f v/vt/vn`) in grid units, as MIQ implementations write them
//! (formats/README.md, "Parametrization from another program").
//!
//! The (u,v) of corner k of face f is the `vt` its `f` line names; two sides of a seam simply name
//! different `vt`. The flipped flags come from the sign of each triangle's (u,v) area (there is no
//! cross field to compare with); seam flags mark the edges whose two sides disagree in (u,v), and
//! the boundary. `vn`, `o`, `g`, `s`, `usemtl`, `mtllib` and unknown keywords are ignored; OBJ's
//! negative (relative) indices are accepted.

#include <string>

#include "lq/mesh/mesh_types.h"
#include "lq/mesh/parametrization.h"

namespace lq::formats {

//! \brief A triangle mesh with its integer-grid map.
struct UvObj {
  TriMesh mesh;            //!< vertex i and face f are the file's i-th `v` and f-th `f` (0-based)
  Parametrization param;   //!< corner_uv in the mesh's halfedge order (parametrization.h)
  std::size_t texture_coordinates = 0;  //!< `vt` lines in the file
};

//! \brief Read an OBJ with per-corner texture coordinates.
//! \param[in] path the file.
//! \throw IoError(Read, path) if it cannot be read.
//! \throw InputError naming the line: a syntax error, a face that is not a triangle, a corner
//!   without a texture coordinate, a `v` or `vt` index out of range, a non-finite number, no faces;
//!   or a non-manifold / inconsistently oriented triangle soup (mesh_from_soup).
UvObj read_uv_obj(const std::string& path);

}  // namespace lq::formats
