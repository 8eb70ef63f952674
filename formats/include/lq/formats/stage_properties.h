#pragma once
//! \file stage_properties.h
//! \brief The names of every stage file's schema and custom PLY properties, in one place:
//! formats/README.md specifies what each one means; the stage codecs (normals_stage.h,
//! field_stage.h, param_stage.h, quads_stage.h) are the only code that reads or writes them.

#include <string>
#include <vector>

namespace lq::formats {

//! \brief A stage file's schema: `name/major`, e.g. "lq.field/1".
struct StageSchema {
  const char* name;
  int major;
  std::string text() const { return std::string(name) + "/" + std::to_string(major); }
};

inline const StageSchema kNormalsSchema{"lq.normals", 1};
inline const StageSchema kFieldSchema{"lq.field", 1};
inline const StageSchema kParamSchema{"lq.param", 1};
inline const StageSchema kQuadsSchema{"lq.quads", 1};
inline const StageSchema kRelaxSchema{"lq.relax", 1};

//! Custom property names (the `lq_` prefix marks them as ours).
namespace property {
inline const std::vector<std::string> normal = {"lq_nx", "lq_ny", "lq_nz"};              //!< face, double
inline const std::string sizing = "lq_sizing";                                           //!< face, double
inline const std::vector<std::string> cross = {"lq_cross_x", "lq_cross_y", "lq_cross_z"};  //!< face, double
inline const std::string constrained = "lq_constrained";                                 //!< face, uchar
inline const std::string index = "lq_index";                                             //!< vertex, char
inline const std::string period_jump = "lq_period_jump";                                 //!< edge, char
inline const std::string feature = "lq_feature";                                         //!< edge, uchar
inline const std::string corner_uv = "lq_corner_uv";                                     //!< face, list of 6 doubles
inline const std::string flipped = "lq_flipped";                                         //!< face, uchar
inline const std::string seam = "lq_seam";                                               //!< edge, uchar
}  // namespace property

}  // namespace lq::formats
