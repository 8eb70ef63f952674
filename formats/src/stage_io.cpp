#include "lq/formats/stage_io.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include "lq/formats/atomic_file.h"
#include "lq/formats/check_sidecar.h"
#include "lq/formats/output_guard.h"
#include "lq/formats/sha256.h"
#include "lq/util/errors.h"

namespace lq::formats {

std::string sidecar_path(const std::string& ply_path) {
  std::filesystem::path p(ply_path);
  p.replace_extension(".json");
  return p.string();
}

nlohmann::json new_sidecar(const std::string& schema, const std::string& tool, const std::vector<std::string>& argv,
                           const nlohmann::json& parameters) {
  nlohmann::json j;
  j["schema"] = schema;
  j["tool"] = {{"name", tool}, {"version", LQ_VERSION}, {"git", LQ_GIT}};
  j["command_line"] = argv;
  j["parameters"] = parameters;
  j["inputs"] = nlohmann::json::array();
  j["outputs"] = nlohmann::json::array();
  j["stats"] = nlohmann::json::object();
  j["warnings"] = nlohmann::json::array();
  return j;
}

void add_input(nlohmann::json& sidecar, const std::string& path) {
  sidecar["inputs"].push_back({{"path", path}, {"sha256", file_sha256(path)}});
}

void write_stage(const std::string& ply_path, const StageFile& file, nlohmann::json sidecar, bool ascii,
                 const std::vector<std::string>& warnings) {
  write_stage_outputs(sidecar_path(ply_path), std::move(sidecar), {{ply_path, serialize_ply(file.ply(), ascii)}},
                      warnings);
}

void write_stage_outputs(const std::string& sidecar_file, nlohmann::json sidecar, const std::vector<StageOutput>& outputs,
                         const std::vector<std::string>& warnings) {
  sidecar["outputs"] = nlohmann::json::array();
  for (const StageOutput& o : outputs)
    sidecar["outputs"].push_back(
        {{"path", std::filesystem::path(o.path).filename().string()}, {"sha256", sha256_hex(o.bytes)}});
  for (const auto& w : warnings) sidecar["warnings"].push_back(w);
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  sidecar["created_utc"] = stamp;
  std::vector<std::pair<std::string, std::string>> files = {{sidecar_file, sidecar.dump(2) + "\n"}};
  for (auto o = outputs.rbegin(); o != outputs.rend(); ++o) files.emplace_back(o->path, o->bytes);
  write_files_atomically(files);
}

std::string read_file(const std::string& path) {
  note_input(path);
  std::error_code ec;
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw IoError(IoError::Kind::Read, path, std::string("cannot open: ") + std::strerror(errno));
  // One buffer of the file's size, filled in place (a stringstream would copy it twice).
  std::string data;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec) data.resize(static_cast<std::size_t>(size));
  std::size_t filled = std::fread(data.data(), 1, data.size(), f.get());
  data.resize(filled);
  char buf[1 << 16];  // a file that grew meanwhile, or one whose size is unknown (a pipe)
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f.get())) > 0;) data.append(buf, n);
  if (std::ferror(f.get()))
    throw IoError(IoError::Kind::Read, path, std::string("cannot read: ") + std::strerror(errno));
  return data;
}

LoadedStage read_stage(const std::string& ply_path, const std::string& schema_name, int major, const WarningSink& warn) {
  LoadedStage s;
  s.path = ply_path;
  const std::string bytes = read_file(ply_path);
  s.sha256 = sha256_hex(bytes);
  s.file = StageFile::from_ply(parse_ply(bytes, ply_path), ply_path);
  const std::string schema = s.file.schema();
  const std::string expected = schema_name + "/" + std::to_string(major);
  if (schema.empty())
    throw InputError("schema missing: not an lq stage file (no 'comment lq_schema' in the PLY header; expected " +
                     expected + ")");
  const auto slash = schema.find('/');
  const std::string name = schema.substr(0, slash);
  if (name != schema_name) throw InputError("is a " + schema + " file, expected " + expected);
  const std::string version = slash == std::string::npos ? "" : schema.substr(slash + 1);
  if (version.substr(0, version.find('.')) != std::to_string(major))
    throw InputError("schema " + schema + " has an unsupported major version (this tool reads " + expected + ")");

  const std::string side = sidecar_path(ply_path);
  if (!std::filesystem::exists(side)) {
    if (warn) warn(ply_path + ": no sidecar " + side + "; provenance and parameters unknown");
    s.sidecar = nullptr;
    return s;
  }
  try {
    s.sidecar = nlohmann::json::parse(read_file(side));
  } catch (const nlohmann::json::exception& e) {
    throw InputError("sidecar " + side + " is not valid JSON: " + e.what());
  }
  const auto recorded = s.sidecar.is_object() ? s.sidecar.find("schema") : s.sidecar.end();
  if (recorded != s.sidecar.end() && recorded->is_string() && *recorded != schema)
    throw InputError("sidecar " + side + " has schema '" + recorded->get<std::string>() + "', the .ply has '" +
                     schema + "'");
  check_sidecar(s.sidecar, side, s.sha256);
  return s;
}

}  // namespace lq::formats
