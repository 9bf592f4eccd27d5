// SPDX-License-Identifier: BSD-3-Clause
// How `run` writes its files (docs/design.md §3, `run`): it removes only the staging
// directories its own killed runs left (never a user's file of a similar name), its files
// honour the umask, and a full disk is an I/O error that names the file.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/inotify.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::run;
using quartic::test::read_file;
using quartic::test::TempDir;

namespace {

const std::string bin = QUARTIC_REPORT_BIN;
const std::string staging_prefix = ".quartic-report.tmp-";
// A hand-made directory of a staging directory's exact name (the test below).
const std::string forged = staging_prefix + "AbCdEf123456";

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

fs::path starter(const TempDir& d, const std::string& name) {
    return d.write(name + ".yaml", run({"new", "validation"}).out);
}

// The files of the staging directories in `dir` other than their markers (and the forged
// one).
std::vector<fs::path> staged_files(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().starts_with(staging_prefix) && e.is_directory() &&
            e.path().filename() != forged)
            for (const auto& f : fs::directory_iterator(e.path()))
                if (f.path().filename() != "owner") out.push_back(f.path());
    return out;
}

// Starts `quartic-report args` (stdout and stderr on /dev/null) and kills it with SIGKILL
// as soon as a file other than a marker appears in a staging directory of `dir`; true when
// one was still there after the kill.
bool kill_mid_write(const std::vector<std::string>& args, const fs::path& dir) {
    const int fd = ::inotify_init1(IN_CLOEXEC);
    REQUIRE(fd >= 0);
    REQUIRE(::inotify_add_watch(fd, dir.c_str(), IN_CREATE) >= 0);
    const pid_t pid = quartic::cli::test::spawn_quiet(args);
    alignas(inotify_event) char buf[8192];
    bool killed = false;
    for (int waited = 0; !killed && waited < 600;) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 100) <= 0) {
            ++waited;
            continue;
        }
        const ssize_t n = ::read(fd, buf, sizeof buf);
        for (ssize_t at = 0; at < n;) {
            const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
            const std::string name = e->len > 0 ? e->name : "";
            if (name.starts_with(staging_prefix))  // watch inside it too
                ::inotify_add_watch(fd, (dir / name).c_str(), IN_CREATE);
            else if (!name.empty() && name != "owner" && !killed) {
                ::kill(pid, SIGKILL);
                killed = true;
            }
            at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
        }
    }
    ::close(fd);
    int st = 0;
    REQUIRE(::waitpid(pid, &st, 0) == pid);
    return killed && WIFSIGNALED(st) && !staged_files(dir).empty();
}

}  // namespace

TEST_CASE("a run removes only the staging directories its killed runs left", "[outputs][stale]") {
    TempDir d;
    std::vector<std::string> args{"run"};
    for (int i = 0; i < 8; ++i) args.push_back(starter(d, "fig" + std::to_string(i)).string());
    const fs::path out = d.path() / "out";
    fs::create_directories(out);
    // A user's notes, another program's temporary of the pattern earlier versions removed,
    // and a hand-made directory of a staging directory's exact name.
    d.write("out/.notes.tmp-backup", "notes");
    d.write("out/.fig0.png.tmp-AbC123", "theirs");
    fs::create_directories(out / forged);
    d.write("out/" + forged + "/owner", "quartic-report staging directory, device 1 inode 2\n");
    d.write("out/" + forged + "/fig0.png", "theirs too");
    args.insert(args.end(), {"-o", out.string(), "--quiet", "--jobs", "1"});

    bool left = false;
    for (int attempt = 0; attempt < 10 && !left; ++attempt) left = kill_mid_write(args, out);
    REQUIRE(left);  // a genuine leftover of a killed run
    REQUIRE(run(args).status == 0);
    std::vector<std::string> expected{".fig0.png.tmp-AbC123", ".notes.tmp-backup", forged};
    for (int i = 0; i < 8; ++i)
        for (const char* ext : {".json", ".pdf", ".png"})
            expected.push_back("fig" + std::to_string(i) + ext);
    std::sort(expected.begin(), expected.end());
    CHECK(names_in(out) == expected);
    CHECK(read_file(out / ".notes.tmp-backup") == "notes");
    CHECK(read_file(out / ".fig0.png.tmp-AbC123") == "theirs");
    CHECK(read_file(out / forged / "fig0.png") == "theirs too");
}

TEST_CASE("the files honour the umask", "[outputs][umask]") {
    TempDir d;
    const fs::path exp = starter(d, "exp");
    for (const char* mask : {"022", "027", "077"}) {
        INFO("umask " << mask);
        const fs::path out = d.path() / (std::string("out") + mask);
        const std::string cmd = std::string("umask ") + mask + " && exec '" + bin + "' run '" +
                                exp.string() + "' -o '" + out.string() + "' --quiet" + " --html '" +
                                (out / "index.html").string() + "'";
        REQUIRE(std::system(cmd.c_str()) == 0);
        const mode_t want = 0666 & ~mode_t(std::strtol(mask, nullptr, 8));
        for (const auto& name : names_in(out)) {
            INFO(name);
            struct stat st {};
            REQUIRE(::stat((out / name).c_str(), &st) == 0);
            CHECK((st.st_mode & 07777) == want);
        }
    }
}

namespace {

// A 64 KiB tmpfs at `dir` while the object lives (root only; mounted false otherwise).
struct SmallDisk {
    explicit SmallDisk(const fs::path& dir) : dir(dir) {
        fs::create_directories(dir);
        mounted = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, "size=64k") == 0;
    }
    ~SmallDisk() {
        if (mounted) ::umount(dir.c_str());
    }
    fs::path dir;
    bool mounted = false;
};

}  // namespace

TEST_CASE("a full disk is an I/O error that names the file, and leaves nothing",
          "[outputs][disk]") {
    TempDir d;
    const fs::path exp = starter(d, "exp");
    const SmallDisk disk(d.path() / "small");
    const std::string target = (disk.dir / "exp.png").string();
    std::string err;
    int status = 0;
    if (disk.mounted) {
        const auto r = run({"run", exp.string(), "-o", disk.dir.string(), "--quiet"});
        status = r.status;
        err = r.err;
        CHECK(err ==
              "quartic-report run: cannot write '" + target + "': No space left on device\n");
    } else {  // not root: a file size limit fails the write alike (EFBIG)
        WARN("no tmpfs (not root): a file size limit stands in for a full disk");
        const std::string cmd = "trap '' XFSZ && ulimit -f 64 && exec '" + bin + "' run '" +
                                exp.string() + "' -o '" + disk.dir.string() + "' --quiet 2> '" +
                                (d / "err") + "'";
        const int st = std::system(cmd.c_str());
        status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
        err = read_file(d / "err");
        CHECK(err == "quartic-report run: cannot write '" + target + "': File too large\n");
    }
    CHECK(status == 1);
    CHECK(names_in(disk.dir).empty());
}
