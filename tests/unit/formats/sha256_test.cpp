// SHA-256 against the digests of FIPS 180-2 Appendix B, and a file digest equal to its bytes'.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "lq/formats/sha256.h"
#include "lq/util/errors.h"
#include "test_meshes.h"

namespace lq::formats {
namespace {

TEST(Sha256, EmptyStringHasTheKnownDigest) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, AbcHasTheFipsDigest) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, TwoBlockMessageHasTheFipsDigest) {
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, BytesWithZerosAreHashedWhole) {
  // A digest computed up to the first NUL would equal the empty string's.
  EXPECT_NE(sha256_hex(std::string("\0abc", 4)), sha256_hex(""));
  EXPECT_NE(sha256_hex(std::string("\0abc", 4)), sha256_hex(std::string("\0abd", 4)));
}

TEST(Sha256, FileDigestEqualsTheDigestOfItsBytes) {
  const std::string dir = test::temp_dir("sha256");
  const std::string path = dir + "/f.bin";
  const std::string bytes = std::string("abc\0\xff", 5) + std::string(100000, 'x');
  std::ofstream(path, std::ios::binary) << bytes;
  EXPECT_EQ(file_sha256(path), sha256_hex(bytes));
  EXPECT_THROW(file_sha256(dir + "/missing.bin"), IoError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace lq::formats
