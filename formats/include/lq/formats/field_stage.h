#pragma once
//! \file field_stage.h
//! \brief The codec of `lq.field/1` (lq-field's output, paper §4): the normals stage's data plus
//! the cross w₀ per face, the alignment flags, the singularity index per vertex, and per edge
//! (keyed by vertex pair) the raw period jump and the feature flag.

#include <string>

#include <Eigen/Core>

#include "lq/field/cross_field.h"
#include "lq/formats/stage_io.h"
#include "lq/mesh/mesh_types.h"

namespace lq::formats {

//! \brief A field stage in the core's terms.
struct FieldStage {
  TriMesh mesh;
  //! The field with `reference` = w₀ and θ = 0, normals as the file holds them, period jumps
  //! in OpenMesh edge order relative to halfedge 0.
  CrossField field;
  Eigen::VectorXd sizing;  //!< #F, S(f) forwarded from the normals stage; empty without one
  LoadedStage source;      //!< the file as read
};

//! \brief The stage file of a cross field. `normals` are written as given (the normals stage's
//! values, forwarded unchanged), the cross as field.direction().
//! \throw SolverError if a period jump does not fit the file's int8.
StageFile field_stage_file(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const Eigen::VectorXd& sizing,
                           const CrossField& field);

//! \brief Decode a field stage file. \throw InputError if a property is missing, a cross is not
//! a unit vector in its face's filtered tangent plane, or the edge element is not the mesh's edges.
FieldStage field_stage(const StageFile& file);

//! \brief read_stage (schema lq.field/1) and field_stage.
FieldStage read_field_stage(const std::string& ply_path, const WarningSink& warn = {});

}  // namespace lq::formats
