// The plain-bytes archive (scene/byte_archive.h) that skeleton caches and films' learned states use:
// what is written reads back, and bytes that are not such a state are refused, not read into a value.
#include <gtest/gtest.h>

#include "scene/byte_archive.h"

namespace hollow {
namespace {

TEST(ByteArchive, ValuesVectorsStringsAndFlagsReadBack) {
    ArchiveWriter w;
    w.field(std::uint32_t(7));
    w.field(std::vector<float>{1.0f, 2.5f});
    w.field(std::string("field"));
    w.field(true);
    w.field(false);
    ArchiveReader r(w.data());
    std::uint32_t u = 0;
    std::vector<float> v;
    std::string s;
    bool yes = false, no = true;
    r.field(u);
    r.field(v);
    r.field(s);
    r.field(yes);
    r.field(no);
    EXPECT_EQ(u, 7u);
    EXPECT_EQ(v, (std::vector<float>{1.0f, 2.5f}));
    EXPECT_EQ(s, "field");
    EXPECT_TRUE(yes);
    EXPECT_FALSE(no);
    EXPECT_TRUE(r.atEnd());
}

TEST(ByteArchive, AFlagIsOneByteAndOnlyZeroOrOneReads) {
    ArchiveWriter w;
    w.field(true);
    ASSERT_EQ(w.data(), std::string(1, '\1'));
    bool flag = false;
    const std::string twoByte(1, '\2');  // the reader views the bytes: they must outlive it
    ArchiveReader two(twoByte);
    EXPECT_THROW(two.field(flag), std::runtime_error);
    ArchiveReader empty("");
    EXPECT_THROW(empty.field(flag), std::runtime_error) << "truncated";
}

TEST(ByteArchive, AVectorLongerThanTheBytesLeftIsRefused) {
    ArchiveWriter w;
    w.field(std::uint64_t(1000));  // a count of 1000 floats, none following
    ArchiveReader r(w.data());
    std::vector<float> v;
    EXPECT_THROW(r.field(v), std::runtime_error);
}

}  // namespace
}  // namespace hollow
