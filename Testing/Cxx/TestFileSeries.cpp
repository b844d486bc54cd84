// Slice-file ordering and pattern matching.
#include "FileSeries.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <fstream>

using namespace toporoot;
namespace fs = std::filesystem;

TEST(FileSeries, NaturalOrder)
{
  std::vector<std::string> names = { "s10.png", "s2.png", "s1.png", "s02.png", "a.png", "s100.png" };
  std::sort(names.begin(), names.end(), naturalLess);
  const std::vector<std::string> expected = { "a.png", "s1.png", "s02.png", "s2.png", "s10.png",
    "s100.png" };
  EXPECT_EQ(names, expected);
  EXPECT_TRUE(naturalLess("img_0099.tif", "img_0100.tif"));
  EXPECT_FALSE(naturalLess("x5", "x5"));
  // Very long digit runs do not overflow.
  EXPECT_TRUE(naturalLess("n99999999999999999999998", "n99999999999999999999999"));
}

TEST(FileSeries, Wildcards)
{
  EXPECT_TRUE(wildcardMatch("*.png", "0001.png"));
  EXPECT_FALSE(wildcardMatch("*.png", "0001.tif"));
  EXPECT_TRUE(wildcardMatch("img_??.tif", "img_07.tif"));
  EXPECT_FALSE(wildcardMatch("img_??.tif", "img_007.tif"));
  EXPECT_TRUE(wildcardMatch("a*b*c", "axxbyyc"));
  EXPECT_FALSE(wildcardMatch("a*b*c", "axxbyy"));
  EXPECT_TRUE(wildcardMatch("*", ""));
  EXPECT_TRUE(isWildcardPattern("dir/slice_*.png"));
  EXPECT_FALSE(isWildcardPattern("dir/slice.png"));
}

TEST(FileSeries, Extensions)
{
  EXPECT_EQ(fileExtension("/a/b/Scan.PNG"), ".png");
  EXPECT_EQ(fileExtension("brain.nii.gz"), ".nii.gz");
  EXPECT_EQ(fileExtension("archive.tar.gz"), ".gz");
  EXPECT_EQ(fileExtension("README"), "");
  EXPECT_EQ(fileExtension(".hidden"), "");
}

TEST(FileSeries, ListsDirectoryInNaturalOrder)
{
  const fs::path dir = fs::temp_directory_path() / ("toporoot-series-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* name : { "s10.png", "s9.png", "s1.tif", "notes.txt", "s3.PNG" })
    std::ofstream(dir / name) << "x";
  const auto files = listSeries(dir.string(), { ".png", ".tif", ".tiff" });
  ASSERT_EQ(files.size(), 4u);
  EXPECT_EQ(fs::path(files[0]).filename(), "s1.tif");
  EXPECT_EQ(fs::path(files[1]).filename(), "s3.PNG");
  EXPECT_EQ(fs::path(files[3]).filename(), "s10.png");
  const auto pngs = listSeries((dir / "s*.png").string(), { ".png" });
  EXPECT_EQ(pngs.size(), 2u); // the pattern is case-sensitive, the extension test is not
  EXPECT_THROW(listSeries((dir / "missing").string(), { ".png" }), std::runtime_error);
  fs::remove_all(dir);
}
