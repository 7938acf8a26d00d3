#include "plucker/colmap/io/atomic_directory.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::ScratchDirectory;
using testing::WriteFile;

// Every entry under `directory` (relative path → contents; directories as "<dir>"), or {"<absent>"}.
std::map<std::string, std::string> Snapshot(const fs::path& directory) {
  if (!fs::exists(directory)) return {{"<absent>", ""}};
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(directory)) {
    const std::string name = entry.path().lexically_relative(directory).string();  // links not resolved
    files[name] = entry.is_directory() ? "<dir>" : ReadFile(entry.path().string());
  }
  return files;
}

// Hidden temporaries of `name` in `parent` (".<name>.tmp-*", ".<name>.old-*").
std::vector<std::string> Temporaries(const fs::path& parent, const std::string& name) {
  std::vector<std::string> found;
  for (const auto& entry : fs::directory_iterator(parent)) {
    const std::string entry_name = entry.path().filename().string();
    if (entry_name.rfind("." + name + ".tmp-", 0) == 0 || entry_name.rfind("." + name + ".old-", 0) == 0) {
      found.push_back(entry_name);
    }
  }
  return found;
}

DirectoryContents Unit(const std::string& tag, int files = 3) {
  DirectoryContents unit;
  for (int i = 0; i < files; ++i) {
    unit.files.push_back({"file" + std::to_string(i) + ".txt", tag + " " + std::to_string(i) + std::string(3000, 'x')});
  }
  // Like a model's files: a rewrite with fewer of them does not keep the others.
  unit.superseded = {"stale.txt"};
  for (int i = 0; i < 10; ++i) unit.superseded.push_back("file" + std::to_string(i) + ".txt");
  return unit;
}

std::map<std::string, std::string> Expected(const DirectoryContents& unit) {
  std::map<std::string, std::string> files;
  for (const FileContents& file : unit.files) files[file.path] = file.contents;
  return files;
}

TEST(AtomicDirectory, WritesAReplacementKeepingWhatItDidNotWrite) {
  const ScratchDirectory scratch;
  const fs::path dir = fs::path(scratch.path()) / "model";
  ASSERT_TRUE(WriteDirectoryAtomically(dir.string(), Unit("a", 4)).ok());
  EXPECT_EQ(Snapshot(dir), Expected(Unit("a", 4)));
  // A user's files beside the model, and a superseded one.
  WriteFile((dir / "notes.txt").string(), "mine");
  fs::create_directories(dir / "sub");
  WriteFile((dir / "sub" / "x").string(), "deep");
  fs::create_symlink("notes.txt", dir / "link");
  WriteFile((dir / "stale.txt").string(), "contradicts the new model");
  const Status status = WriteDirectoryAtomically(dir.string(), Unit("b", 2));
  ASSERT_TRUE(status.ok()) << status.message();
  std::map<std::string, std::string> expected = Expected(Unit("b", 2));
  expected["notes.txt"] = "mine";
  expected["sub"] = "<dir>";
  expected["sub/x"] = "deep";
  expected["link"] = "mine";
  EXPECT_EQ(Snapshot(dir), expected);  // file3.txt of "a" went with the old directory, stale.txt too
  EXPECT_TRUE(fs::is_symlink(dir / "link"));
  EXPECT_TRUE(Temporaries(scratch.path(), "model").empty());
}

TEST(AtomicDirectory, FollowsASymbolicLinkAndRefusesAFile) {
  const ScratchDirectory scratch;
  const fs::path real = fs::path(scratch.path()) / "real";
  ASSERT_TRUE(WriteDirectoryAtomically(real.string(), Unit("a")).ok());
  fs::create_directory_symlink(real, fs::path(scratch.path()) / "alias");
  ASSERT_TRUE(WriteDirectoryAtomically(scratch.File("alias"), Unit("b")).ok());
  EXPECT_TRUE(fs::is_symlink(scratch.File("alias")));
  EXPECT_EQ(Snapshot(real), Expected(Unit("b")));
  WriteFile(scratch.File("plain"), "x");
  const Status status = WriteDirectoryAtomically(scratch.File("plain"), Unit("c"));
  EXPECT_NE(status.message().find("plain: exists and is not a directory"), std::string::npos) << status.message();
  DirectoryContents bad = Unit("d");
  bad.files.push_back({"../escape", "x"});
  EXPECT_NE(WriteDirectoryAtomically(real.string(), bad).message().find("not a plain file name"), std::string::npos);
  EXPECT_EQ(Snapshot(real), Expected(Unit("b")));
}

// Kill the writer (SIGKILL, in a child process) at every step that touches the file system: a reader
// then finds the old directory or the complete new one, and the next writer removes the leftovers.
int g_kill_at = 0;
int g_steps = 0;
bool KillAtStep(internal::WriteStep, const std::string&) {
  if (++g_steps == g_kill_at) ::kill(::getpid(), SIGKILL);
  return true;
}
bool CountSteps(internal::WriteStep, const std::string&) {
  ++g_steps;
  return true;
}

void KillAtEveryStep(bool with_old) {
  const ScratchDirectory scratch;
  const fs::path dir = fs::path(scratch.path()) / "model";
  const DirectoryContents old_unit = Unit("old", 3);
  const DirectoryContents new_unit = Unit("new", 4);
  const DirectoryContents next_unit = Unit("next", 2);
  auto reset = [&] {
    fs::remove_all(dir);
    if (with_old) {
      ASSERT_TRUE(WriteDirectoryAtomically(dir.string(), old_unit).ok());
    }
  };
  reset();
  g_steps = 0;
  internal::WriteHook previous = internal::SetWriteHook(&CountSteps);
  ASSERT_TRUE(WriteDirectoryAtomically(dir.string(), new_unit).ok());
  internal::SetWriteHook(previous);
  const int steps = g_steps;
  ASSERT_GE(steps, 3 * 4 + 2);  // open, half, close per file; the temporary; the rename
  int killed = 0;
  for (int step = 1; step <= steps; ++step) {
    reset();
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      g_steps = 0;
      g_kill_at = step;
      internal::SetWriteHook(&KillAtStep);
      WriteDirectoryAtomically(dir.string(), new_unit);
      ::_exit(0);
    }
    int wait_status = 0;
    ASSERT_EQ(::waitpid(child, &wait_status, 0), child);
    killed += WIFSIGNALED(wait_status) && WTERMSIG(wait_status) == SIGKILL;
    const auto seen = Snapshot(dir);
    const auto old_state = with_old ? Expected(old_unit) : std::map<std::string, std::string>{{"<absent>", ""}};
    EXPECT_TRUE(seen == old_state || seen == Expected(new_unit)) << "killed at step " << step << " of " << steps;
    // The next writer succeeds and clears the dead writer's temporaries.
    ASSERT_TRUE(WriteDirectoryAtomically(dir.string(), next_unit).ok()) << step;
    EXPECT_EQ(Snapshot(dir), Expected(next_unit)) << step;
    EXPECT_TRUE(Temporaries(scratch.path(), "model").empty()) << "step " << step;
  }
  EXPECT_EQ(killed, steps);
}

TEST(AtomicDirectory, AKillAtEveryWriteAndRenameLeavesTheOldOrTheNewDirectory) { KillAtEveryStep(true); }
TEST(AtomicDirectory, AKillAtEveryStepOfAFirstWriteLeavesNothingOrTheNewDirectory) { KillAtEveryStep(false); }

int g_fail_at = 0;
bool FailAtStep(internal::WriteStep, const std::string&) { return ++g_steps != g_fail_at; }

TEST(AtomicDirectory, AFailureAtEveryStepLeavesTheOldDirectoryAndNoTemporary) {
  const ScratchDirectory scratch;
  const fs::path dir = fs::path(scratch.path()) / "model";
  ASSERT_TRUE(WriteDirectoryAtomically(dir.string(), Unit("old")).ok());
  WriteFile((dir / "kept.txt").string(), "k");
  std::map<std::string, std::string> old_state = Expected(Unit("old"));
  old_state["kept.txt"] = "k";
  int failures = 0;
  for (g_fail_at = 1;; ++g_fail_at) {
    g_steps = 0;
    internal::WriteHook previous = internal::SetWriteHook(&FailAtStep);
    const Status status = WriteDirectoryAtomically(dir.string(), Unit("new", 4));
    internal::SetWriteHook(previous);
    if (status.ok()) break;  // past the last step that can fail (removing the old one cannot)
    ++failures;
    EXPECT_NE(status.message().find("Input/output error"), std::string::npos) << status.message();
    EXPECT_NE(status.message().find(dir.string()), std::string::npos) << status.message();
    EXPECT_EQ(Snapshot(dir), old_state) << "failed at step " << g_fail_at;
    EXPECT_TRUE(Temporaries(scratch.path(), "model").empty()) << "step " << g_fail_at;
  }
  EXPECT_GE(failures, 3 * 4 + 3);
}

// A real write error (the file size limit, EFBIG, in a child process) is reported with the system's
// text and the file named, and changes nothing.
TEST(AtomicDirectory, ASystemWriteErrorNamesTheFileAndGivesTheSystemsText) {
  const ScratchDirectory scratch;
  const fs::path dir = fs::path(scratch.path()) / "model";
  ASSERT_TRUE(WriteDirectoryAtomically(dir.string(), Unit("old")).ok());
  int pipe_fds[2];
  ASSERT_EQ(::pipe(pipe_fds), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{1000, 1000};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const std::string message = WriteDirectoryAtomically(dir.string(), Unit("new")).message();
    const std::string single =
        WriteFilesAtomically({{scratch.File("evaluation.json"), std::string(5000, 'e')}}).message();
    const std::string both = message + "\n" + single;
    (void)!::write(pipe_fds[1], both.data(), both.size());
    ::_exit(0);
  }
  ::close(pipe_fds[1]);
  std::string messages;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof(buffer))) > 0;) messages.append(buffer, n);
  ::close(pipe_fds[0]);
  ::waitpid(child, nullptr, 0);
  EXPECT_NE(messages.find("model/file0.txt: writing it failed"), std::string::npos) << messages;
  EXPECT_NE(messages.find("File too large"), std::string::npos) << messages;
  EXPECT_NE(messages.find("evaluation.json: cannot write temporary file"), std::string::npos) << messages;
  EXPECT_EQ(Snapshot(dir), Expected(Unit("old")));
  EXPECT_FALSE(fs::exists(scratch.File("evaluation.json")));
  EXPECT_TRUE(Temporaries(scratch.path(), "model").empty());
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
