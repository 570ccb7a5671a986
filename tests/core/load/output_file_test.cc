// Output files: written whole or not at all, failures reported with the
// reason, and the usage check that no output lands on an input.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/load/output_file.h"

namespace pddl::core {
namespace {

namespace fs = std::filesystem;

class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("output_file_test_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string read(const std::string& p) {
    std::ifstream f(p);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

auto text(const std::string& t) {
  return [t](std::ostream& out) { out << t; };
}

TEST_F(OutputFile, ReplacesTheOldFileWholeAndLeavesNoTemporary) {
  std::ofstream(path("p.plan")) << std::string(100000, 'x');
  EXPECT_EQ(write_output_file(path("p.plan"), text("0.000: (a)\n")), "");
  EXPECT_EQ(read(path("p.plan")), "0.000: (a)\n");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputFile, KeepsTheModeOfTheFileItReplaces) {
  std::ofstream(path("p.plan")) << "old";
  chmod(path("p.plan").c_str(), 0640);
  ASSERT_EQ(write_output_file(path("p.plan"), text("new")), "");
  struct stat st {};
  ASSERT_EQ(stat(path("p.plan").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST_F(OutputFile, FollowsASymbolicLinkAndKeepsIt) {
  std::ofstream(path("real.plan")) << "old";
  fs::create_symlink(path("real.plan"), path("link.plan"));
  ASSERT_EQ(write_output_file(path("link.plan"), text("new")), "");
  EXPECT_TRUE(fs::is_symlink(path("link.plan")));
  EXPECT_EQ(read(path("real.plan")), "new");
}

TEST_F(OutputFile, AMissingFolderIsNamed) {
  EXPECT_EQ(write_output_file(path("none/p.plan"), text("x")),
            "cannot write '" + path("none/p.plan") + "': the folder '" + path("none") + "' does not exist");
}

TEST_F(OutputFile, ADirectoryIsRefused) {
  EXPECT_EQ(write_output_file(dir_.string(), text("x")), "cannot write '" + dir_.string() + "': it is a directory");
}

TEST_F(OutputFile, AFullDeviceIsAFailure) {
  EXPECT_EQ(write_output_file("/dev/full", text("x")), "cannot write '/dev/full': No space left on device");
}

TEST_F(OutputFile, ADeviceIsWrittenInPlaceNotReplaced) {
  EXPECT_EQ(write_output_file("/dev/null", text("x")), "");
  struct stat st {};
  ASSERT_EQ(stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(OutputFile, ALargeOutputIsWrittenWhole) {
  std::string big(3 << 20, 'y');  // several buffer loads
  ASSERT_EQ(write_output_file(path("big"), text(big)), "");
  EXPECT_EQ(read(path("big")).size(), big.size());
}

TEST_F(OutputFile, CopyReplacesTheTarget) {
  std::ofstream(path("src")) << "png bytes";
  EXPECT_EQ(copy_to_output_file(path("src"), path("fig.png")), "");
  EXPECT_EQ(read(path("fig.png")), "png bytes");
}

TEST_F(OutputFile, TemporaryFileIsPrivateAndRemoved) {
  std::string p;
  {
    TemporaryFile t("plot", ".svg");
    p = t.path();
    ASSERT_FALSE(p.empty());
    EXPECT_TRUE(fs::exists(p));
    EXPECT_EQ(p.substr(p.size() - 4), ".svg");
  }
  EXPECT_FALSE(fs::exists(p));
}

TEST_F(OutputFile, AnOutputOnAnInputIsAUsageError) {
  std::ofstream(path("d.pddl")) << "(define)";
  EXPECT_EQ(check_output_paths({{"domain", path("d.pddl")}}, {{"--plan-out", path("d.pddl")}}),
            "--plan-out '" + path("d.pddl") + "' is the domain file; refusing to overwrite an input");
  // Another spelling of the same file, and a hard link to it.
  fs::create_directories(path("sub"));
  EXPECT_NE(check_output_paths({{"domain", path("d.pddl")}}, {{"--json", path("sub/../d.pddl")}}), "");
  fs::create_hard_link(path("d.pddl"), path("alias"));
  EXPECT_NE(check_output_paths({{"domain", path("d.pddl")}}, {{"--json", path("alias")}}), "");
  EXPECT_EQ(check_output_paths({{"domain", path("d.pddl")}}, {{"--json", path("other")}}), "");
}

TEST_F(OutputFile, TwoOutputsOnOneFileAreAUsageError) {
  EXPECT_EQ(check_output_paths({}, {{"--plan-out", path("o")}, {"--json", path("o")}}),
            "--plan-out and --json name the same file '" + path("o") + "'; one would overwrite the other");
  // A device takes any number of outputs.
  EXPECT_EQ(check_output_paths({}, {{"--plan-out", "/dev/null"}, {"--json", "/dev/null"}}), "");
  EXPECT_EQ(check_output_paths({}, {{"--plan-out", ""}, {"--json", ""}}), "");
}

}  // namespace
}  // namespace pddl::core
