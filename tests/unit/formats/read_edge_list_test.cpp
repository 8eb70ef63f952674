// Tests of lq::formats::read_edge_list: the feature edge files of lq-field and lq-param.
#include "lq/formats/read_edge_list.h"

#include <gtest/gtest.h>

#include <fstream>

#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = test::temp_dir("edge-list") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(ReadEdgeList, ReadsPairsInFileOrderSkippingCommentsAndBlankLines) {
  const auto edges = formats::read_edge_list(write("e.txt", "# features\n0 1\n\n  2 7  \n# more\n7 2\n"));
  ASSERT_EQ(edges.size(), 3u);
  EXPECT_EQ(edges[0], (std::array<int, 2>{0, 1}));
  EXPECT_EQ(edges[1], (std::array<int, 2>{2, 7}));
  EXPECT_EQ(edges[2], (std::array<int, 2>{7, 2})) << "kept as given; the stage checks the edges";
  EXPECT_TRUE(formats::read_edge_list(write("empty.txt", "# nothing\n")).empty());
}

TEST(ReadEdgeList, RejectsALineThatIsNotTwoNonNegativeIndicesNamingIt) {
  for (const std::string bad : {"0 1\n3\n", "0 1\n3 4 5\n", "0 1\n-1 2\n", "0 1\na b\n", "0 1\n1 99999999999\n"}) {
    try {
      formats::read_edge_list(write("bad.txt", bad));
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
  }
}

TEST(ReadEdgeList, AMissingFileIsAnIoError) {
  EXPECT_THROW(formats::read_edge_list(test::temp_dir("edge-list") + "/missing.txt"), IoError);
}

}  // namespace
}  // namespace lq
