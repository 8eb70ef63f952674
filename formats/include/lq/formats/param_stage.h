#pragma once
//! \file param_stage.h
//! \brief The codec of `lq.param/1` (lq-param's output, paper §5): the mesh, the filtered
//! normals, (u,v) per corner in grid units, the flipped flag per face, the seams per edge, and
//! the sizing field when there is one.

#include <string>

#include <Eigen/Core>

#include "lq/formats/stage_io.h"
#include "lq/mesh/mesh_types.h"
#include "lq/mesh/parametrization.h"

namespace lq::formats {

//! \brief A param stage in the core's terms.
struct ParamStage {
  TriMesh mesh;
  Parametrization param;
  Eigen::VectorXd sizing;  //!< #F, S(f) as lq-param used it; empty without a sizing field
  LoadedStage source;      //!< the file as read
};

//! \brief The stage file of a parametrization of `mesh`.
StageFile param_stage_file(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const Parametrization& param,
                           const Eigen::VectorXd& sizing);

//! \brief Decode a param stage file (lq_flipped and lq_seam default to 0 when absent).
//! \throw InputError if lq_corner_uv is missing or not finite, or an edge is not the mesh's.
ParamStage param_stage(const StageFile& file);

//! \brief read_stage (schema lq.param/1) and param_stage.
ParamStage read_param_stage(const std::string& ply_path, const WarningSink& warn = {});

}  // namespace lq::formats
