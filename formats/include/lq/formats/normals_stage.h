#pragma once
//! \file normals_stage.h
//! \brief The codec of `lq.normals/1` (lq-normals' output, paper §3): the input mesh with the
//! filtered unit normal n̂(f) per face and, optionally, the sizing field S(f).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "lq/formats/stage_io.h"
#include "lq/mesh/mesh_types.h"

namespace lq::formats {

//! \brief A normals stage in the core's terms.
struct NormalsStage {
  TriMesh mesh;
  Eigen::MatrixX3d normals;  //!< #F by 3, unit
  Eigen::VectorXd sizing;    //!< #F target edge lengths (model units); empty without a sizing field
  LoadedStage source;        //!< the file as read (sidecar, path, hash); empty when built in memory
};

//! \brief The stage file of `mesh` with its filtered normals and (when non-empty) sizing field.
StageFile normals_stage_file(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const Eigen::VectorXd& sizing);

//! \brief Decode a normals stage file. \throw InputError if a property is missing, the mesh is
//! not a manifold triangle mesh, or a normal is not a unit vector (naming the face).
NormalsStage normals_stage(const StageFile& file);

//! \brief read_stage (schema lq.normals/1) and normals_stage.
NormalsStage read_normals_stage(const std::string& ply_path, const WarningSink& warn = {});

}  // namespace lq::formats
