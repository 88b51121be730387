// The world's file edge fails with FileError, naming the file.
#include "common/whole_file.hpp"
#include "world/io/fire_log.hpp"
#include "world/io/link_script_file.hpp"
#include "world/io/trace_writer.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>

namespace swarm::world {
namespace {

const std::string missing_dir = "/nonexistent-swarm-test-dir";

TEST(WorldFiles, ATraceFileThatCannotBeCreatedIsAFileErrorNamingIt)
{
    try {
        TraceWriter trace(missing_dir + "/trace.tsv");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot create trace file " + missing_dir + "/trace.tsv: No such file or directory");
    }
}

TEST(WorldFiles, AFireLogThatCannotBeCreatedIsAFileErrorNamingIt)
{
    try {
        FireLog log(missing_dir + "/fire.jsonl");
        FAIL();
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot create fire log " + missing_dir + "/fire.jsonl: No such file or directory");
    }
}

TEST(WorldFiles, ALinkScriptThatCannotBeOpenedIsAFileErrorNamingIt)
{
    try {
        (void)read_link_script(missing_dir + "/links.txt", 4);
        FAIL();
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), missing_dir + "/links.txt: cannot open");
    }
}

// /dev/full fails every write with ENOSPC: a disk that is full.
const std::string full_disk = "/dev/full";

TEST(WorldFiles, ALineFileOnAFullDiskThrowsAFileErrorNamingItWhenItFlushes)
{
    LineFile log(full_disk, "event log");
    log.line("{\"tick\":0}");
    try {
        log.flush();
        FAIL() << "a write to a full disk went unnoticed";
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write event log /dev/full: No space left on device");
    }
}

// A file written whole (issue 24): a failed write named the file without a reason and left an
// empty one behind (a 0-byte config snapshot, a 0-byte key).
TEST(WorldFiles, AWholeFileIsReplacedOrLeftAsItWasWithTheReason)
{
    const auto dir = std::filesystem::temp_directory_path() / ("swarm_whole_file_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / "summary.json").string();
    write_whole_file(path, "old\n", "world summary");
    std::filesystem::create_directory(path + ".tmp"); // the write's own file cannot be made
    try {
        write_whole_file(path, "new\n", "world summary");
        ADD_FAILURE() << "a failed write went unnoticed";
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write world summary " + path + ": Is a directory");
    }
    std::ifstream old_file(path);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(old_file), {}), "old\n") << "the old file stays whole";
    std::filesystem::remove(path + ".tmp");
    write_whole_file(path, "new\n", "key", S_IRUSR | S_IWUSR);
    std::ifstream new_file(path);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(new_file), {}), "new\n");
    EXPECT_EQ(std::filesystem::status(path).permissions() & std::filesystem::perms::all,
              std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    try {
        write_whole_file(missing_dir + "/c.yaml", "x", "config");
        ADD_FAILURE();
    } catch (const FileError& e) {
        EXPECT_EQ(std::string(e.what()), "cannot write config " + missing_dir + "/c.yaml: No such file or directory");
    }
    std::filesystem::remove_all(dir);
}

TEST(WorldFiles, ALineFileOnAFullDiskThrowsAFileErrorWhenItCloses)
{
    LineFile log(full_disk, "event log");
    log.line("{\"tick\":0,\"final\":{}}");
    EXPECT_THROW(log.close(), FileError);
}

TEST(WorldFiles, TheTraceAndTheFireLogOnAFullDiskThrowAFileErrorWhenTheyFlush)
{
    TraceWriter trace(full_disk);
    trace.write(0, 1, Pose{}, Behaviour::detect_fire);
    EXPECT_THROW(trace.flush(), FileError);
    FireLog fire(full_disk);
    fire.write(WaterEvent{});
    EXPECT_THROW(fire.flush(), FileError);
}

std::string contents(const std::filesystem::path& path)
{
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

TEST(WorldFiles, AFlushedLineFileHoldsEveryWholeLineWhileItIsStillOpen)
{
    const auto path = std::filesystem::temp_directory_path() / ("line-file-test-" + std::to_string(::getpid()));
    {
        LineFile log(path.string(), "event log");
        log.line("{\"tick\":0}");
        log.line("{\"tick\":1}");
        EXPECT_EQ(contents(path), "") << "lines wait for the end of the tick";
        log.flush();
        EXPECT_EQ(contents(path), "{\"tick\":0}\n{\"tick\":1}\n") << "a kill -9 now loses nothing";
        log.line("{\"tick\":2}");
    }
    EXPECT_EQ(contents(path), "{\"tick\":0}\n{\"tick\":1}\n{\"tick\":2}\n");
    std::filesystem::remove(path);
}

TEST(WorldFiles, ALineFileOpenedToAppendKeepsItsLinesAndCutsOnlyATornLastOne)
{
    const auto path = std::filesystem::temp_directory_path() / ("line-file-append-" + std::to_string(::getpid()));
    std::ofstream(path) << "{\"tick\":0}\n{\"tick\":1}\n";
    {
        LineFile log(path.string(), "event log", LineFile::Append{});
        EXPECT_EQ(log.torn_bytes(), 0u);
        log.line("{\"tick\":2}");
    }
    EXPECT_EQ(contents(path), "{\"tick\":0}\n{\"tick\":1}\n{\"tick\":2}\n") << "appended, nothing truncated";
    // A last line without its newline is no line: cut, so that the next one does not run into it.
    std::ofstream(path, std::ios::app) << "{\"tick\":3,\"in";
    {
        LineFile log(path.string(), "event log", LineFile::Append{});
        EXPECT_EQ(log.torn_bytes(), 13u);
        log.line("{\"tick\":4}");
    }
    EXPECT_EQ(contents(path), "{\"tick\":0}\n{\"tick\":1}\n{\"tick\":2}\n{\"tick\":4}\n");
    // Longer than one read block, and a file that is all torn line.
    std::ofstream(path, std::ios::trunc) << std::string(10000, 'x');
    {
        LineFile log(path.string(), "event log", LineFile::Append{});
        EXPECT_EQ(log.torn_bytes(), 10000u);
    }
    EXPECT_EQ(contents(path), "");
    std::ofstream(path, std::ios::trunc) << "{}\n" + std::string(5000, 'y');
    {
        LineFile log(path.string(), "event log", LineFile::Append{});
        EXPECT_EQ(log.torn_bytes(), 5000u);
    }
    EXPECT_EQ(contents(path), "{}\n");
    std::filesystem::remove(path);
}

} // namespace
} // namespace swarm::world
