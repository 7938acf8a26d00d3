#include "plucker/colmap/io/directory_lock.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/colmap_test_util.h"

namespace plucker {
namespace colmap {
namespace {

using testing::ScratchDirectory;

TEST(DirectoryLock, ASecondWriterIsRefusedNamingTheFirst) {
  const ScratchDirectory scratch;
  const std::string dir = scratch.File("out");
  DirectoryLock first;
  ASSERT_TRUE(DirectoryLock::Acquire(dir, &first).ok());
  EXPECT_TRUE(first.held());
  DirectoryLock second;
  const Status refused = DirectoryLock::Acquire(dir, &second);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find(dir + " is being written by another plucker process (pid " +
                                   std::to_string(::getpid()) + ")"),
            std::string::npos)
      << refused.message();
  EXPECT_FALSE(second.held());
  first.Release();
  EXPECT_TRUE(DirectoryLock::Acquire(dir, &second).ok());
  EXPECT_EQ(LockFilePath(dir), scratch.File(".out.lock"));
}

TEST(DirectoryLock, AnotherProcessIsRefusedUntilTheHolderDiesEvenByKill9) {
  const ScratchDirectory scratch;
  const std::string dir = scratch.File("out");
  int ready[2];
  ASSERT_EQ(::pipe(ready), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    DirectoryLock lock;
    const bool ok = DirectoryLock::Acquire(dir, &lock).ok();
    (void)!::write(ready[1], ok ? "y" : "n", 1);
    for (;;) ::pause();
  }
  char c = 0;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  ASSERT_EQ(c, 'y');
  DirectoryLock lock;
  const Status refused = DirectoryLock::Acquire(dir, &lock);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("(pid " + std::to_string(child) + ")"), std::string::npos) << refused.message();
  ::kill(child, SIGKILL);
  ::waitpid(child, nullptr, 0);
  const Status acquired = DirectoryLock::Acquire(dir, &lock);
  EXPECT_TRUE(acquired.ok()) << acquired.message();
}

}  // namespace
}  // namespace colmap
}  // namespace plucker
