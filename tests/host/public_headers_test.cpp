// The SDK's public headers (sdk/include and the generated ones in the build tree) expose no
// allocator type, no SIMD kernel switch or read of the environment, no
// resize_for_overwrite, and no class with private data other than one pimpl pointer: what a
// lab compiles against must not change layout with the SDK's internals (issue 8, part 2).
// The scanner itself is checked on excerpts of the SDK 0.2 headers that had each leak.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "header_surface.hpp"
#include "support/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using kinelab::test::host::header_surface_findings;

std::vector<fs::path> public_headers() {
  std::vector<fs::path> out;
  // The core and toolkit (sdk/include) and the render library (sdk/render/include), as
  // written and as generated in the build tree.
  for (const auto& root : {kinelab::test::source_dir() / "sdk" / "include", kinelab::test::binary_dir() / "sdk" / "include",
                           kinelab::test::source_dir() / "sdk" / "render" / "include",
                           kinelab::test::binary_dir() / "sdk" / "render" / "include"})
    if (fs::exists(root))
      for (const auto& e : fs::recursive_directory_iterator(root))
        if (e.is_regular_file() && e.path().extension() == ".hpp") out.push_back(e.path());
  return out;
}

std::vector<std::string> findings(const std::string& text) { return header_surface_findings("x.hpp", text); }

TEST(PublicHeaders, ExposeNoAllocatorKernelSwitchOrPrivateLayout) {
  const auto headers = public_headers();
  // The core, data/, math/, io/ and the three generated headers: far more than 30.
  ASSERT_GT(headers.size(), 30u);
  bool saw_generated = false;
  bool saw_render = false;
  std::vector<std::string> all;
  for (const auto& h : headers) {
    saw_generated = saw_generated || h.filename() == "toolkit_export.hpp";
    saw_render = saw_render || h.filename() == "axonometric.hpp";
    for (auto& f : header_surface_findings(h.string(), kinelab::test::read_file(h))) all.push_back(std::move(f));
  }
  EXPECT_TRUE(saw_generated) << "the generated headers (build tree sdk/include) were not scanned";
  EXPECT_TRUE(saw_render) << "the render library's headers (sdk/render/include) were not scanned";
  EXPECT_EQ(all, std::vector<std::string>{});
}

// SDK 0.2's io/csv_table.hpp and io/uninitialized_allocator.hpp.
TEST(PublicHeaderScanner, FindsAnAllocatorType) {
  const auto f = findings(
      "template <class T>\n"
      "class UninitializedAllocator : public std::allocator<T> {\n"
      " public:\n"
      "  template <class U> void construct(U* p) { ::new (static_cast<void*>(p)) U; }\n"
      "};\n"
      "struct CsvTable {\n"
      "  std::vector<double, UninitializedAllocator<double>> values;\n"
      "};\n");
  ASSERT_EQ(f.size(), 3u) << ::testing::PrintToString(f);
  EXPECT_EQ(f[0], "x.hpp:2: allocator type 'UninitializedAllocator'");
  EXPECT_EQ(f[1], "x.hpp:2: allocator type 'allocator'");
  EXPECT_EQ(f[2], "x.hpp:7: allocator type 'UninitializedAllocator'");
}

// SDK 0.2's math/dlt.hpp declared the switch and documented its environment variable.
TEST(PublicHeaderScanner, FindsAKernelSwitchAndItsEnvironmentVariable) {
  const auto f = findings(
      "/// narrower one named by the environment variable KINELAB_TRIANGULATION_KERNEL (auto,\n"
      "KINELAB_SDK_EXPORT std::string_view triangulation_kernel();\n");
  ASSERT_EQ(f.size(), 2u) << ::testing::PrintToString(f);
  EXPECT_EQ(f[0], "x.hpp:2: kernel switch 'triangulation_kernel'");
  EXPECT_EQ(f[1], "x.hpp:1: kernel switch (environment variable) 'KINELAB_TRIANGULATION_KERNEL'");
}

TEST(PublicHeaderScanner, FindsAReadOfTheEnvironment) {
  const auto f = findings("inline bool fast() {\n  return std::getenv(\"FAST\") != nullptr;\n}\n");
  EXPECT_EQ(f, std::vector<std::string>{"x.hpp:2: reads the environment: 'getenv'"});
}

// SDK 0.2's data/points3d.hpp.
TEST(PublicHeaderScanner, FindsResizeForOverwrite) {
  const auto f = findings(
      "struct Points3D {\n"
      "  FrameMatrix xyz_m;\n"
      "  void resize_for_overwrite(Eigen::Index frames) {\n"
      "    xyz_m.resize(frames, 3 * landmark_count());\n"
      "  }\n"
      "};\n");
  EXPECT_EQ(f, std::vector<std::string>{"x.hpp:3: uninitialised resize 'resize_for_overwrite'"});
}

// SDK 0.2's math/cubic_spline.hpp and io/csv_writer.hpp.
TEST(PublicHeaderScanner, FindsPrivateDataMembers) {
  const auto f = findings(
      "class KINELAB_SDK_EXPORT NaturalCubicSpline {\n"
      " public:\n"
      "  NaturalCubicSpline() = default;\n"
      "  std::size_t knots() const { return t_.size(); }\n"
      "\n"
      " private:\n"
      "  void factorise();\n"
      "  std::size_t interval(double x) const;\n"
      "\n"
      "  std::vector<double> t_, y_, m_;\n"
      "  std::vector<double> inv_h_;    // 1 / h_i per interval\n"
      "};\n"
      "class KINELAB_SDK_EXPORT CsvWriter {\n"
      " public:\n"
      "  void end_row() {\n"
      "    buffer_.push_back('\\n');\n"
      "    first_in_row_ = true;\n"
      "  }\n"
      " private:\n"
      "  void separate() {\n"
      "    if (!first_in_row_) buffer_.push_back(delimiter_);\n"
      "  }\n"
      "  std::ostream& out_;\n"
      "  std::string buffer_;\n"
      "  bool first_in_row_ = true;\n"
      "};\n");
  const std::vector<std::string> expected{
      "x.hpp:10: class NaturalCubicSpline has private data member 't_, y_, m_' (a public class may keep only one "
      "pimpl pointer private)",
      "x.hpp:11: class NaturalCubicSpline has private data member 'inv_h_' (a public class may keep only one pimpl "
      "pointer private)",
      "x.hpp:23: class CsvWriter has private data member 'out_' (a public class may keep only one pimpl pointer "
      "private)",
      "x.hpp:24: class CsvWriter has private data member 'buffer_' (a public class may keep only one pimpl pointer "
      "private)",
      "x.hpp:25: class CsvWriter has private data member 'first_in_row_' (a public class may keep only one pimpl "
      "pointer private)"};
  EXPECT_EQ(f, expected);
}

TEST(PublicHeaderScanner, FindsAPointerThatIsNoPimplAndASecondPimpl) {
  const auto f = findings(
      "class Table {\n"
      " private:\n"
      "  struct Impl;\n"
      "  std::unique_ptr<Impl> impl_;\n"
      "  std::unique_ptr<Impl> more_;\n"
      "  std::unique_ptr<double[]> values_;\n"
      "};\n"
      "struct Open {\n"
      "  int visible = 0;\n"
      " protected:\n"
      "  int hidden = 0;\n"
      "};\n");
  ASSERT_EQ(f.size(), 3u) << ::testing::PrintToString(f);
  EXPECT_EQ(f[0].rfind("x.hpp:5: class Table has private data member 'more_'", 0), 0u) << f[0];
  EXPECT_EQ(f[1].rfind("x.hpp:6: class Table has private data member 'values_'", 0), 0u) << f[1];
  EXPECT_EQ(f[2].rfind("x.hpp:11: struct Open has private data member 'hidden'", 0), 0u) << f[2];
}

TEST(PublicHeaderScanner, AcceptsPimplsPublicDataFunctionsAndNestedTypes) {
  const auto f = findings(
      "/// A std::allocator in a comment, a \"getenv\" in a string: neither is code.\n"
      "class KINELAB_TOOLKIT_EXPORT CsvTable : public Base {\n"
      " public:\n"
      "  std::string source;\n"
      "  std::size_t rows = 0;\n"
      "  enum class Type { null = 0, list };\n"
      "  template <class T> std::shared_ptr<const T> one(std::string_view name) const {\n"
      "    return nullptr;\n"
      "  }\n"
      "  CsvTable(const CsvTable&) = delete;\n"
      "  double at(std::size_t r) const { return values()[r]; }\n"
      " private:\n"
      "  friend CsvTable parse_csv(std::string_view text);\n"
      "  static constexpr int kRoom = 4;\n"
      "  void grow(std::size_t n);\n"
      "  struct Values;\n"
      "  std::unique_ptr<Values> values_;  // pimpl\n"
      "};\n"
      "class KINELAB_SDK_EXPORT ParamError : public Error {\n"
      " private:\n"
      "  struct Impl;\n"
      "  std::shared_ptr<const Impl> impl_;\n"
      "};\n"
      "struct Points3D {\n"
      "  Eigen::Matrix<std::uint8_t, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> cameras_used;\n"
      "  Eigen::Vector3d xyz = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());\n"
      "  int count{0};\n"
      "};\n");
  EXPECT_EQ(f, std::vector<std::string>{});
}

}  // namespace
