// read_polygon_soup(): load the file, pick the parser (extension, else content), and
// read_mesh() = parse + validate.
#include "lq/formats/read_mesh.h"
#include "lq/formats/stage_io.h"

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "lq/util/errors.h"
#include "read_mesh_internal.h"

namespace lq::formats {

void PolygonSoup::add_face(const std::int64_t* idx, std::size_t n, std::uint32_t line) {
  face_indices.insert(face_indices.end(), idx, idx + n);
  face_offsets.push_back(face_indices.size());
  if (line) face_lines.push_back(line);
}

namespace detail {

MeshFormat format_from_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::Ply;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".stl") return MeshFormat::Stl;
  return MeshFormat::Unknown;
}

MeshFormat sniff_format(std::string_view d) {
  if (d.substr(0, 4) == "ply\n" || d.substr(0, 5) == "ply\r\n") return MeshFormat::Ply;
  std::size_t i = 0;
  while (i < d.size() && std::isspace(static_cast<unsigned char>(d[i]))) ++i;
  std::size_t e = i;
  while (e < d.size() && !std::isspace(static_cast<unsigned char>(d[e]))) ++e;
  const std::string_view first = d.substr(i, e - i);
  if (is_off_keyword(first)) return MeshFormat::Off;
  if (first == "solid") return MeshFormat::Stl;
  if (d.size() >= 84) {
    std::uint32_t n = 0;
    for (int k = 3; k >= 0; --k) n = (n << 8) | static_cast<unsigned char>(d[80 + k]);
    if (84 + 50ull * n == d.size()) return MeshFormat::Stl;
  }
  // OBJ: some line (within the first 64 KiB) starts with "v " or "f ".
  const std::string_view head = d.substr(0, 1 << 16);
  for (std::size_t p = 0; p < head.size();) {
    if (head.compare(p, 2, "v ") == 0 || head.compare(p, 2, "f ") == 0) return MeshFormat::Obj;
    p = head.find('\n', p);
    if (p == std::string_view::npos) break;
    ++p;
  }
  return MeshFormat::Unknown;
}

}  // namespace detail

namespace {


}  // namespace

PolygonSoup read_polygon_soup(const std::string& path) {
  using detail::MeshFormat;
  const std::string data = read_file(path);
  MeshFormat format = detail::format_from_extension(path);
  if (format == MeshFormat::Unknown) format = detail::sniff_format(data);
  switch (format) {
    case MeshFormat::Obj:
      return detail::parse_obj(data);
    case MeshFormat::Ply:
      return detail::parse_ply(data);
    case MeshFormat::Off:
      return detail::parse_off(data);
    case MeshFormat::Stl:
      return detail::parse_stl(data);
    case MeshFormat::Unknown:
      break;
  }
  throw InputError(
      "unknown mesh format: the extension is not .obj/.ply/.off/.stl and the content looks like none of "
      "them");
}

InputMesh read_mesh(const std::string& path, const ReadOptions& options, const WarningSink& warn) {
  return mesh_from_polygon_soup(read_polygon_soup(path), options, warn);
}

}  // namespace lq::formats
