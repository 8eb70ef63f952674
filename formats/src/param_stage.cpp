#include "lq/formats/param_stage.h"

#include "flag_column.h"
#include "lq/formats/stage_properties.h"
#include "typed_stage.h"
#include "lq/util/errors.h"

namespace lq::formats {
StageFile param_stage_file(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const Parametrization& param,
                           const Eigen::VectorXd& sizing) {
  StageFile file(kParamSchema.text(), mesh);
  file.add_columns(Element::Face, property::normal, normals, PlyType::Float64);
  file.add_list(Element::Face, property::corner_uv, param.corner_uv, PlyType::Float64);
  // Forwarded so that lq-extract can compare each quad edge with the length asked where it lies.
  if (sizing.size()) file.add_columns(Element::Face, {property::sizing}, sizing, PlyType::Float64);
  file.add_columns(Element::Face, {property::flipped}, flag_column(param.flipped, Eigen::Index(mesh.n_faces())), PlyType::UInt8);
  file.set_edges(edge_vertex_pairs(mesh));
  file.add_columns(Element::Edge, {property::seam}, flag_column(param.seam, Eigen::Index(mesh.n_edges())), PlyType::UInt8);
  return file;
}

ParamStage param_stage(const StageFile& file) {
  ParamStage out;
  out.mesh = stage_mesh(file);
  Parametrization& param = out.param;
  param.corner_uv = file.list(Element::Face, property::corner_uv, 6);
  if (!param.corner_uv.allFinite()) throw InputError("lq_corner_uv holds a non-finite value");
  param.flipped.assign(out.mesh.n_faces(), 0);
  if (file.has(Element::Face, property::flipped)) {
    const Eigen::VectorXd f = file.columns(Element::Face, {property::flipped});
    for (Eigen::Index i = 0; i < f.size(); ++i) param.flipped[i] = f[i] != 0;
  }
  param.seam.assign(out.mesh.n_edges(), 0);
  if (file.count(Element::Edge) > 0 && file.has(Element::Edge, property::seam)) {
    std::vector<char> reversed;
    const std::vector<int> edge = match_edges(out.mesh, file.edges(), reversed, "");
    const Eigen::VectorXd seam = file.columns(Element::Edge, {property::seam});
    for (size_t k = 0; k < edge.size(); ++k) param.seam[edge[k]] = seam[k] != 0;
  }
  out.sizing = optional_sizing(file);
  return out;
}

ParamStage read_param_stage(const std::string& ply_path, const WarningSink& warn) {
  return read_typed_stage<ParamStage>(ply_path, kParamSchema, param_stage, warn);
}

}  // namespace lq::formats
