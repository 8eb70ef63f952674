#pragma once
// lq-extract's input: a param stage file (lq.param/1) or an OBJ with per-corner texture
// coordinates in grid units written by another program (formats/read_uv_obj.h).
#include <string>

#include <nlohmann/json.hpp>

#include "lq/formats/stage_file.h"
#include "lq/mesh/mesh_types.h"
#include "lq/mesh/parametrization.h"
#include "lq/util/progress.h"

namespace lq {

struct LoadedParametrization {
  TriMesh mesh;
  Parametrization param;
  nlohmann::json upstream = nlohmann::json::object();  //!< the param sidecar's parameters ({} for an OBJ)
  double s = 0.0;  //!< model length of one grid unit; 0: unknown (estimated by the extraction)
  Eigen::VectorXd sizing;  //!< S(f), the param stage's lq_sizing (model units); empty without a sizing field
};

//! \brief True if the input is read as an OBJ with texture coordinates (by extension, any case).
bool is_uv_obj(const std::string& path);

//! \brief Read either kind of input. \param[in] grid_unit the --grid-unit value (0: not given),
//! which overrides the param sidecar's target_edge_length.
LoadedParametrization load_parametrization(const std::string& path, double grid_unit, const WarningSink& warn);

}  // namespace lq
