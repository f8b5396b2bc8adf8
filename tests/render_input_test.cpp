// `capsim render` on bad input: a clear message, exit status 2, no crash and
// no image (nor temporary file) left behind. Also the small parsers behind
// the command line.
#if __has_include("render_command.hpp")
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "frame_selection.hpp"
#include "output_path.hpp"
#include "render_command.hpp"
#include "render_options.hpp"
#include "ticks.hpp"

namespace fs = std::filesystem;
namespace r = capsim::render;

namespace {

struct Outcome {
  int status;
  std::string stderr_text;
};

Outcome render(std::vector<std::string> args) {
  args.insert(args.begin(), "render");
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  ::testing::internal::CaptureStderr();
  const int status = capsim::render_main(int(argv.size()), argv.data());
  return {status, ::testing::internal::GetCapturedStderr()};
}

class RenderInput : public ::testing::Test {
 protected:
  // A tiny run (2.5 um lattice, 40 steps, a few frames) is enough to be valid input.
  static void SetUpTestSuite() {
    std::string tmpl = (fs::path(::testing::TempDir()) / "capsim_render_input_XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
    const std::string cmd = std::string(CAPSIM_BINARY) + " run " + CAPSIM_SOURCE_DIR +
                            "/paper/scenes/validation.ini -o " + (dir_ / "run").string() +
                            " --set lattice.spacing=2.5e-6 --set run.max_steps=40 --set output.frame_interval=3e-8"
                            " --set output.observable_interval=1e-8 --threads 1 -q";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  void SetUp() override {
    out_dir_ = dir_ / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(out_dir_);
  }
  // Bad input must leave the output directory empty: no image, no temporary file.
  void TearDown() override {
    if (expect_empty_output_) {
      EXPECT_TRUE(fs::is_empty(out_dir_)) << "files left in " << out_dir_;
    }
  }

  static std::string run_file() { return (dir_ / "run" / "run.h5").string(); }
  std::string out_png() const { return (out_dir_ / "out.png").string(); }

  void expect_rejected(std::vector<std::string> args, const std::string& message) {
    const Outcome o = render(args);
    EXPECT_EQ(o.status, 2);
    EXPECT_NE(o.stderr_text.find(message), std::string::npos) << "stderr: " << o.stderr_text;
  }

  static fs::path dir_;
  fs::path out_dir_;
  bool expect_empty_output_ = true;
};
fs::path RenderInput::dir_;

TEST_F(RenderInput, MissingRunFile) { expect_rejected({(dir_ / "nope.h5").string(), "-o", out_png()}, "no such file"); }

TEST_F(RenderInput, TruncatedRunFile) {
  const fs::path cut = out_dir_ / "cut.h5";
  fs::copy_file(run_file(), cut);
  fs::resize_file(cut, fs::file_size(cut) / 2);
  const Outcome o = render({cut.string(), "-o", out_png()});
  fs::remove(cut);
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.stderr_text.find("truncated"), std::string::npos) << o.stderr_text;
}

TEST_F(RenderInput, NotAnHdf5File) {
  const fs::path junk = out_dir_ / "junk.h5";
  std::ofstream(junk) << "not hdf5\n";
  const Outcome o = render({junk.string(), "-o", out_png()});
  fs::remove(junk);
  EXPECT_EQ(o.status, 2);
  EXPECT_NE(o.stderr_text.find("not a readable HDF5 file"), std::string::npos) << o.stderr_text;
}

TEST_F(RenderInput, FrameOutOfRange) {
  expect_rejected({run_file(), "--frame", "999", "-o", out_png()}, "frame out of range");
  expect_rejected({run_file(), "--frames", "0:999", "-o", (out_dir_ / "f%d.png").string()}, "frame out of range");
  expect_rejected({run_file(), "--frame", "-1", "-o", out_png()}, "expected a frame number");
  expect_rejected({run_file(), "--displacement", "0.9", "-o", out_png()}, "outside the run");
}

TEST_F(RenderInput, UnknownViewOrField) {
  expect_rejected({run_file(), "--view", "front", "-o", out_png()}, "unknown view");
  expect_rejected({run_file(), "--color", "density", "-o", out_png()}, "unknown colour field");
  expect_rejected({run_file(), "--show", "water", "-o", out_png()}, "--show water");
  expect_rejected({run_file(), "--size", "10x10", "-o", out_png()}, "--size 10x10");
  expect_rejected({run_file(), "--bogus", "-o", out_png()}, "unrecognised option");
}

TEST_F(RenderInput, UnwritableOutput) {
  expect_rejected({run_file(), "-o", (out_dir_ / "no" / "such" / "dir.png").string()}, "does not exist");
  expect_rejected({run_file(), "-o", out_dir_.string()}, "is a directory");
  const fs::path file = dir_ / "a_file";
  std::ofstream(file) << "x";
  expect_rejected({run_file(), "-o", (file / "x.png").string()}, "does not exist");
}

TEST_F(RenderInput, SequenceNeedsANumberedPattern) {
  expect_rejected({run_file(), "--frames", "all", "-o", out_png()}, "numbered pattern");
  expect_rejected({run_file(), "--frames", "all", "-o", (out_dir_ / "f_%s.png").string()}, "at most one %d");
  expect_rejected({run_file(), "--frame", "0", "--frames", "all", "-o", out_png()}, "only one of");
}

TEST_F(RenderInput, GoodInputWritesOnlyTheImage) {
  expect_empty_output_ = false;
  const Outcome o = render({run_file(), "--size", "64x48", "-q", "-o", out_png()});
  EXPECT_EQ(o.status, 0) << o.stderr_text;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(out_dir_)) files.push_back(e.path().filename().string());
  EXPECT_EQ(files, std::vector<std::string>{"out.png"});
}

TEST(RenderParsing, FrameLists) {
  EXPECT_EQ(r::parse_frame_list("all", 3), (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_EQ(r::parse_frame_list("1:5:2", 9), (std::vector<std::size_t>{1, 3, 5}));
  EXPECT_EQ(r::parse_frame_list(":last:4", 9), (std::vector<std::size_t>{0, 4, 8}));
  EXPECT_EQ(r::parse_frame_list("7", 9), (std::vector<std::size_t>{7}));
  EXPECT_EQ(r::parse_frame("last", 9), 8u);
  EXPECT_THROW(r::parse_frame_list("5:2", 9), capsim::Error);
  EXPECT_THROW(r::parse_frame_list("0:4:0", 9), capsim::Error);
  EXPECT_EQ(r::frame_at_displacement(0.3, {0.0, 0.1, 0.28, 0.35}), 2u);
}

TEST(RenderParsing, OutputPatterns) {
  EXPECT_EQ(r::OutputPattern("d/frame_%04d.png").path_for(7), "d/frame_0007.png");
  EXPECT_EQ(r::OutputPattern("f%d_100%%.png").path_for(12), "f12_100%.png");
  EXPECT_FALSE(r::OutputPattern("out.png").numbered());
  EXPECT_THROW(r::OutputPattern("f_%d_%d.png"), capsim::Error);
}

TEST(RenderParsing, OptionValues) {
  EXPECT_EQ(r::parse_size("640x480").width, 640);
  EXPECT_DOUBLE_EQ(r::parse_displacement("30%"), 0.3);
  EXPECT_DOUBLE_EQ(r::parse_range("-50:2e3")->hi, 2000.0);
  EXPECT_FALSE(r::parse_range("auto"));
  EXPECT_THROW(r::parse_range("5:1"), capsim::Error);
}

TEST(RenderParsing, ColourBarTicks) {
  const r::Ticks t = r::nice_ticks(-130, 1480, 5);
  EXPECT_EQ(t.step, 500);
  EXPECT_EQ(t.values, (std::vector<double>{0, 500, 1000}));
  EXPECT_EQ(r::tick_label(-1500, 500), "\u22121500");
  EXPECT_EQ(r::tick_label(0.25, 0.05), "0.25");
}

}  // namespace
#endif
