#include "lq/formats/normals_stage.h"

#include <cmath>

#include "lq/formats/stage_properties.h"
#include "typed_stage.h"
#include "lq/util/errors.h"

namespace lq::formats {

StageFile normals_stage_file(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const Eigen::VectorXd& sizing) {
  StageFile file(kNormalsSchema.text(), mesh);
  file.add_columns(Element::Face, property::normal, normals, PlyType::Float64);
  if (sizing.size()) file.add_columns(Element::Face, {property::sizing}, sizing, PlyType::Float64);
  return file;
}

NormalsStage normals_stage(const StageFile& file) {
  NormalsStage out;
  out.mesh = stage_mesh(file);
  out.normals = file.columns(Element::Face, property::normal);
  for (Eigen::Index f = 0; f < out.normals.rows(); ++f)
    if (!(std::abs(out.normals.row(f).norm() - 1) < 1e-6))
      throw InputError("face " + std::to_string(f) + ": filtered normal is not a unit vector");
  out.sizing = optional_sizing(file);
  return out;
}

NormalsStage read_normals_stage(const std::string& ply_path, const WarningSink& warn) {
  return read_typed_stage<NormalsStage>(ply_path, kNormalsSchema, normals_stage, warn);
}

}  // namespace lq::formats
