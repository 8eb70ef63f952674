#include "relax_inputs.h"

#include <filesystem>
#include <fstream>

#include "lq/formats/sha256.h"
#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"
#include "lq/util/errors.h"

namespace lq::tools {
namespace fs = std::filesystem;
namespace {

// Polygons of a file as a QuadMesh, in file order; indices checked.
QuadMesh polygon_mesh(const formats::PolygonSoup& soup) {
  const size_t nv = soup.points.size();
  if (soup.n_faces() == 0) throw InputError("no faces");
  QuadMesh mesh;
  mesh.faces.resize(soup.n_faces());
  for (size_t f = 0; f < soup.n_faces(); ++f) {
    const size_t b = soup.face_offsets[f], e = soup.face_offsets[f + 1];
    if (e - b < 3) throw InputError("face " + std::to_string(f) + " has fewer than 3 vertices");
    for (size_t k = b; k < e; ++k) {
      const std::int64_t i = soup.face_indices[k];
      if (i < 0 || size_t(i) >= nv)
        throw InputError("face " + std::to_string(f) + " refers to vertex " + std::to_string(i + soup.index_base) +
                         " of " + std::to_string(nv));
      mesh.faces[f].push_back(int(i));
    }
  }
  mesh.vertices.resize(Eigen::Index(nv), 3);
  for (size_t v = 0; v < nv; ++v) {
    if (!soup.points[v].allFinite()) throw InputError("vertex " + std::to_string(v) + " has a non-finite coordinate");
    mesh.vertices.row(Eigen::Index(v)) = soup.points[v].transpose();
  }
  return mesh;
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw IoError(IoError::Kind::Read, path, "cannot open the sidecar");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw InputError("not a JSON sidecar");
  return j;
}

std::string schema_of(const nlohmann::json& j) { return j.value("schema", std::string()); }

// A path a sidecar recorded: as written if it exists (relative to the working directory, as
// the pipeline runs), else relative to the sidecar's own directory.
std::string resolve(const std::string& recorded, const std::string& sidecar) {
  const fs::path p(recorded);
  if (p.is_absolute() || fs::exists(p)) return recorded;
  const fs::path beside = fs::path(sidecar).parent_path() / p;
  return fs::exists(beside) ? beside.string() : recorded;
}

std::string first_input(const nlohmann::json& j, const std::string& sidecar) {
  const auto it = j.find("inputs");
  if (it == j.end() || !it->is_array() || it->empty() || !(*it)[0].is_object() || !(*it)[0].contains("path"))
    throw InputError("the sidecar records no input (give --input)");
  return resolve((*it)[0]["path"].get<std::string>(), sidecar);
}

// Follow inputs[0] from the quads' sidecar to the lq.normals sidecar, whose input is the mesh.
std::string input_mesh_from_chain(const nlohmann::json& quads_sidecar, const std::string& sidecar_path,
                                  std::string& current_file) {
  nlohmann::json j = quads_sidecar;
  std::string at = sidecar_path;
  for (int depth = 0; depth < 8; ++depth) {
    current_file = at;
    const std::string next = first_input(j, at);
    if (schema_of(j).rfind(std::string(formats::kNormalsSchema.name) + "/", 0) == 0) return next;
    const std::string next_sidecar = fs::path(next).replace_extension(".json").string();
    if (!fs::exists(next_sidecar))
      throw InputError("cannot follow the inputs to the input mesh: " + next_sidecar + " not found (give --input)");
    current_file = next_sidecar;
    j = read_json(next_sidecar);
    at = next_sidecar;
  }
  throw InputError("the chain of inputs does not reach an lq.normals sidecar (give --input)");
}

void check_recorded_hash(const nlohmann::json& sidecar, const std::string& path, std::vector<std::string>& warnings) {
  const std::string name = fs::path(path).filename().string();
  for (const auto& o : sidecar.value("outputs", nlohmann::json::array()))
    if (o.is_object() && o.value("path", std::string()) == name && o.contains("sha256") &&
        o["sha256"].get<std::string>() != formats::file_sha256(path))
      warnings.push_back(path + ": differs from the file its sidecar recorded (edited or replaced?)");
}

// The sizing field of the param stage the quads were extracted from (inputs[0] of their sidecar).
Eigen::VectorXd param_sizing(const nlohmann::json& quads_sidecar, const std::string& sidecar_path,
                             std::vector<std::string>& warnings, std::string& current_file) {
  const auto it = quads_sidecar.find("inputs");
  if (it == quads_sidecar.end() || !it->is_array() || it->empty() || !(*it)[0].is_object() ||
      !(*it)[0].contains("path"))
    return {};
  const std::string param = resolve((*it)[0]["path"].get<std::string>(), sidecar_path);
  if (fs::path(param).extension() != ".ply" || !fs::exists(param)) return {};
  current_file = param;
  const formats::LoadedStage stage =
      formats::read_stage(param, formats::kParamSchema.name, formats::kParamSchema.major, [&](const std::string& w) { warnings.push_back(param + ": " + w); });
  if (!stage.file.has(formats::Element::Face, formats::property::sizing)) return {};
  return stage.file.columns(formats::Element::Face, {formats::property::sizing}).col(0);
}

}  // namespace

RelaxInputs read_relax_inputs(const std::string& quads_path, const std::string& input_override,
                              std::string& current_file) {
  RelaxInputs in;
  current_file = quads_path;
  const std::string ext = fs::path(quads_path).extension().string();
  if (ext != ".obj" && ext != ".ply") throw InputError("the quad mesh must be NAME.quads.obj or NAME.quads.ply");
  const std::string sidecar_path = fs::path(quads_path).replace_extension(".json").string();
  if (!fs::exists(sidecar_path))
    throw InputError("its sidecar " + sidecar_path + " is missing (lq-relax takes s and the input mesh from it)");
  in.quads = polygon_mesh(formats::read_polygon_soup(quads_path));
  current_file = sidecar_path;
  in.sidecar = read_json(sidecar_path);
  if (schema_of(in.sidecar) != formats::kQuadsSchema.text())
    throw InputError("schema '" + schema_of(in.sidecar) + "' is not " + formats::kQuadsSchema.text() +
                     " (a sidecar of lq-extract)");
  in.parameters = in.sidecar.value("parameters", nlohmann::json::object());
  const auto s = in.parameters.find("target_edge_length");
  if (s == in.parameters.end() || !s->is_number() || !(s->get<double>() > 0))
    throw InputError("parameters.target_edge_length missing or not positive");
  in.s = s->get<double>();
  if (in.parameters.contains("field") && in.parameters["field"].is_object())
    in.feature_angle_deg = in.parameters["field"].value("feature_angle_deg", in.feature_angle_deg);
  check_recorded_hash(in.sidecar, quads_path, in.warnings);

  in.mesh_path = input_override.empty() ? input_mesh_from_chain(in.sidecar, sidecar_path, current_file) : input_override;
  current_file = in.mesh_path;
  // Read as lq-normals did, so that the surface is the one the quads were made on; its
  // warnings were already reported by lq-normals.
  formats::ReadOptions read;
  read.reorient = in.parameters.value("reorient", true);
  read.merge_duplicate_vertices = in.parameters.value("merge_duplicate_vertices", false);
  read.repair_non_manifold = in.parameters.value("repair_non_manifold", false);
  in.mesh = formats::read_mesh(in.mesh_path, read);
  if (in.parameters.contains("sizing") && !in.parameters["sizing"].is_null()) {
    in.sizing = param_sizing(in.sidecar, sidecar_path, in.warnings, current_file);
    if (in.sizing.size() != 0 && in.sizing.size() != Eigen::Index(in.mesh.mesh.n_faces())) {
      in.warnings.push_back("the sizing field of the param stage has " + std::to_string(in.sizing.size()) +
                            " faces, the input mesh " + std::to_string(in.mesh.mesh.n_faces()) +
                            ": not used, the energy aims at the uniform s");
      in.sizing.resize(0);
    }
  }
  current_file.clear();
  return in;
}

}  // namespace lq::tools
