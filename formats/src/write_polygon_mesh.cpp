#include "lq/formats/write_polygon_mesh.h"

#include <cstdio>
#include <string>

#include "lq/formats/comment_text.h"
#include "lq/formats/ply_data.h"
#include "lq/util/errors.h"

namespace lq::formats {

namespace {

// PLY face lists count their vertices in a uchar (ASCII or binary alike).
void check_list_lengths(const QuadMesh& mesh) {
  for (size_t f = 0; f < mesh.faces.size(); ++f)
    if (mesh.faces[f].size() > 255)
      throw InputError("face " + std::to_string(f) + " has " + std::to_string(mesh.faces[f].size()) +
                       " vertices: a PLY face holds at most 255 (write OBJ instead)");
}

}  // namespace

std::string obj_bytes(const QuadMesh& mesh, const std::string& comment) {
  std::string out = "# " + comment_text(comment) + "\n";
  char buf[128];
  for (Eigen::Index v = 0; v < mesh.vertices.rows(); ++v) {
    std::snprintf(buf, sizeof(buf), "v %.17g %.17g %.17g\n", mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
    out += buf;
  }
  for (const auto& f : mesh.faces) {
    out += "f";
    for (int i : f) out += " " + std::to_string(i + 1);
    out += "\n";
  }
  return out;
}

std::string polygon_ply_bytes(const QuadMesh& mesh, const std::string& schema, bool ascii) {
  // PlyData lists have one length per property, so polygons of mixed sizes are written by hand
  // after a header PlyData would produce; the common all-quads case goes through PlyData.
  check_list_lengths(mesh);
  const size_t nv = size_t(mesh.vertices.rows());
  std::string header = std::string("ply\nformat ") + (ascii ? "ascii" : "binary_little_endian") +
                       " 1.0\ncomment lq_schema " + schema + "\nelement vertex " + std::to_string(nv) +
                       "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
                       std::to_string(mesh.faces.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  std::string out = header;
  if (ascii) {
    char buf[128];
    for (size_t v = 0; v < nv; ++v) {
      std::snprintf(buf, sizeof(buf), "%.17g %.17g %.17g\n", mesh.vertices(v, 0), mesh.vertices(v, 1), mesh.vertices(v, 2));
      out += buf;
    }
    for (const auto& f : mesh.faces) {
      out += std::to_string(f.size());
      for (int i : f) out += " " + std::to_string(i);
      out += "\n";
    }
    return out;
  }
  for (size_t v = 0; v < nv; ++v)
    for (int k = 0; k < 3; ++k) {
      const double x = mesh.vertices(v, k);
      out.append(reinterpret_cast<const char*>(&x), sizeof(x));
    }
  for (const auto& f : mesh.faces) {
    out += char(static_cast<unsigned char>(f.size()));
    for (int i : f) out.append(reinterpret_cast<const char*>(&i), sizeof(i));
  }
  return out;
}

}  // namespace lq::formats
