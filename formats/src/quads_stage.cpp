#include "lq/formats/quads_stage.h"

#include <filesystem>

#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"
#include "lq/formats/write_polygon_mesh.h"
#include "lq/util/errors.h"

namespace lq::formats {

QuadsPaths quads_paths(const std::string& obj_path) {
  namespace fs = std::filesystem;
  if (fs::path(obj_path).extension() != ".obj") throw InputError("--output must end in .obj (e.g. NAME.quads.obj)");
  return {obj_path, fs::path(obj_path).replace_extension(".ply").string(),
          fs::path(obj_path).replace_extension(".json").string()};
}

void write_quads_stage(const std::string& obj_path, const QuadMesh& quads, nlohmann::json sidecar, bool ascii,
                       const std::string& obj_comment, const std::vector<std::string>& warnings) {
  const QuadsPaths paths = quads_paths(obj_path);
  const std::string ply = polygon_ply_bytes(quads, kQuadsSchema.text(), ascii);
  const std::string obj = obj_bytes(quads, obj_comment);
  write_stage_outputs(paths.json, std::move(sidecar), {{paths.obj, obj}, {paths.ply, ply}}, warnings);
}

}  // namespace lq::formats
