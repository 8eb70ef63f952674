// End-to-end tests of the tools against hostile inputs and command lines (issue 12): each test is
// one observed defect, run through the real executables, checking the exit code, the message
// and that nothing was written or replaced that must not be.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "e2e_support.h"
#include "lq/formats/read_mesh.h"
#include "lq/formats/read_sizing.h"
#include "lq/formats/stage_io.h"
#include "lq/mesh/face_geometry.h"
#include "test_meshes.h"

namespace fs = std::filesystem;
using lq::test::run_command;

namespace {

std::string tool(const std::string& name) { return lq::test::tool_path(name) + " -q"; }
std::string mesh() { return lq::test::test_data("bumpy_small_2k.off"); }
std::string slurp(const std::string& path) { return lq::formats::read_file(path); }
void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }
size_t count_files(const std::string& dir) {
  return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// One pipeline run of the bundled mesh, shared by the tests that need stage files.
class Hardening : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    run_ = lq::test::temp_dir("harden-run");
    const std::string n = run_ + "/b";
    ASSERT_EQ(run_command(tool("lq-normals") + " " + mesh() + " -o " + n + ".normals.ply --relative-edge-length 0.05").exit_code, 0);
    ASSERT_EQ(run_command(tool("lq-field") + " " + n + ".normals.ply -o " + n + ".field.ply").exit_code, 0);
    ASSERT_EQ(run_command(tool("lq-param") + " " + n + ".field.ply -o " + n + ".param.ply").exit_code, 0);
    ASSERT_EQ(run_command(tool("lq-extract") + " " + n + ".param.ply -o " + n + ".quads.obj").exit_code, 0);
  }
  // A fresh folder holding copies of the run's files named `stages` ("normals", "field", ...).
  static std::string copy_of(const std::vector<std::string>& stages) {
    const std::string dir = lq::test::temp_dir("harden");
    for (const auto& s : stages)
      for (const char* ext : {".ply", ".json"})
        if (fs::exists(run_ + "/b." + s + ext)) fs::copy_file(run_ + "/b." + s + ext, dir + "/b." + s + ext);
    return dir;
  }
  static std::string run_;
};
std::string Hardening::run_;

TEST(HardeningInput, AnEmptyPlyWithoutCoordinatesIsRefusedNotACrash) {
  const std::string dir = lq::test::temp_dir("harden");
  write_text(dir + "/c.ply", "ply\nformat ascii 1.0\nelement vertex 0\nelement face 0\nend_header\n");
  write_text(dir + "/d.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                             "element face 0\nproperty list uchar int vertex_indices\nend_header\n");
  for (const char* in : {"c.ply", "d.ply"}) {
    const auto r = run_command(tool("lq-normals") + " " + dir + "/" + in + " -o " + dir + "/x.normals.ply -s 1");
    EXPECT_EQ(r.exit_code, 3) << in << ": " << r.err;
    EXPECT_NE(r.err.find(in), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no scalar property"), std::string::npos) << r.err;
  }
  EXPECT_EQ(count_files(dir), 2u);
}

TEST(HardeningInput, DevicesAndFifosAreRefusedAsInput) {
  const std::string dir = lq::test::temp_dir("harden");
  ASSERT_EQ(mkfifo((dir + "/pipe.off").c_str(), 0600), 0);
  for (const std::string in : {std::string("/dev/zero"), std::string("/dev/urandom"), dir + "/pipe.off"}) {
    const auto r = run_command("timeout 20 " + tool("lq-normals") + " " + in + " -o " + dir + "/x.normals.ply -s 1");
    EXPECT_EQ(r.exit_code, 3) << in << ": " << r.err;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
  }
  EXPECT_EQ(count_files(dir), 1u);
}

TEST(HardeningInput, ACutAsciiStlIsRefused) {
  const std::string dir = lq::test::temp_dir("harden");
  std::string stl = "solid t\n";
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (const auto& t : f) {
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int k : t) stl += "vertex " + std::to_string(p[k][0]) + " " + std::to_string(p[k][1]) + " " + std::to_string(p[k][2]) + "\n";
    stl += "endloop\nendfacet\n";
  }
  write_text(dir + "/whole.stl", stl + "endsolid t\n");
  write_text(dir + "/cut.stl", stl.substr(0, stl.rfind("facet normal")));
  EXPECT_EQ(run_command(tool("lq-normals") + " " + dir + "/whole.stl -o " + dir + "/w.normals.ply -s 0.5").exit_code, 0);
  const auto r = run_command(tool("lq-normals") + " " + dir + "/cut.stl -o " + dir + "/c.normals.ply -s 0.5");
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find("endsolid"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/c.normals.ply"));
}

TEST_F(Hardening, AnOutputThatIsAnInputIsRefusedByEveryTool) {
  const std::string d = copy_of({"normals", "field", "param"});
  fs::copy_file(mesh(), d + "/m.off");
  fs::copy_file(run_ + "/b.quads.obj", d + "/q.obj");
  fs::create_symlink(d + "/m.off", d + "/alias.off");  // an output that is a link is refused with 4 first
  const std::vector<std::string> commands = {
      tool("lq-normals") + " " + d + "/m.off -o " + d + "/m.off -s 1",
      tool("lq-normals") + " " + d + "/alias.off -o " + d + "/./m.off -s 1",
      tool("lq-field") + " " + d + "/b.normals.ply -o " + d + "/b.normals.ply",
      tool("lq-field") + " " + d + "/b.normals.ply -o " + d + "/b.normals.other",  // its sidecar is b.normals.json
      tool("lq-param") + " " + d + "/b.field.ply -o " + d + "/b.field.ply",
      tool("lq-extract") + " " + d + "/b.param.ply -o " + d + "/b.param.obj",  // the .ply and .json siblings
      tool("lq-stats") + " " + d + "/q.obj --input " + d + "/m.off -o " + d + "/m.off",
      tool("lq-stats") + " " + d + "/q.obj --input " + d + "/m.off -o " + d + "/q.obj",
      tool("lq-smooth") + " " + d + "/q.obj --iterations 1 -o " + d + "/q.obj",
      tool("lq-view") + " --input " + d + "/m.off -o " + d + "/m.off",
  };
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(d))
    if (!fs::is_symlink(e.path())) before[e.path().string()] = slurp(e.path().string());
  for (const auto& c : commands) {
    const auto r = run_command(c);
    EXPECT_EQ(r.exit_code, 2) << c << "\n" << r.err;
    EXPECT_NE(r.err.find("refusing to overwrite an input"), std::string::npos) << c << "\n" << r.err;
  }
  for (const auto& [path, bytes] : before) EXPECT_EQ(slurp(path), bytes) << path << " was changed";
  EXPECT_EQ(count_files(d), before.size() + 1) << "a file was left behind";
}

TEST(HardeningOutput, DevicesFifosAndLinksAreNeverReplaced) {
  const std::string dir = lq::test::temp_dir("harden");
  ASSERT_EQ(mkfifo((dir + "/fifo.ply").c_str(), 0600), 0);
  write_text(dir + "/target.ply", "keep");
  fs::create_symlink(dir + "/target.ply", dir + "/link.normals.ply");
  for (const std::string out : {std::string("/dev/null"), dir + "/fifo.ply", dir + "/link.normals.ply"}) {
    const auto r = run_command("timeout 60 " + tool("lq-normals") + " " + mesh() + " -o " + out + " -s 1");
    EXPECT_EQ(r.exit_code, 4) << out << ": " << r.err;
    EXPECT_NE(r.err.find("never written through a link or into a device or FIFO"), std::string::npos) << r.err;
  }
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null was replaced";
  EXPECT_TRUE(fs::is_fifo(dir + "/fifo.ply"));
  EXPECT_TRUE(fs::is_symlink(dir + "/link.normals.ply"));
  EXPECT_EQ(slurp(dir + "/target.ply"), "keep");
  EXPECT_EQ(count_files(dir), 3u);
}

TEST(HardeningFlags, NanInfinityAndNegativeValuesAreUsageErrors) {
  const std::string dir = lq::test::temp_dir("harden");
  const std::string normals = tool("lq-normals") + " " + mesh() + " -o " + dir + "/x.normals.ply";
  const std::string field = tool("lq-field") + " " + dir + "/none.normals.ply -o " + dir + "/x.field.ply";
  for (const std::string c : {normals + " -s 1 --sigma nan", normals + " -s 1 --sigma -1", normals + " -s inf",
                              normals + " -s nan", normals + " --relative-edge-length nan", normals + " -s 1 --radius-factor inf",
                              normals + " -s 1 --cluster-radius nan", normals + " -s 1 --threads -1",
                              normals + " -s 1 --diffusion-steps 0", field + " --sigma nan", field + " --sigma -0.5",
                              field + " --min-curvature nan", field + " --curvature-radius -2",
                              tool("lq-param") + " x.field.ply -o " + dir + "/x.param.ply -s nan",
                              tool("lq-smooth") + " " + mesh() + " -o " + dir + "/x.obj --iterations 1 --lambda nan"}) {
    const auto r = run_command(c);
    EXPECT_EQ(r.exit_code, 2) << c << "\n" << r.err;
  }
  EXPECT_EQ(count_files(dir), 0u);
}

TEST_F(Hardening, ASidecarWithoutTheHashOrWithAMalformedValueIsBadInput) {
  const nlohmann::json good = lq::test::read_json(run_ + "/b.normals.json");
  const std::vector<std::pair<std::string, std::function<void(nlohmann::json&)>>> cases = {
      {"'outputs'", [](nlohmann::json& j) { j["outputs"] = nlohmann::json::array(); }},
      {"'outputs'", [](nlohmann::json& j) { j.erase("outputs"); }},
      {"'outputs'", [](nlohmann::json& j) { j["outputs"] = "b.normals.ply"; }},
      {"'outputs'", [](nlohmann::json& j) { j["outputs"] = {5}; }},
      {"'schema'", [](nlohmann::json& j) { j["schema"] = 5; }},
      {"'parameters'", [](nlohmann::json& j) { j["parameters"] = nlohmann::json::array(); }},
      {"'parameters.sigma'", [](nlohmann::json& j) { j["parameters"]["sigma"] = "0.1"; }},
      {"'parameters.target_edge_length'", [](nlohmann::json& j) { j["parameters"]["target_edge_length"] = {1}; }},
  };
  for (const auto& [key, edit] : cases) {
    const std::string d = copy_of({"normals"});
    nlohmann::json j = good;
    edit(j);
    write_text(d + "/b.normals.json", j.dump());
    const auto r = run_command(tool("lq-field") + " " + d + "/b.normals.ply -o " + d + "/b.field.ply");
    EXPECT_EQ(r.exit_code, 3) << key << ": " << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(d + "/b.field.ply"));
  }
}

// The field stage file rewritten in ASCII, without its sidecar (a file from another tool), so
// the PLY reader alone decides.
std::string ascii_field(const std::string& run) {
  const auto s = lq::formats::read_stage(run + "/b.field.ply", "lq.field", 1);
  return lq::formats::serialize_ply(s.file.ply(), true);
}

TEST_F(Hardening, CorruptStagePlyCountsAndRowsAreRefused) {
  const std::string text = ascii_field(run_);
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  const std::smatch m = [&] {
    std::smatch x;
    std::regex_search(text, x, std::regex("element face (\\d+)"));
    return x;
  }();
  const std::string faces = m[0];
  const std::string end = "end_header\n";
  const size_t edges_at = text.rfind('\n', text.size() - 2);  // the last edge row
  const size_t prev_at = text.rfind('\n', edges_at - 1);
  std::string repeated = text;  // the last edge row replaced by the one before it
  repeated.replace(edges_at + 1, std::string::npos, text.substr(prev_at + 1, edges_at - prev_at));
  const std::pair<std::string, std::string> cases[] = {
      {with(faces, "element face 4000000000000"), "truncated"},
      {with(faces, faces + "x"), "element <name> <count>"},
      {with(faces, "element face 1e151"), "element <name> <count>"},
      {text + "1 2 0 0\n", "after the last element"},
      {repeated, "both name the edge"},
  };
  // The memory cap makes a reader that believed a count and allocated for it fail here instead of
  // swapping the machine.
  if (lq::test::sanitized_build())
    lq::test::note_sanitized("lq-param runs under ASan's caps of 4000 MB per allocation and resident set, not ulimit -v");
  for (const auto& [bytes, message] : cases) {
    const std::string d = lq::test::temp_dir("harden");
    write_text(d + "/f.field.ply", bytes);
    const auto r = run_command("bash -c '" + lq::test::memory_cap(4000) + tool("lq-param") + " " + d + "/f.field.ply -o " +
                               d + "/f.param.ply'");
    EXPECT_EQ(r.exit_code, 3) << message << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_EQ(count_files(d), 1u);
  }
}

TEST_F(Hardening, AnExtractWhosePlyCannotBeReplacedLeavesNoSidecar) {
  const std::string d = copy_of({"param"});
  fs::create_directory(d + "/q.quads.ply");
  const auto r = run_command(tool("lq-extract") + " " + d + "/b.param.ply -o " + d + "/q.quads.obj");
  EXPECT_EQ(r.exit_code, 4) << r.err;
  EXPECT_FALSE(fs::exists(d + "/q.quads.json"));
  EXPECT_FALSE(fs::exists(d + "/q.quads.obj"));
  EXPECT_EQ(count_files(d), 3u);
}

TEST_F(Hardening, TheNextRunRemovesTemporariesOfKilledRuns) {
  const std::string d = copy_of({"normals"});
  const int dead = std::stoi(run_command("sh -c 'echo $$'").out);  // a process that has ended
  for (const char* f : {"/b.field.ply.tmp-", "/b.field.json.tmp-"}) write_text(d + f + std::to_string(dead), "partial");
  ASSERT_EQ(run_command(tool("lq-field") + " " + d + "/b.normals.ply -o " + d + "/b.field.ply").exit_code, 0);
  EXPECT_EQ(count_files(d), 4u) << "only the two stage pairs remain";
}

TEST_F(Hardening, AFileNameHoldingANewlineStaysInItsComment) {
  const std::string d = lq::test::temp_dir("harden");
  const std::string name = d + "/m\nv 9 9 9\nf 1 2 3\nend_header\n.off";
  fs::copy_file(mesh(), name);
  const std::string quoted = "'" + name + "'";  // a newline inside single quotes is literal in sh
  ASSERT_EQ(run_command(tool("lq-smooth") + " " + quoted + " --iterations 1 -o " + d + "/s.obj").exit_code, 0);
  ASSERT_EQ(run_command(tool("lq-smooth") + " " + quoted + " --iterations 1 -o " + d + "/s.ply").exit_code, 0);
  const auto in = lq::formats::read_polygon_soup(mesh());
  for (const char* out : {"/s.obj", "/s.ply"}) {
    const auto soup = lq::formats::read_polygon_soup(d + out);
    EXPECT_EQ(soup.points.size(), in.points.size()) << out;
    EXPECT_EQ(soup.n_faces(), in.n_faces()) << out;
  }
  const std::string pname = d + "/p\nv 9 9 9\n.param.ply";
  fs::copy_file(run_ + "/b.param.ply", pname);
  fs::copy_file(run_ + "/b.param.json", d + "/p\nv 9 9 9\n.param.json");
  const std::string pquoted = "'" + pname + "'";
  ASSERT_EQ(run_command(tool("lq-extract") + " " + pquoted + " -o " + d + "/q.quads.obj").exit_code, 0);
  EXPECT_EQ(lq::formats::read_polygon_soup(d + "/q.quads.obj").points.size(),
            lq::formats::read_polygon_soup(run_ + "/b.quads.obj").points.size());
}

TEST_F(Hardening, ScriptLikeNamesCannotBreakTheViewerPage) {
  const std::string d = copy_of({"normals"});
  const std::string odd = d + "/a<!--<script>x.normals";
  fs::rename(d + "/b.normals.ply", odd + ".ply");
  fs::rename(d + "/b.normals.json", odd + ".json");
  const auto r = run_command(tool("lq-view") + " --normals '" + odd + ".ply' -o " + d + "/page.html");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = slurp(d + "/page.html");
  EXPECT_EQ(page.find("@@TITLE@@"), std::string::npos);
  EXPECT_EQ(page.find("<!--<script>"), std::string::npos) << "the name must be escaped everywhere";
  EXPECT_NE(page.find("<h1 id=\"lq-title\">a&lt;!--&lt;script&gt;x.normals.ply</h1>"), std::string::npos);
  const size_t data = page.find("id=\"lq-data\">");
  ASSERT_NE(data, std::string::npos);
  const std::string json = page.substr(data + 13, page.find("</script>", data) - data - 13);
  EXPECT_EQ(json.find('<'), std::string::npos) << "no '<' inside the data element";
  EXPECT_EQ(nlohmann::json::parse(json)["title"], "a<!--<script>x.normals.ply");
}

TEST(HardeningSizing, ASizingFieldAloneGoesThroughThePipeline) {
  const std::string d = lq::test::temp_dir("harden-sizing");
  const auto in = lq::formats::read_mesh(mesh());
  const double diagonal = lq::bounding_box_diagonal(in.mesh);
  // Two regions: fine where x is below the centroid, coarse elsewhere (per vertex).
  double cx = 0;
  for (auto v : in.mesh.vertices()) cx += in.mesh.point(v)[0];
  cx /= double(in.mesh.n_vertices());
  std::ostringstream sizing;
  for (auto v : in.mesh.vertices()) sizing << (in.mesh.point(v)[0] < cx ? 0.03 : 0.09) * diagonal << "\n";
  write_text(d + "/S.txt", sizing.str());
  const std::string n = d + "/m";
  auto r = run_command(tool("lq-normals") + " " + mesh() + " -o " + n + ".normals.ply --sizing " + d + "/S.txt");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& c : {tool("lq-field") + " " + n + ".normals.ply -o " + n + ".field.ply",
                        tool("lq-param") + " " + n + ".field.ply -o " + n + ".param.ply",
                        tool("lq-extract") + " " + n + ".param.ply -o " + n + ".quads.obj"}) {
    r = run_command(c);
    ASSERT_EQ(r.exit_code, 0) << c << "\n" << r.err;
  }
  // s is the sizing field's area-weighted mean.
  const Eigen::VectorXd S = lq::formats::read_sizing(d + "/S.txt", in.mesh);
  const Eigen::VectorXd area = lq::face_areas(in.mesh);
  const double mean = area.dot(S) / area.sum();
  EXPECT_NEAR(lq::test::read_json(n + ".normals.json")["parameters"]["target_edge_length"].get<double>(), mean,
              1e-12 * mean);
  EXPECT_GT(lq::test::read_json(n + ".quads.json")["stats"]["quads"].get<int>(), 0);
}

}  // namespace

namespace {

// Names that would run `touch X` or create X if the Makefile let make or the shell read them.
const char* const kHostileNames[] = {"d`touch X`.obj", "c&touch X&.obj", "e>X.obj", "g$(shell touch X).obj",
                                     "h;touch X;.obj", "a b.off", "q'x.off", "n\nl.off"};

std::vector<std::string> files_under(const std::string& dir) {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(dir)) v.push_back(fs::relative(e.path(), dir).string());
  std::sort(v.begin(), v.end());
  return v;
}

TEST(HardeningMakefile, AnUnsafeInIsRefusedBeforeAnythingRuns) {
  const std::string d = lq::test::temp_dir("harden-make");
  for (const std::string name : kHostileNames) {
    fs::copy_file(mesh(), d + "/" + name);
    // The name reaches make as one argument: every ' in it closed, escaped and reopened.
    std::string quoted = "'";
    for (char c : name) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    quoted += "'";
    const auto r = run_command("cd " + d + " && make --no-print-directory -f " + lq::test::pipeline_makefile() + " OUT=out IN=" + quoted);
    EXPECT_NE(r.exit_code, 0) << name;
    EXPECT_NE(r.err.find("refused"), std::string::npos) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(d + "/X")) << name << " ran a command";
    EXPECT_FALSE(fs::exists(d + "/out")) << name;
    fs::remove(d + "/" + name);
  }
}

TEST(HardeningMakefile, ABatchReportsRefusedNamesAndRunsTheOthers) {
  const std::string d = lq::test::temp_dir("harden-make");
  fs::create_directory(d + "/meshes");
  fs::copy_file(mesh(), d + "/meshes/ok.off");
  for (const std::string name : kHostileNames) fs::copy_file(mesh(), d + "/meshes/" + name);
  fs::copy_file(mesh(), d + "/mesh.off");  // what the second half of "a b.off" would find
  const auto before = files_under(d);
  const std::string bin = fs::path(lq::test::tool_path("lq-normals")).parent_path().string();
  const auto r = run_command("cd " + d + " && make --no-print-directory -f " + lq::test::pipeline_makefile() + " BIN=" + bin +
                             " OUT=out S=10% BATCH_STATS= batch DIR=meshes");
  EXPECT_NE(r.exit_code, 0) << "a refused mesh fails the batch";
  EXPECT_TRUE(fs::exists(d + "/out/ok.quads.obj")) << r.err;
  EXPECT_NE(r.out.find("| ok.off | ok |"), std::string::npos) << r.out;
  for (const char* shown : {"d\\`touch\\ X\\`.obj", "e\\>X.obj", "a\\ b.off", "$'meshes/n\\nl.off'"})
    EXPECT_NE(r.err.find(shown), std::string::npos) << shown << " not reported: " << r.err;
  EXPECT_FALSE(fs::exists(d + "/X"));
  for (const auto& f : files_under(d))
    if (std::find(before.begin(), before.end(), f) == before.end())
      EXPECT_EQ(f.rfind("out", 0), 0u) << f << " created outside OUT";
  // Only the safe mesh's files, and the batch's own report.
  for (const auto& f : files_under(d + "/out"))
    if (f != "report.html") EXPECT_NE(f.find("ok."), std::string::npos) << f;
}

}  // namespace
