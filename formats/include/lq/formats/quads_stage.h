#pragma once
//! \file quads_stage.h
//! \brief The codec of lq-extract's outputs (`lq.quads/1`): NAME.quads.obj, NAME.quads.ply (the
//! same polygon mesh) and the NAME.quads.json sidecar.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lq/mesh/quad_mesh.h"

namespace lq::formats {

//! \brief The .ply and .json paths beside a NAME.quads.obj.
struct QuadsPaths {
  std::string obj, ply, json;
};
//! \brief \throw InputError unless `obj_path` ends in .obj.
QuadsPaths quads_paths(const std::string& obj_path);

//! \brief Record both outputs' hashes and the warnings in `sidecar` and write the sidecar, the
//! .ply and the .obj atomically, in that order (the .obj, the make target, last).
//! \param[in] obj_comment the OBJ's header comment. \throw IoError(Write).
void write_quads_stage(const std::string& obj_path, const QuadMesh& quads, nlohmann::json sidecar, bool ascii,
                       const std::string& obj_comment, const std::vector<std::string>& warnings = {});

}  // namespace lq::formats
