#pragma once
//! \file relax_inputs.h
//! \brief What lq-relax reads: the quad mesh, its lq.quads/1 sidecar (s, the feature angle, the
//! chain of stage files back to the input mesh) and the input triangle mesh.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lq/mesh/quad_mesh.h"
#include "lq/formats/read_mesh.h"

namespace lq::tools {

//! \brief Everything lq-relax works from.
struct RelaxInputs {
  QuadMesh quads;
  nlohmann::json sidecar;      //!< the quads' sidecar
  nlohmann::json parameters;   //!< its "parameters" (every upstream stage's, s included)
  std::string mesh_path;       //!< the input triangle mesh
  formats::InputMesh mesh;
  double s = 0;                //!< target edge length, model units
  double feature_angle_deg = 40;  //!< lq-field's --feature-angle as recorded
  //! S(f) per input face from the param stage's lq_sizing, when the quads came from one that
  //! carries it (empty otherwise).
  Eigen::VectorXd sizing;
  std::vector<std::string> warnings;
};

//! \brief Read the quads file (.obj or .ply), its sidecar NAME.quads.json (required, schema
//! lq.quads/1) and the input mesh: `input_override` if given, else the input that the sidecars
//! record, followed from NAME.quads.json through NAME.param/field/normals.json (a relative path is
//! tried from the working directory, then from the directory of the sidecar that names it).
//! The sizing field is read from the param stage file that NAME.quads.json names first, when it is
//! an lq.param/1 .ply with `lq_sizing` on as many faces as the input mesh has.
//! \param[out] current_file set to the file being read, for error messages.
//! \throw IoError, InputError naming the file (exit 3).
RelaxInputs read_relax_inputs(const std::string& quads_path, const std::string& input_override,
                              std::string& current_file);

}  // namespace lq::tools
