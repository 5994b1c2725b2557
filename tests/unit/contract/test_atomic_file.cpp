// write_file_atomically: the target holds either its old or its new content, never a mixture,
// and no temporary survives a write, successful or not.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "contract/atomic_file.hpp"
#include "contract/error.hpp"

namespace {

namespace fs = std::filesystem;

class AtomicFile : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    folder_ = fs::temp_directory_path() / ("avs_atomic_file_" + std::to_string(::getpid()) + "_" + test);
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  static std::string read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void write_plain(const fs::path& file, const std::string& content) {
    std::ofstream(file, std::ios::binary) << content;
  }
  // Names of every entry of `folder`, to prove that no temporary was left behind.
  static std::set<std::string> entries(const fs::path& folder) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) names.insert(entry.path().filename().string());
    return names;
  }

  fs::path folder_;
};

TEST_F(AtomicFile, WritesContentAndLeavesNoTemporary) {
  const fs::path file = folder_ / "out.txt";
  contract::write_file_atomically(file, [](std::ostream& out) { out << "hello\n"; });
  EXPECT_EQ(read(file), "hello\n");
  EXPECT_EQ(entries(folder_), std::set<std::string>{"out.txt"});
}

TEST_F(AtomicFile, CreatesMissingParentFolders) {
  const fs::path file = folder_ / "a" / "b" / "c" / "out.txt";
  contract::write_file_atomically(file, [](std::ostream& out) { out << "deep"; });
  EXPECT_EQ(read(file), "deep");
}

TEST_F(AtomicFile, ReplacesExistingContent) {
  const fs::path file = folder_ / "out.txt";
  write_plain(file, "old content that is longer than the new one");
  contract::write_file_atomically(file, [](std::ostream& out) { out << "new"; });
  EXPECT_EQ(read(file), "new");
  EXPECT_EQ(entries(folder_), std::set<std::string>{"out.txt"});
}

TEST_F(AtomicFile, BinaryModeKeepsEveryByte) {
  const fs::path file = folder_ / "out.bin";
  std::string bytes;
  for (int value = 0; value < 256; ++value) bytes += static_cast<char>(value);
  contract::write_file_atomically(file, [&](std::ostream& out) { out.write(bytes.data(), bytes.size()); }, true);
  EXPECT_EQ(read(file), bytes);
}

TEST_F(AtomicFile, WriterThrowingMidwayKeepsOldContentAndRemovesTemporary) {
  const fs::path file = folder_ / "out.txt";
  write_plain(file, "old");
  const auto throwing_writer = [](std::ostream& out) {
    // Large enough to have gone through the stream buffer to the temporary on disk.
    out << std::string(1 << 20, 'x');
    throw std::runtime_error("writer gave up");
  };
  EXPECT_THROW(contract::write_file_atomically(file, throwing_writer), std::runtime_error);
  EXPECT_EQ(read(file), "old");
  EXPECT_EQ(entries(folder_), std::set<std::string>{"out.txt"});
}

TEST_F(AtomicFile, WriterExceptionPropagatesUnchanged) {
  const fs::path file = folder_ / "out.txt";
  const auto writer = [](std::ostream&) { throw contract::Error("field p = 3 values: expected 4"); };
  EXPECT_THROW(contract::write_file_atomically(file, writer), contract::Error);
  EXPECT_FALSE(fs::exists(file));
  EXPECT_TRUE(entries(folder_).empty());
}

TEST_F(AtomicFile, FailedStreamStateIsAnErrorAndKeepsOldContent) {
  const fs::path file = folder_ / "out.txt";
  write_plain(file, "old");
  const auto writer = [](std::ostream& out) {
    out << "partial";
    out.setstate(std::ios::badbit);  // what a failed write() leaves behind
  };
  try {
    contract::write_file_atomically(file, writer);
    FAIL() << "a bad stream must not be committed";
  } catch (const contract::Error& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
  EXPECT_EQ(read(file), "old");
  EXPECT_EQ(entries(folder_), std::set<std::string>{"out.txt"});
}

TEST_F(AtomicFile, ParentThatIsAFileIsAnErrorNamingTheFile) {
  write_plain(folder_ / "not_a_folder", "x");
  const fs::path file = folder_ / "not_a_folder" / "out.txt";
  try {
    contract::write_file_atomically(file, [](std::ostream& out) { out << "x"; });
    FAIL() << "expected contract::Error";
  } catch (const contract::Error& error) {
    EXPECT_NE(std::string(error.what()).find(file.string()), std::string::npos) << error.what();
  }
}

TEST_F(AtomicFile, RenameOntoAFolderFailsAndRemovesTemporary) {
  const fs::path file = folder_ / "occupied";
  fs::create_directories(file / "inside");
  try {
    contract::write_file_atomically(file, [](std::ostream& out) { out << "x"; });
    FAIL() << "expected contract::Error";
  } catch (const contract::Error& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find("rename"), std::string::npos) << message;
  }
  EXPECT_TRUE(fs::is_directory(file / "inside"));
  EXPECT_EQ(entries(folder_), std::set<std::string>{"occupied"});
}

TEST_F(AtomicFile, ConcurrentWritersNeverMixContent) {
  // Each thread writes its own full-length content; with unique temporaries the target is always
  // exactly one of them (a shared temporary would interleave or lose bytes).
  const fs::path file = folder_ / "shared.txt";
  constexpr int threads = 4;
  constexpr int writes_per_thread = 25;
  std::vector<std::string> contents;
  for (int thread = 0; thread < threads; ++thread) contents.push_back(std::string(100000, static_cast<char>('a' + thread)));

  const auto is_one_content = [&](const std::string& text) {
    return std::find(contents.begin(), contents.end(), text) != contents.end();
  };
  contract::write_file_atomically(file, [&](std::ostream& out) { out << contents[0]; });

  // A reader running alongside must only ever see a complete content.
  std::atomic<bool> writing{true};
  std::atomic<int> torn_reads{0};
  std::thread reader([&] {
    while (writing) {
      if (!is_one_content(read(file))) ++torn_reads;
    }
  });
  // An exception escaping a thread would terminate the test binary, so failures are counted.
  std::atomic<int> failed_writes{0};
  std::vector<std::thread> workers;
  for (int thread = 0; thread < threads; ++thread) {
    workers.emplace_back([&, thread] {
      for (int write = 0; write < writes_per_thread; ++write) {
        try {
          contract::write_file_atomically(file, [&](std::ostream& out) { out << contents[thread]; });
        } catch (const contract::Error&) {
          ++failed_writes;
        }
      }
    });
  }
  for (auto& worker : workers) worker.join();
  writing = false;
  reader.join();

  EXPECT_EQ(failed_writes, 0);
  EXPECT_EQ(torn_reads, 0);
  EXPECT_TRUE(is_one_content(read(file)));
  EXPECT_EQ(entries(folder_), std::set<std::string>{"shared.txt"});
}

}  // namespace
