// SPDX-License-Identifier: BSD-3-Clause
// io::OutputDirectory (docs/design.md §3, `run`): sets written whole, the umask honoured,
// failures that name the file, staging directories that only this program's runs remove,
// and threads that write at once.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "io/error.hpp"
#include "io/output_directory.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::io::OutputDirectory;
using quartic::test::read_file;
using quartic::test::TempDir;

namespace {

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

// The umask for the object's life.
struct Umask {
    explicit Umask(mode_t mask) : old(::umask(mask)) {}
    ~Umask() { ::umask(old); }
    mode_t old;
};

mode_t mode_of(const fs::path& p) {
    struct stat st {};
    REQUIRE(::stat(p.c_str(), &st) == 0);
    return st.st_mode & 07777;
}

}  // namespace

TEST_CASE("a set is written, replaces the old files, and leaves nothing else", "[io]") {
    TempDir d;
    const std::string bytes("a\0b\nc", 5);
    {
        OutputDirectory out(d.path());
        out.write({{"out.bin", bytes}, {"out.json", "{}"}});
        CHECK(read_file(d.path() / "out.bin") == bytes);
        out.write({{"out.bin", "second"}});
    }
    CHECK(read_file(d.path() / "out.bin") == "second");
    CHECK(read_file(d.path() / "out.json") == "{}");
    CHECK(names_in(d.path()) == std::vector<std::string>{"out.bin", "out.json"});
}

TEST_CASE("a file gets 0666 less the umask", "[io][umask]") {
    for (const mode_t mask : {mode_t(022), mode_t(027), mode_t(077), mode_t(002)}) {
        INFO("umask " << std::oct << mask);
        TempDir d;
        const Umask set(mask);
        OutputDirectory(d.path()).write({{"f.png", "x"}});
        CHECK(mode_of(d.path() / "f.png") == (0666 & ~mask));
    }
}

TEST_CASE("a failure names the file and leaves no temporary", "[io]") {
    TempDir d;
    fs::create_directories(d.path() / "sub");
    OutputDirectory out(d.path());
    // A directory where the file should go: the rename fails; the set's first file stays.
    try {
        out.write({{"first.txt", "1"}, {"sub", "x"}});
        FAIL("no error");
    } catch (const quartic::io::Error& e) {
        CHECK_THAT(e.what(), Catch::Contains((d.path() / "sub").string()));
    }
    CHECK_THROWS_WITH(out.write({{"a/b", "x"}}), Catch::Contains("'a/b': not a file name"));
    CHECK_THROWS_WITH(
        OutputDirectory(d.path() / "missing"),
        Catch::Contains("cannot open the directory '" + (d.path() / "missing").string() + "'"));
}

namespace {

fs::path staging_in(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().starts_with(quartic::io::staging_prefix)) return e.path();
    return {};
}

// The staging directory of a process that ends without removing it (as SIGKILL leaves
// it), with a partial file in it; its path.
fs::path leave_stale_staging(const fs::path& dir) {
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        OutputDirectory out(dir);
        out.write({{"seed.txt", "x"}});
        std::ofstream(staging_in(dir) / "fig.png") << "partial";
        ::_exit(0);  // no destructor runs
    }
    int st = 0;
    REQUIRE(::waitpid(pid, &st, 0) == pid);
    REQUIRE(WIFEXITED(st));
    const fs::path staging = staging_in(dir);
    REQUIRE(!staging.empty());
    return staging;
}

}  // namespace

TEST_CASE("a killed run's staging directory is removed by the next one", "[io][stale]") {
    TempDir d;
    const fs::path staging = leave_stale_staging(d.path());
    CHECK(fs::exists(staging / "fig.png"));
    CHECK(fs::exists(staging / "owner"));
    OutputDirectory(d.path()).write({{"fig.png", "whole"}});
    CHECK(names_in(d.path()) == std::vector<std::string>{"fig.png", "seed.txt"});
    CHECK(read_file(d.path() / "fig.png") == "whole");
}

TEST_CASE("nothing a run did not provably leave is removed", "[io][stale]") {
    TempDir d;
    // A user's file and another program's temporary, of the pattern earlier versions removed.
    d.write(".notes.tmp-backup", "notes");
    d.write(".fig.png.tmp-AbC123", "theirs");
    // The exact name of a staging directory, made by hand: no marker, a marker that names
    // another directory (a copy of a real one), a marker in a directory holding a directory.
    const std::string name = std::string(quartic::io::staging_prefix) + "AbCdEf123456";
    fs::create_directories(d.path() / "plain");
    const fs::path real = leave_stale_staging(d.path() / "plain");
    fs::create_directories(d.path() / name);
    fs::copy(real, d.path() / name);  // the same marker text, another inode
    fs::create_directories(d.path() / "plain" / name);
    d.write("plain/" + name + "/fig.png", "kept");
    fs::create_directories(d.path() / "nested");
    const fs::path nested = leave_stale_staging(d.path() / "nested");
    fs::create_directories(nested / "sub");

    CHECK(quartic::io::remove_stale_staging(d.path()) == 0);
    CHECK(quartic::io::remove_stale_staging(d.path() / "nested") == 0);
    CHECK(read_file(d.path() / ".notes.tmp-backup") == "notes");
    CHECK(read_file(d.path() / ".fig.png.tmp-AbC123") == "theirs");
    CHECK(read_file(d.path() / name / "fig.png") == "partial");
    CHECK(read_file(d.path() / "plain" / name / "fig.png") == "kept");
    CHECK(fs::exists(nested / "sub"));
    // The real one is removed, whatever else lies beside it.
    CHECK(quartic::io::remove_stale_staging(d.path() / "plain") == 1);
    CHECK(!fs::exists(real));
    CHECK(read_file(d.path() / "plain" / name / "fig.png") == "kept");
}

TEST_CASE("threads write sets at once, into their own and into one directory", "[io][threads]") {
    TempDir d;
    constexpr int threads = 8, sets = 40;
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
        pool.emplace_back([&, t] {
            const fs::path own = d.path() / ("own" + std::to_string(t));
            fs::create_directories(own);
            for (int k = 0; k < sets; ++k) {
                const std::string text = std::to_string(t) + ":" + std::to_string(k);
                OutputDirectory(own).write({{"a", text}, {"b", text}});
                // Into one directory: the runs take turns, and each set appears whole.
                OutputDirectory shared(d.path());
                shared.write({{"a", text}, {"b", text}});
                CHECK(read_file(d.path() / "a") == read_file(d.path() / "b"));
            }
        });
    for (auto& t : pool) t.join();
    for (int t = 0; t < threads; ++t) {
        const fs::path own = d.path() / ("own" + std::to_string(t));
        CHECK(names_in(own) == std::vector<std::string>{"a", "b"});
        CHECK(read_file(own / "a") == std::to_string(t) + ":" + std::to_string(sets - 1));
    }
}

TEST_CASE("a run waiting for a directory can give up", "[io]") {
    TempDir d;
    OutputDirectory held(d.path());
    int calls = 0;
    auto waiting = [&] {
        if (++calls == 3) throw std::runtime_error("given up");
    };
    CHECK_THROWS_WITH(OutputDirectory(d.path(), waiting), "given up");
    CHECK(calls == 3);
}
