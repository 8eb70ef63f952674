#pragma once
// What every typed stage reader shares: read_stage with the stage's schema, decode, keep the
// source (sidecar, path, hash) beside the decoded data.
#include <string>
#include <utility>

#include "lq/formats/stage_io.h"
#include "lq/formats/stage_properties.h"

namespace lq::formats {

template <class Stage, class Decode>
Stage read_typed_stage(const std::string& ply_path, const StageSchema& schema, Decode decode, const WarningSink& warn) {
  LoadedStage source = read_stage(ply_path, schema.name, schema.major, warn);
  Stage out = decode(source.file);
  out.source = std::move(source);
  return out;
}

// The optional per-face sizing field S(f); empty when the file has none.
inline Eigen::VectorXd optional_sizing(const StageFile& file) {
  if (!file.has(Element::Face, property::sizing)) return {};
  return file.columns(Element::Face, {property::sizing}).col(0);
}

}  // namespace lq::formats
