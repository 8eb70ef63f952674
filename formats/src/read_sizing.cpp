#include "lq/formats/read_sizing.h"

#include <cmath>
#include <sstream>

#include "data_lines.h"
#include "lq/formats/ply_data.h"
#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"
#include "lq/util/errors.h"

namespace lq::formats {
namespace {

Eigen::VectorXd per_face(const Eigen::VectorXd& values, const TriMesh& mesh, const std::string& where) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i]) || values[i] <= 0)
      throw InputError("sizing value " + std::to_string(values[i]) + " at " + where + " " + std::to_string(i) +
                       " is not a positive finite length");
  const auto nf = Eigen::Index(mesh.n_faces()), nv = Eigen::Index(mesh.n_vertices());
  if (values.size() == nf) return values;
  if (values.size() == nv) {
    Eigen::VectorXd S(nf);
    for (auto f : mesh.faces()) {
      double sum = 0;
      for (auto v : mesh.fv_range(f)) sum += values[v.idx()];
      S[f.idx()] = sum / 3;
    }
    return S;
  }
  throw InputError("sizing field has " + std::to_string(values.size()) + " values; the mesh has " +
                   std::to_string(nf) + " faces and " + std::to_string(nv) + " vertices");
}

}  // namespace

Eigen::VectorXd read_sizing(const std::string& path, const TriMesh& mesh) {
  const std::string bytes = read_file(path);
  if (bytes.rfind("ply", 0) == 0) {
    const PlyData ply = parse_ply(bytes, path);
    for (const char* element : {"face", "vertex"})
      if (const PlyElement* e = ply.find(element))
        for (const std::string& name : {property::sizing, std::string("sizing"), std::string("quality"),
                                        std::string("value")})
          if (const PlyProperty* p = e->find(name); p && !p->is_list)
            return per_face(p->values.col(0), mesh, std::string(element));
    throw InputError("no face or vertex property lq_sizing, sizing, quality or value");
  }
  std::vector<double> values;
  for_each_data_line(bytes, [&](int line_no, const std::string& line) {
    std::istringstream ls(line);
    double v;
    if (!(ls >> v)) throw InputError("line " + std::to_string(line_no) + ": not a number: '" + line + "'");
    values.push_back(v);
  });
  return per_face(Eigen::Map<Eigen::VectorXd>(values.data(), Eigen::Index(values.size())), mesh, "value");
}

}  // namespace lq::formats
