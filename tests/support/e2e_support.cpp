#include "e2e_support.h"

#include <cctype>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <sstream>

#include "test_meshes.h"

namespace lq::test {

::testing::AssertionResult directory_empty(const std::string& dir) {
  for (const auto& e : std::filesystem::directory_iterator(dir))
    return ::testing::AssertionFailure() << "left behind: " << e.path();
  return ::testing::AssertionSuccess();
}

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    ADD_FAILURE() << "cannot open " << path;
    return nullptr;
  }
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    ADD_FAILURE() << path << ": " << e.what();
    return nullptr;
  }
}

std::string param_name(const std::string& file) {
  std::string n = file;
  for (auto& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return n;
}

std::string pipeline_makefile() {
  return std::filesystem::canonical(test_data("../../Makefile.pipeline")).string();
}

std::string tool_dir() { return std::filesystem::path(tool_path("lq-normals")).parent_path().string(); }

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

CommandResult field_stage(const std::string& input, const std::string& stem, const std::string& normals_flags) {
  const CommandResult normals = run_command(tool_path("lq-normals") + " -q " + input + " -o " + stem + ".normals.ply " +
                                            normals_flags);
  if (normals.exit_code != 0) return normals;
  return run_command(tool_path("lq-field") + " -q " + stem + ".normals.ply -o " + stem + ".field.ply");
}

DemoFieldStage demo_field_stage(const std::string& tag) {
  DemoFieldStage demo;
  demo.stem = temp_dir(tag) + "/bumpy";
  demo.run = field_stage(test_data("bumpy_small_2k.off"), demo.stem, "--relative-edge-length 0.05");
  return demo;
}

CommandResult param_stage(const std::string& stem, const std::string& variant, const std::string& flags) {
  const std::string output = stem + (variant.empty() ? "" : "." + variant) + ".param.ply";
  return run_command(tool_path("lq-param") + " -q " + stem + ".field.ply -o " + output + " " + flags);
}

bool sanitized_build() {
#ifdef LQ_SANITIZED
  return true;
#else
  return false;
#endif
}

std::string memory_cap(int megabytes) {
  const std::string mb = std::to_string(megabytes);
  if (!sanitized_build()) return "ulimit -v " + mb + "000; ";
  return "export ASAN_OPTIONS=${ASAN_OPTIONS:+$ASAN_OPTIONS:}max_allocation_size_mb=" + mb + ":hard_rss_limit_mb=" + mb +
         "; ";
}

void note_sanitized(const std::string& what) {
  std::cout << "[   NOTE   ] sanitizer build: " << what << std::endl;
}

}  // namespace lq::test
