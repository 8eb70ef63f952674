#include "lq/formats/normals_stage.h"

#include <cmath>

#include "lq/formats/stage_properties.h"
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
  if (file.has(Element::Face, property::sizing)) out.sizing = file.columns(Element::Face, {property::sizing}).col(0);
  return out;
}

NormalsStage read_normals_stage(const std::string& ply_path, const WarningSink& warn) {
  LoadedStage source = read_stage(ply_path, kNormalsSchema.name, kNormalsSchema.major, warn);
  NormalsStage out = normals_stage(source.file);
  out.source = std::move(source);
  return out;
}

}  // namespace lq::formats
