#pragma once
//! \file stage_io.h
//! \brief Reading and writing a whole stage: NAME.<stage>.ply plus its JSON sidecar
//! NAME.<stage>.json (schema, tool, command line, parameters, inputs with SHA-256, outputs with
//! SHA-256, stats, warnings). Writes are atomic, the sidecar renamed first, the .ply last, so a
//! .ply on disk always has its sidecar.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lq/formats/stage_file.h"
#include "lq/util/progress.h"

namespace lq::formats {

//! \brief The sidecar path of a stage .ply: "x.normals.ply" -> "x.normals.json".
std::string sidecar_path(const std::string& ply_path);

//! \brief A new sidecar with schema, tool name/version/git, command line and parameters.
nlohmann::json new_sidecar(const std::string& schema, const std::string& tool, const std::vector<std::string>& argv,
                           const nlohmann::json& parameters);

//! \brief Record an input file (path and SHA-256) in the sidecar's "inputs".
void add_input(nlohmann::json& sidecar, const std::string& path);

//! \brief Serialize `file`, record the output hash and warnings, and write the sidecar and the
//! .ply atomically (sidecar first). \throw IoError(Write).
void write_stage(const std::string& ply_path, const StageFile& file, nlohmann::json sidecar, bool ascii,
                 const std::vector<std::string>& warnings = {});

//! \brief One output file of a stage: its path and its bytes.
struct StageOutput {
  std::string path;
  std::string bytes;
};

//! \brief Record `outputs` (file name and SHA-256, in the given order) and the warnings in the
//! sidecar, stamp it, and write the sidecar and then the outputs atomically, the first output
//! (the stage's main file, the make target) last. \throw IoError(Write).
void write_stage_outputs(const std::string& sidecar_path, nlohmann::json sidecar, const std::vector<StageOutput>& outputs,
                         const std::vector<std::string>& warnings = {});

//! \brief A stage file as read back, with its sidecar (null when absent).
struct LoadedStage {
  StageFile file;
  nlohmann::json sidecar;
  std::string path;
  std::string sha256;
  //! \brief The sidecar's "parameters" (s, σ, ... as the upstream stages used them); an empty
  //! object when the file came without a sidecar.
  nlohmann::json parameters() const {
    return sidecar.is_object() ? sidecar.value("parameters", nlohmann::json::object()) : nlohmann::json::object();
  }
};

//! \brief Read a stage .ply, check its schema and its sidecar.
//! \param[in] schema_name e.g. "lq.normals"; \param[in] major the supported major version.
//! \throw IoError(Read) if unreadable; InputError if not a PLY, if the schema comment is
//!        missing ("not an lq stage file"), of another stage or major version, or if the .ply's
//!        SHA-256 differs from the one its sidecar recorded (the file was edited or replaced).
//! A missing sidecar is allowed (a file written by another tool): a warning is issued.
LoadedStage read_stage(const std::string& ply_path, const std::string& schema_name, int major,
                       const WarningSink& warn = {});

//! \brief Read a whole file into memory. \throw IoError(Read) with strerror.
std::string read_file(const std::string& path);

}  // namespace lq::formats
