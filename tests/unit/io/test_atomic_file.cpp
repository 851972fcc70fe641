// SPDX-License-Identifier: MIT
#include "io/atomic_file.hpp"

#include "unit/io/temp_dir.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <stdexcept>

using namespace mpsfsi;
using mpsfsi::test::read_text;
using mpsfsi::test::TempDir;

// Fact: the string overload leaves exactly the given bytes (including NUL and no trailing
// newline) at the target, replaces an older file, and leaves no temporary behind.
TEST(AtomicFile, StringWriteReplacesTargetWithExactBytes) {
  TempDir dir;
  const auto target = dir.path() / "out.txt";
  write_file_atomically(target, std::string_view("old contents\n"));
  const std::string payload("new\0bytes", 9);
  write_file_atomically(target, payload);
  EXPECT_EQ(read_text(target), payload);
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"out.txt"});
}

// Fact: the callback overload renames what the callback wrote to its temporary path.
TEST(AtomicFile, CallbackWriteCommitsTheTemporary) {
  TempDir dir;
  const auto target = dir.path() / "data.bin";
  std::filesystem::path seen;
  write_file_atomically(target, [&](const std::filesystem::path& tmp) {
    seen = tmp;
    EXPECT_EQ(tmp.parent_path(), dir.path());  // same directory, so rename() is atomic
    EXPECT_TRUE(std::filesystem::exists(tmp));
    std::ofstream(tmp, std::ios::binary) << "written by name";
  });
  EXPECT_EQ(read_text(target), "written by name");
  EXPECT_FALSE(std::filesystem::exists(seen));
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"data.bin"});
}

// Fact: an exception in the middle of writing leaves the old target byte-for-byte intact and
// removes the temporary.
TEST(AtomicFile, ThrowingCallbackKeepsOldFileAndRemovesTemporary) {
  TempDir dir;
  const auto target = dir.path() / "keep.txt";
  write_file_atomically(target, std::string_view("precious"));
  EXPECT_THROW(write_file_atomically(target,
                                     [](const std::filesystem::path& tmp) {
                                       std::ofstream(tmp) << "half a fi";
                                       throw std::runtime_error("disk on fire");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_text(target), "precious");
  EXPECT_EQ(dir.listing(), std::vector<std::string>{"keep.txt"});
}

// Fact: a process killed mid-write (simulated by _exit in a forked child) never tears the target:
// it still holds the complete old contents.
TEST(AtomicFile, ProcessDeathMidWriteNeverTearsTarget) {
  TempDir dir;
  const auto target = dir.path() / "state.txt";
  write_file_atomically(target, std::string_view("complete old state"));
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    write_file_atomically(target, [](const std::filesystem::path& tmp) {
      std::ofstream out(tmp);
      out << "partial new st";
      out.flush();
      ::_exit(3);  // crash before the rename
    });
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3);
  EXPECT_EQ(read_text(target), "complete old state");
}

// Fact: a missing directory is reported with its name instead of silently writing elsewhere.
TEST(AtomicFile, MissingDirectoryIsAClearError) {
  TempDir dir;
  const auto target = dir.path() / "no_such_dir" / "x.txt";
  try {
    write_file_atomically(target, std::string_view("x"));
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_dir"), std::string::npos) << e.what();
  }
}
