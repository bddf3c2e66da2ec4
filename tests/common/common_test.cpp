#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include "common/atomic_write.hpp"
#include "common/csv_table.hpp"
#include "common/error.hpp"
#include "common/number_format.hpp"
#include "common/sha256.hpp"
#include "common/text.hpp"

namespace sitfly {
namespace {

TEST(Sha256, KnownVectors) {
  // FIPS 180-2 appendix B.1 and the empty string.
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(NumberFormat, ShortestRoundTrip) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(-0.0), "0");
  const double x = 1.0 / 3.0;
  EXPECT_EQ(*parse_double(format_double(x)), x);
}

TEST(NumberFormat, RoundSignificantGivesTheDecimalBack) {
  // A grid a + i step of decimal inputs carries binary noise; 12 digits take it out.
  const double a = 1.1;
  const double step = 0.1;
  EXPECT_EQ(format_double(a + 6 * step), "1.7000000000000002");
  EXPECT_EQ(format_double(round_significant(a + 6 * step, 12)), "1.7");
  EXPECT_EQ(round_significant(a + 6 * step, 12), 1.7);
  EXPECT_EQ(round_significant(0.1 + 0.2, 12), 0.3);
  EXPECT_EQ(round_significant(-123456.789, 12), -123456.789);
  EXPECT_EQ(round_significant(1.0 / 3.0, 3), 0.333);
  EXPECT_EQ(round_significant(0.0, 12), 0.0);
}

TEST(Text, CountedNounsAgreeWithTheirNumber) {
  EXPECT_EQ(counted(1, "point"), "1 point");
  EXPECT_EQ(counted(0, "point"), "0 points");
  EXPECT_EQ(counted(2, "point"), "2 points");
  EXPECT_EQ(counted(2, "diagnosis", "diagnoses"), "2 diagnoses");
  EXPECT_EQ(counted(1, "diagnosis", "diagnoses"), "1 diagnosis");
}

TEST(NumberFormat, StrictParse) {
  EXPECT_FALSE(parse_double("nan").has_value());
  EXPECT_FALSE(parse_double("1.5x").has_value());
  EXPECT_FALSE(parse_double("").has_value());
  EXPECT_DOUBLE_EQ(*parse_double(" +2.5 "), 2.5);
  EXPECT_EQ(*parse_integer("42"), 42);
  EXPECT_FALSE(parse_integer("4.2").has_value());
}

TEST(CsvTable, ParsesMetadataHeaderAndRows) {
  const auto t = parse_csv("# rig: A\na,b\n1, 2\n\n3,4\n", "t.csv");
  ASSERT_EQ(t.metadata.size(), 1U);
  EXPECT_EQ(t.metadata[0].second, "A");
  ASSERT_EQ(t.rows.size(), 2U);
  EXPECT_EQ(t.rows[1].line, 5);
  EXPECT_EQ(t.rows[0].fields[1], "2");
  EXPECT_EQ(*t.column("b"), 1U);
}

TEST(CsvTable, RaggedRowNamesTheLine) {
  try {
    parse_csv("a,b\n1,2\n3\n", "t.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "t.csv:3: expected 2 fields as in the header, found 1");
  }
}

TEST(AtomicWrite, OutputSetPublishesOnlyOnCommit) {
  const auto dir = std::filesystem::temp_directory_path() / "sitfly_atomic_test";
  std::filesystem::remove_all(dir);
  {
    OutputSet set;
    set.stage(dir / "a.txt", "hello");
    EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
  }
  // Nothing published: the directory the staging created is gone too.
  EXPECT_FALSE(std::filesystem::exists(dir));
  OutputSet set;
  set.stage(dir / "a.txt", "hello");
  set.commit();
  EXPECT_EQ(read_text_file(dir / "a.txt"), "hello");
  std::filesystem::remove_all(dir);
}

TEST(AtomicWrite, OwnedSetRemovesTheFilesOfItsEarlierCommitAndOnlyThose) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sitfly_atomic_owned-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  write_file_atomic(dir / "mine.txt", "the user's");
  {
    OutputSet set(dir, "first");
    set.stage(dir / "a.txt", "a");
    set.stage(dir / "sub" / "b.txt", "b");
    set.commit();
  }
  {
    OutputSet other(dir, "second");  // another writer of the same folder
    other.stage(dir / "c.txt", "c");
    other.commit();
  }
  {
    OutputSet again(dir, "first");  // a rerun that writes a.txt only
    again.stage(dir / "a.txt", "A");
    again.commit();
  }
  EXPECT_EQ(read_text_file(dir / "a.txt"), "A");
  EXPECT_FALSE(std::filesystem::exists(dir / "sub" / "b.txt"));  // the earlier run's
  EXPECT_EQ(read_text_file(dir / "c.txt"), "c");                 // the other writer's
  EXPECT_EQ(read_text_file(dir / "mine.txt"), "the user's");     // nobody's list
  EXPECT_EQ(read_text_file(dir / kOutputManifest),
            "{\n  \"format\": \"sitfly-outputs/1\",\n  \"sets\": {\n    \"first\": [\n      "
            "\"a.txt\"\n    ],\n    \"second\": [\n      \"c.txt\"\n    ]\n  }\n}\n");
  // An empty commit retires the set: its files and its entry go.
  OutputSet(dir, "first").commit();
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "c.txt"));
  OutputSet(dir, "second").commit();
  EXPECT_FALSE(std::filesystem::exists(dir / kOutputManifest));  // no set left
  // A list naming a path outside the folder removes nothing there.
  write_file_atomic(dir / kOutputManifest,
                    R"({"format": "sitfly-outputs/1", "sets": {"x": ["../outside.txt"]}})");
  write_file_atomic(dir.parent_path() / "outside.txt", "keep");
  OutputSet(dir, "x").commit();
  EXPECT_TRUE(std::filesystem::exists(dir.parent_path() / "outside.txt"));
  std::filesystem::remove(dir.parent_path() / "outside.txt");
  // A file staged outside the owned folder is a programming error, refused.
  OutputSet bad(dir, "bad");
  EXPECT_THROW(bad.stage(dir.parent_path() / "elsewhere.txt", "x"), Error);
  std::filesystem::remove_all(dir);
}

TEST(AtomicWrite, AbandonedSetRemovesTheDirectoriesItMadeAndOnlyThose) {
  const auto dir = std::filesystem::temp_directory_path() / "sitfly_atomic_dirs";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "kept");
  {
    OutputSet set;
    set.stage(dir / "kept" / "x.txt", "x");           // an existing directory
    set.stage(dir / "new" / "deep" / "y.txt", "y");   // two levels made
    set.stage(dir / "new" / "other" / "z.txt", "z");  // a sibling under one made
    EXPECT_TRUE(std::filesystem::is_directory(dir / "new" / "deep"));
  }
  EXPECT_TRUE(std::filesystem::is_directory(dir / "kept"));
  EXPECT_TRUE(std::filesystem::is_empty(dir / "kept"));
  EXPECT_FALSE(std::filesystem::exists(dir / "new"));
  {
    // A file someone else put in a directory the set made is not removed with it.
    OutputSet set;
    set.stage(dir / "shared" / "a.txt", "a");
    write_file_atomic(dir / "shared" / "theirs.txt", "theirs");
  }
  EXPECT_EQ(read_text_file(dir / "shared" / "theirs.txt"), "theirs");
  std::filesystem::remove_all(dir);
}

TEST(AtomicWrite, RemovesTemporariesOfDeadProcesses) {
  const auto dir = std::filesystem::temp_directory_path() / "sitfly_atomic_stale";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // pid 2^22+1 is above Linux's pid_max default range, so it names no live process.
  const auto stale = dir / ".out.csv.tmp-4194305-0";
  write_file_atomic(stale, "half a fi");
  write_file_atomic(dir / "out.csv", "whole");
  EXPECT_FALSE(std::filesystem::exists(stale));
  EXPECT_EQ(read_text_file(dir / "out.csv"), "whole");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sitfly
