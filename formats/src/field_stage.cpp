#include "lq/formats/field_stage.h"

#include <cmath>

#include "flag_column.h"
#include "lq/formats/stage_properties.h"
#include "typed_stage.h"
#include "lq/util/errors.h"

namespace lq::formats {
namespace {

// Per-edge values of the file in OpenMesh edge order; `reversed[k]` tells whether file row k
// names its edge against halfedge 0.
struct EdgeRows {
  std::vector<int> edge;
  std::vector<char> reversed;
};

EdgeRows edge_rows(const StageFile& file, const TriMesh& mesh) {
  const Eigen::MatrixX2i pairs = file.edges();
  if (pairs.rows() != Eigen::Index(mesh.n_edges()))
    throw InputError("edge element has " + std::to_string(pairs.rows()) + " edges, the mesh has " +
                     std::to_string(mesh.n_edges()));
  EdgeRows rows;
  rows.edge = match_edges(mesh, pairs, rows.reversed, "");
  return rows;
}

}  // namespace

StageFile field_stage_file(const TriMesh& mesh, const Eigen::MatrixX3d& normals, const Eigen::VectorXd& sizing,
                           const CrossField& field) {
  StageFile file(kFieldSchema.text(), mesh);
  file.add_columns(Element::Face, property::normal, normals, PlyType::Float64);
  if (sizing.size()) file.add_columns(Element::Face, {property::sizing}, sizing, PlyType::Float64);
  file.add_columns(Element::Face, property::cross, field.direction(), PlyType::Float64);
  file.add_columns(Element::Face, {property::constrained}, flag_column(field.constrained, Eigen::Index(mesh.n_faces())),
                   PlyType::UInt8);
  Eigen::VectorXd index = Eigen::VectorXd::Zero(mesh.n_vertices());
  for (const Singularity& s : field.singularities) index[s.vertex] = s.quarters;
  file.add_columns(Element::Vertex, {property::index}, index, PlyType::Int8);
  file.set_edges(edge_vertex_pairs(mesh));
  Eigen::VectorXd jumps(mesh.n_edges());
  // Raw jumps, not reduced mod 4: the index formula (§4.5) sums them.
  for (Eigen::Index e = 0; e < jumps.size(); ++e) {
    if (std::abs(field.period_jump[e]) > 127) throw SolverError("period jump out of range on edge " + std::to_string(e));
    jumps[e] = field.period_jump[e];
  }
  file.add_columns(Element::Edge, {property::period_jump}, jumps, PlyType::Int8);
  file.add_columns(Element::Edge, {property::feature}, flag_column(field.feature_edge, Eigen::Index(mesh.n_edges())),
                   PlyType::UInt8);
  return file;
}

FieldStage field_stage(const StageFile& file) {
  FieldStage out;
  out.mesh = stage_mesh(file);
  const TriMesh& mesh = out.mesh;
  CrossField& field = out.field;
  field.normals = file.columns(Element::Face, property::normal);
  field.reference = file.columns(Element::Face, property::cross);
  field.theta = Eigen::VectorXd::Zero(mesh.n_faces());
  for (Eigen::Index f = 0; f < field.reference.rows(); ++f) {
    const Eigen::Vector3d w = field.reference.row(f), n = field.normals.row(f);
    if (!(std::abs(w.norm() - 1) < 1e-6 && std::abs(w.dot(n)) < 1e-6))
      throw InputError("face " + std::to_string(f) + ": the cross is not a unit vector in the filtered tangent plane");
  }
  const EdgeRows rows = edge_rows(file, mesh);
  const Eigen::VectorXd jumps = file.columns(Element::Edge, {property::period_jump});
  field.period_jump.assign(mesh.n_edges(), 0);
  for (size_t k = 0; k < rows.edge.size(); ++k)
    field.period_jump[rows.edge[k]] = rows.reversed[k] ? -int(jumps[k]) : int(jumps[k]);
  const Eigen::VectorXd index = file.columns(Element::Vertex, {property::index});
  for (Eigen::Index v = 0; v < index.size(); ++v)
    if (index[v] != 0) field.singularities.push_back({int(v), int(index[v])});
  if (file.has(Element::Edge, property::feature)) {
    const Eigen::VectorXd feature = file.columns(Element::Edge, {property::feature});
    field.feature_edge.assign(mesh.n_edges(), 0);
    for (size_t k = 0; k < rows.edge.size(); ++k) field.feature_edge[rows.edge[k]] = feature[k] != 0;
  }
  field.constrained.assign(mesh.n_faces(), 0);
  if (file.has(Element::Face, property::constrained)) {
    const Eigen::VectorXd c = file.columns(Element::Face, {property::constrained});
    for (Eigen::Index f = 0; f < c.size(); ++f) field.constrained[f] = c[f] != 0;
  }
  out.sizing = optional_sizing(file);
  return out;
}

FieldStage read_field_stage(const std::string& ply_path, const WarningSink& warn) {
  return read_typed_stage<FieldStage>(ply_path, kFieldSchema, field_stage, warn);
}

}  // namespace lq::formats
