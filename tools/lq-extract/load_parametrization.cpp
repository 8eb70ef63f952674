#include "load_parametrization.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "lq/formats/read_uv_obj.h"
#include "lq/formats/param_stage.h"
#include "lq/util/errors.h"

namespace lq {

bool is_uv_obj(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".obj";
}

namespace {

LoadedParametrization load_stage(const std::string& input, const WarningSink& warn) {
  formats::ParamStage in = formats::read_param_stage(input, warn);
  LoadedParametrization out;
  out.mesh = std::move(in.mesh);
  out.param = std::move(in.param);
  out.sizing = std::move(in.sizing);
  out.upstream = in.source.parameters();
  out.s = out.upstream.value("target_edge_length", 0.0);
  return out;
}

}  // namespace

LoadedParametrization load_parametrization(const std::string& path, double grid_unit, const WarningSink& warn) {
  LoadedParametrization out;
  if (is_uv_obj(path)) {
    formats::UvObj obj = formats::read_uv_obj(path);
    out.mesh = std::move(obj.mesh);
    out.param = std::move(obj.param);
  } else {
    out = load_stage(path, warn);
  }
  if (grid_unit > 0) out.s = grid_unit;
  return out;
}

}  // namespace lq
