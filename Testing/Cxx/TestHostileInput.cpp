// Malformed input is refused with one sentence, before anything large is
// allocated, and degenerate skeletons never reach the algorithms.
#include "CycleBreaking.h"
#include "LabellingProblem.h"
#include "Parallel.h"
#include "RootSkeleton.h"
#include "RootTraits.h"
#include "StrictNumbers.h"
#include "TopoRootPly.h"
#include "VolumeFileChecks.h"
#include "XmlNesting.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

using namespace toporoot;

namespace
{
std::string writeFile(const std::string& name, const std::string& text)
{
  const auto path = std::filesystem::temp_directory_path() / ("toporoot-hostile-" + name);
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

const std::string kHeader = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nproperty float radius\nelement edge 2\nproperty int vertex1\n"
                            "property int vertex2\nend_header\n";
const std::string kVertices = "0 0 0 1\n0 0 1 1\n0 0 2 1\n";

// The error message of reading `text` as a PLY, or "" when it is read.
std::string plyError(const std::string& name, const std::string& text)
{
  try
  {
    readTopoRootPly(writeFile(name, text));
  }
  catch (const std::runtime_error& e)
  {
    return e.what();
  }
  return "";
}

RootSkeleton skeletonOf(const TopoRootPly& ply)
{
  RootSkeleton s;
  for (int64_t v = 0; v < ply.declaredVertices; ++v)
  {
    s.points.push_back({ (*ply.property("x"))[v], (*ply.property("y"))[v], (*ply.property("z"))[v] });
    s.radius.push_back((*ply.property("radius"))[v]);
  }
  for (const auto& [a, b] : ply.edges)
    s.polylines.push_back({ a, b });
  return s;
}
} // namespace

TEST(StrictNumbers, WholeTextOneNumberInAnyLocale)
{
  double d = -1;
  int64_t i = -1;
  EXPECT_TRUE(parseDouble("1.5", d));
  EXPECT_EQ(d, 1.5);
  EXPECT_TRUE(parseDouble(" +2e-3 ", d));
  EXPECT_EQ(d, 2e-3);
  EXPECT_TRUE(parseDouble("-0.25", d));
  EXPECT_EQ(d, -0.25);
  for (const char* bad : { "", " ", "abc", "1.5x", "1,5", "1 2", "--1", "+-1", "0x10", "1e" })
    EXPECT_FALSE(parseDouble(bad, d)) << "'" << bad << "'";
  EXPECT_TRUE(parseDouble("nan", d));
  EXPECT_TRUE(std::isnan(d));
  EXPECT_FALSE(parseFiniteDouble("nan", d));
  EXPECT_FALSE(parseFiniteDouble("inf", d));
  EXPECT_FALSE(parseFiniteDouble("1e999", d)) << "out of range";
  EXPECT_TRUE(parseInteger("42", i));
  EXPECT_EQ(i, 42);
  EXPECT_TRUE(parseInteger("-7", i));
  EXPECT_EQ(i, -7);
  for (const char* bad : { "", "1.5", "1e3", "abc", "12a", "99999999999999999999" })
    EXPECT_FALSE(parseInteger(bad, i)) << "'" << bad << "'";
  // A decimal comma locale (if the machine has one) changes nothing.
  try
  {
    std::locale::global(std::locale("de_DE.UTF-8"));
  }
  catch (const std::runtime_error&)
  {
  }
  EXPECT_TRUE(parseDouble("3.25", d));
  EXPECT_EQ(d, 3.25);
  EXPECT_FALSE(parseDouble("3,25", d));
  std::locale::global(std::locale::classic());
}

TEST(HostilePly, WellFormedIsRead)
{
  const TopoRootPly ply = readTopoRootPly(writeFile("good.ply", kHeader + kVertices + "0 1\n1 2\n"));
  EXPECT_EQ(ply.declaredVertices, 3);
  ASSERT_EQ(ply.edges.size(), 2u);
  EXPECT_EQ(ply.edges[1], std::make_pair(int32_t(1), int32_t(2)));
}

TEST(HostilePly, SelfLoopsOnlyAreRefusedNotCrashed)
{
  // Read on c4d9807, this skeleton reached cycle breaking and crashed it.
  const TopoRootPly ply = readTopoRootPly(writeFile("loops.ply", kHeader + kVertices + "1 1\n1 1\n"));
  const RootSkeleton s = skeletonOf(ply);
  EXPECT_THROW(validateSkeleton(s), std::invalid_argument);
  EXPECT_THROW(breakCycles(s, {}), std::invalid_argument);
  RootSkeleton onTop = s; // distinct ids at one place: no extent either
  onTop.points[2] = onTop.points[1];
  onTop.polylines = { { 1, 2 } };
  EXPECT_THROW(validateSkeleton(onTop), std::invalid_argument);
  RootSkeleton onePoint; // a skeleton of one point
  onePoint.points = { { 0, 0, 0 } };
  onePoint.radius = { 1 };
  onePoint.polylines = { { 0, 0 } };
  EXPECT_THROW(breakCycles(onePoint, {}), std::invalid_argument);
}

TEST(HostilePly, HugeDeclaredCountsAreRefusedBeforeAllocating)
{
  std::string header = kHeader;
  header.replace(header.find("vertex 3"), 8, "vertex 4000000000");
  const std::string e = plyError("huge.ply", header + "0 0 0 1\n");
  EXPECT_NE(e.find("more than TopoRoot indexes"), std::string::npos) << e;
  header = kHeader;
  header.replace(header.find("vertex 3"), 8, "vertex 400000000");
  const std::string f = plyError("big.ply", header + "0 0 0 1\n");
  EXPECT_NE(f.find("bytes after the header can hold"), std::string::npos) << f;
  header = kHeader;
  header.replace(header.find("edge 2"), 6, "edge 900000000");
  const std::string g = plyError("edges.ply", header + kVertices + "0 1\n");
  EXPECT_NE(g.find("bytes after the header can hold"), std::string::npos) << g;
}

TEST(HostilePly, MalformedBodiesAndHeadersAreRefused)
{
  EXPECT_NE(plyError("abc.ply", kHeader + "0 0 abc 1\n0 0 1 1\n0 0 2 1\n0 1\n1 2\n").find("'abc' for z of vertex 0"),
    std::string::npos);
  EXPECT_NE(plyError("nan.ply", kHeader + "0 0 nan 1\n0 0 1 1\n0 0 2 1\n0 1\n1 2\n").find("not a finite number"),
    std::string::npos);
  EXPECT_NE(plyError("frac.ply", kHeader + kVertices + "0 1.5\n1 2\n").find("not a vertex index"), std::string::npos);
  EXPECT_NE(plyError("short.ply", kHeader + kVertices + "0 1        \n").find("ends in edge 1 of the 2"), std::string::npos);
  EXPECT_NE(plyError("range.ply", kHeader + kVertices + "0 1\n1 3\n").find("does not exist"), std::string::npos);
  std::string list = kHeader;
  list.replace(list.find("property float radius"), 21, "property list uchar int radius");
  EXPECT_NE(plyError("list.ply", list + kVertices + "0 1\n1 2\n").find("list property"), std::string::npos);
  std::string other = kHeader;
  other.replace(other.find("end_header"), 10, "element material 2\nproperty float r\nend_header");
  EXPECT_NE(plyError("material.ply", other + kVertices + "0 1\n1 2\n1\n2\n").find("'material' element"),
    std::string::npos);
  std::string count = kHeader;
  count.replace(count.find("vertex 3"), 8, "vertex 3e0");
  EXPECT_NE(plyError("count.ply", count + kVertices + "0 1\n1 2\n").find("without a count"), std::string::npos);
  std::string levels = kHeader;
  levels.replace(levels.find("property float radius"), 21, "property float radius\nproperty float level");
  EXPECT_NE(plyError("level.ply", levels + "0 0 0 1 0\n0 0 1 1 1e300\n0 0 2 1 1\n0 1\n1 2\n").find("has level 1e+300"),
    std::string::npos);
  // Extra edge properties are numbers too.
  std::string extra = kHeader;
  extra.replace(extra.find("property int vertex2"), 20, "property int vertex2\nproperty float w");
  EXPECT_EQ(plyError("extra.ply", extra + kVertices + "0 1 0.5\n1 2 1\n"), "");
  EXPECT_NE(plyError("extrabad.ply", extra + kVertices + "0 1 x\n1 2 1\n").find("'x' for w of edge 0"),
    std::string::npos);
}

TEST(HostilePly, AnnotationsAreReadStrictly)
{
  const std::string head = "TopoRoot Annotation File\nStem path:\n0 1\nRoots:\n";
  EXPECT_EQ(readTopoRootAnnotations(writeFile("a.txt", head + "1\n1 2\n"), 3).roots.size(), 1u);
  auto error = [&](const std::string& name, const std::string& text) {
    try
    {
      readTopoRootAnnotations(writeFile(name, text), 3);
    }
    catch (const std::runtime_error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  // A level of 2e9 made the reader's per-level table 2e9 rows long.
  EXPECT_NE(error("huge.txt", head + "2000000000\n1 2\n").find("root's level"), std::string::npos);
  EXPECT_NE(error("nanlevel.txt", head + "nan\n1 2\n").find("root's level"), std::string::npos);
  EXPECT_NE(error("neg.txt", head + "-1\n1 2\n").find("root's level"), std::string::npos);
  EXPECT_NE(error("id.txt", head + "1\n1 abc 2\n").find("'abc' in a list of vertex ids"), std::string::npos);
  EXPECT_NE(error("range.txt", head + "1\n1 7\n").find("refers to vertex 7"), std::string::npos);
}

TEST(XmlNesting, DepthOfTagsNotOfTextCommentsOrAttributes)
{
  const std::string path = writeFile("nesting.xml",
    "<?xml version=\"1.0\"?>\n<!DOCTYPE a>\n<!-- <b><b><b> -->\n<a k=\"x>y\" j='<c>'>\n"
    "  <b/><b><c><![CDATA[<d><d><d>]]]></c></b>\n  <e><f/></e>\n</a>\n");
  const XmlNesting n = scanXmlNesting(path, 100);
  EXPECT_TRUE(n.readable);
  EXPECT_FALSE(n.exceeded);
  EXPECT_EQ(n.depth, 3);    // a > b > c, and a > e > f
  EXPECT_EQ(n.elements, 6); // a, b, b, c, e, f
  std::string deep;
  for (int k = 0; k < 5000; ++k)
    deep += "<r>";
  const XmlNesting d = scanXmlNesting(writeFile("deep.xml", deep), 1000);
  EXPECT_TRUE(d.exceeded);
  EXPECT_EQ(d.depth, 1000);
  EXPECT_FALSE(scanXmlNesting(writeFile("missing-dir/none.xml", ""), 10).readable);
}

TEST(VolumeFileChecks, LegitimateVariantsPass)
{
  // MetaImage: a separate raw file with a header to skip, or read from its end.
  writeFile("skip.raw", std::string(16, 'h') + std::string(27, '\1'));
  EXPECT_EQ(checkMetaImageHeader(writeFile("skip.mhd",
              "NDims = 3\nDimSize = 3 3 3\nElementType = MET_UCHAR\nHeaderSize = 16\n"
              "ElementDataFile = toporoot-hostile-skip.raw\n")),
    "");
  EXPECT_EQ(checkMetaImageHeader(writeFile("end.mhd",
              "NDims = 3\nDimSize = 3 3 3\nElementType = MET_UCHAR\nHeaderSize = -1\n"
              "ElementDataFile = toporoot-hostile-skip.raw\n")),
    "");
  // LOCAL data with a trailing newline; compressed data is ITK's to size.
  EXPECT_EQ(checkMetaImageHeader(writeFile("local.mha",
              "NDims = 2\nDimSize = 2 2\nElementType = MET_SHORT\nElementDataFile = LOCAL\n" + std::string(8, '\2') +
                "\n")),
    "");
  // Compressed data is inflated and counted (legitimate streams pass in
  // test_hostile.py, which has zlib at hand): two bytes are no zlib stream.
  EXPECT_NE(checkMetaImageHeader(writeFile("zip.mha",
              "NDims = 3\nDimSize = 9 9 9\nElementType = MET_UCHAR\nCompressedData = True\nElementDataFile = LOCAL\n"
              "xx")).find("the file is truncated"),
    std::string::npos);
  // NRRD: a detached header, and an attached one with comments and key/values.
  writeFile("data.raw", std::string(8, '\1'));
  EXPECT_EQ(checkNrrdHeader(writeFile("detached.nhdr",
              "NRRD0004\n# made by hand\ntype: uint8\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
              "data file: toporoot-hostile-data.raw")),
    "");
  EXPECT_EQ(checkNrrdHeader(writeFile("attached.nrrd",
              "NRRD0005\r\ntype: short\r\ndimension: 2\r\nsizes: 2 2\r\nkey:=value\r\nencoding: raw\r\n\r\n" +
                std::string(8, '\3'))),
    "");
  EXPECT_NE(checkNrrdHeader(writeFile("detached-short.nhdr",
              "NRRD0004\ntype: uint16\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: toporoot-hostile-data.raw\n")),
    "");
  // Memory: the message names the size and this machine's memory.
  EXPECT_EQ(checkImageFitsMemory(100, 100, 100, 1), "");
  const std::string big = checkImageFitsMemory(1e5, 1e5, 1e5, 2);
  EXPECT_NE(big.find("not enough memory for a 100000x100000x100000 image (1e+15 voxels, about 2e+06 GB"),
    std::string::npos)
    << big;
}

TEST(HostileTimeLimits, InfinityIsNoLimitNaNAndNegativeAreRefused)
{
  using Clock = std::chrono::steady_clock;
  EXPECT_EQ(deadlineAfter(std::numeric_limits<double>::infinity()), Clock::time_point::max());
  // 1e10 s wrapped into the past when cast to microseconds in int64.
  EXPECT_GT(deadlineAfter(1e10), Clock::now() + std::chrono::hours(24 * 365));
  EXPECT_GT(deadlineAfter(1e300), Clock::now() + std::chrono::hours(24 * 365));
  const auto soon = deadlineAfter(0.5);
  EXPECT_GT(soon, Clock::now());
  EXPECT_LT(soon, Clock::now() + std::chrono::seconds(1));
  EXPECT_THROW(deadlineAfter(std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
  EXPECT_THROW(deadlineAfter(-1), std::invalid_argument);
}

TEST(Parallel, ExceptionsReachTheCallerAndCountsArePerThread)
{
  setWorkerCount(4);
  std::vector<int> seen(1000, 0);
  try
  {
    parallelFor(1000, [&](int64_t b, int64_t e) {
      for (int64_t i = b; i < e; ++i)
        seen[static_cast<size_t>(i)] = 1;
      if (b <= 700 && 700 < e)
        throw std::runtime_error("chunk with 700");
    });
    ADD_FAILURE() << "no exception reached the caller";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "chunk with 700"); // was std::terminate
  }
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 1000) << "every chunk ran to its end";
  // Two threads with two counts: each keeps its own, and its workers take it.
  std::vector<int> inside(2, 0), after(2, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < 2; ++k)
    threads.emplace_back([&, k] {
      setWorkerCount(k + 2);
      for (int round = 0; round < 200; ++round)
        parallelFor(8, [&](int64_t, int64_t) { inside[k] = workerCount(); });
      after[k] = workerCount();
    });
  for (auto& t : threads)
    t.join();
  EXPECT_EQ(after, std::vector<int>({ 2, 3 }));
  EXPECT_EQ(inside, std::vector<int>({ 2, 3 }));
  EXPECT_EQ(workerCount(), 4) << "this thread's count is its own";
  setWorkerCount(0);
}

// The loop the labelling solver runs its pieces in: every item once; the
// progress sink called only from the calling thread; an abort asked there
// reaches the workers, which stop taking items; a failure in an item reaches
// the caller (not the aborts it causes in the others).
TEST(Parallel, ItemsOnWorkersProgressAndAbortOnTheCaller)
{
  class Recorder : public ProgressSink
  {
  public:
    std::thread::id owner = std::this_thread::get_id();
    std::atomic<int> foreignCalls{ 0 };
    std::atomic<int> updates{ 0 };
    std::atomic<bool> abortAfterFirst{ false };
    std::vector<double> values; // only ever written by the owner (checked)
    void update(double fraction) override
    {
      foreignCalls += std::this_thread::get_id() != this->owner;
      ++this->updates;
      if (std::this_thread::get_id() == this->owner)
        this->values.push_back(fraction);
    }
    bool abortRequested() override
    {
      foreignCalls += std::this_thread::get_id() != this->owner;
      return this->abortAfterFirst && this->updates > 1;
    }
  };
  setWorkerCount(3);
  Recorder sink;
  const ProgressRange progress(&sink, 0, 1);
  std::vector<std::atomic<int>> calls(500);
  parallelForEach(500, progress, [&](int64_t i, const ProgressRange& own) {
    own.checkAbort(); // never the caller's sink
    for (int k = 1; k <= 4; ++k)
    {
      own.update(0.25 * k); // gathered: the item's share
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    ++calls[static_cast<size_t>(i)];
  });
  for (const auto& c : calls)
    ASSERT_EQ(c.load(), 1);
  EXPECT_EQ(sink.foreignCalls.load(), 0);
  ASSERT_GE(sink.values.size(), 2u) << "progress is reported while the items run";
  EXPECT_TRUE(std::is_sorted(sink.values.begin(), sink.values.end())) << "progress never goes back";
  EXPECT_GT(sink.values.back(), 0.5);
  EXPECT_LE(sink.values.back(), 1.0);

  // An abort: items that are slow enough for the caller to notice it.
  sink.abortAfterFirst = true;
  std::atomic<int> started{ 0 };
  EXPECT_THROW(parallelForEach(400, progress,
                 [&](int64_t, const ProgressRange& own) {
                   ++started;
                   for (int k = 0; k < 40; ++k)
                   {
                     std::this_thread::sleep_for(std::chrono::milliseconds(1));
                     own.checkAbort();
                   }
                 }),
    Aborted);
  EXPECT_LT(started.load(), 400) << "the workers went on after the abort";
  EXPECT_EQ(sink.foreignCalls.load(), 0);

  // A failure: the first reaches the caller, whatever the others threw after.
  Recorder quiet;
  try
  {
    parallelForEach(50, ProgressRange(&quiet, 0, 1), [&](int64_t i, const ProgressRange& own) {
      if (i == 7)
        throw std::runtime_error("item 7");
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      own.checkAbort();
    });
    ADD_FAILURE() << "no exception reached the caller";
  }
  catch (const std::runtime_error& e)
  {
    EXPECT_STREQ(e.what(), "item 7");
  }
  // One worker: the items run in order on the caller, with its own sink.
  setWorkerCount(1);
  std::vector<int64_t> order;
  parallelForEach(5, ProgressRange(&quiet, 0, 1), [&](int64_t i, const ProgressRange&) { order.push_back(i); });
  EXPECT_EQ(order, std::vector<int64_t>({ 0, 1, 2, 3, 4 }));
  setWorkerCount(0);
}

TEST(HostileHierarchy, HugeLevelIsRefusedBeforeAllocating)
{
  RootSkeleton s;
  s.points = { { 0, 0, 0 }, { 0, 0, 1 }, { 1, 0, 1 } };
  s.radius = { 1, 1, 0.5 };
  s.polylines = { { 0, 1 }, { 1, 2 } };
  HierarchyResult h;
  h.roots = { { 0, -1, 0, { 0, 1 } }, { 1, 0, 2000000000, { 1, 2 } } };
  h.stems = 1;
  h.levels = 2000000000;
  h.level = { 0, 0, 2000000000 };
  h.rootId = { 0, 0, 1 };
  try
  {
    computeRootTraits(s, h);
    ADD_FAILURE() << "a level of 2e9 was taken";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("levels run from 0 (stem) to 1000"), std::string::npos) << e.what();
  }
  h.roots[1].level = h.levels = 2;
  h.level[2] = 2;
  EXPECT_EQ(computeRootTraits(s, h).levels.size(), 5u); // stem, nodal, lateral 1, laterals, all roots
}
