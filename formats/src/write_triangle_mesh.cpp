#include "lq/formats/write_triangle_mesh.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "lq/formats/ply_data.h"
#include "lq/formats/write_polygon_mesh.h"
#include "lq/util/errors.h"

namespace lq::formats {

MeshFormat mesh_format_for(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  throw InputError(path + ": output must end in .obj or .ply");
}

std::string triangle_mesh_bytes(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, MeshFormat format, bool ascii,
                       const std::string& header_comment) {
  switch (format) {
    case MeshFormat::Obj: {
      // The same writer as lq-extract's quad meshes.
      QuadMesh mesh;
      mesh.vertices = V;
      mesh.faces.resize(size_t(F.rows()));
      for (Eigen::Index f = 0; f < F.rows(); ++f) mesh.faces[size_t(f)] = {F(f, 0), F(f, 1), F(f, 2)};
      return obj_bytes(mesh, header_comment);
    }
    case MeshFormat::Ply: {
      PlyData ply;
      ply.comments.push_back(header_comment);
      PlyElement vertex{"vertex", size_t(V.rows()), {}};
      for (int k = 0; k < 3; ++k)
        vertex.properties.push_back({std::string(1, "xyz"[k]), PlyType::Float64, false,
                                     PlyType::UInt8, V.col(k)});
      PlyElement face{"face", size_t(F.rows()), {}};
      face.properties.push_back(
          {"vertex_indices", PlyType::Int32, true, PlyType::UInt8, F.cast<double>()});
      ply.elements = {vertex, face};
      return serialize_ply(ply, ascii);
    }
  }
  return {};
}

}  // namespace lq::formats
