// SPDX-License-Identifier: BSD-3-Clause
// The hardened contract of quartic-report (issue 11, docs/design.md §3): exit 3 for a
// comparison beyond its tolerance, failed writes to stdout/stderr as exit 1 (never an
// abort), no output that replaces an input, a special file or another output, sets of
// files that appear together and no temporary left by SIGINT/SIGTERM, flags refused up
// front, impossible bodies refused, and `check` refusing what `run` refuses.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/inotify.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <poll.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "run_binary.hpp"
#include "temp_dir.hpp"

namespace fs = std::filesystem;
using quartic::cli::test::lines;
using quartic::cli::test::run;
using quartic::test::read_file;
using quartic::test::TempDir;

namespace {

const std::string bin = QUARTIC_REPORT_BIN;
const std::string wick = QUARTIC_FIGURES "/figS1-wick.yaml";

std::string quoted(const std::string& s) {
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Runs `quartic-report ARGS REDIRECTIONS` through sh; the exit status (or 128 + N, as
// the shell reports a signal; an abort is 134).
int shell_status(const std::string& args, const std::string& redirections) {
    const std::string cmd = quoted(bin) + " " + args + " " + redirections;
    const int st = std::system(("sh -c " + quoted(cmd)).c_str());
    REQUIRE(WIFEXITED(st));
    return WEXITSTATUS(st);
}

std::vector<std::string> names_in(const fs::path& dir) {
    std::vector<std::string> out;
    if (!fs::exists(dir)) return out;
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

const char* validation_text = R"(kind: validation
title: TITLE
tolerance: TOL
cases:
  - {sigma: 1, gamma: 1, epsilon: 0.5}
  - {sigma: 1, gamma: -1, epsilon: -0.25}
periods: 1
samples: 50
markers: 5
)";

std::string validation(const std::string& title, const std::string& tol) {
    std::string t = validation_text;
    t.replace(t.find("TITLE"), 5, title);
    t.replace(t.find("TOL"), 3, tol);
    return t;
}

}  // namespace

// ---- 1. the CI contract --------------------------------------------------------------

TEST_CASE("run exits 3 when a comparison fails its tolerance, after writing everything",
          "[hardening][ci]") {
    TempDir d;
    const auto file = d.write("tight.yaml", validation("tight", "1e-30"));
    const std::string out = d / "out";
    const auto r = run({"run", file.string(), "-o", out, "--paper", out + "/paper.pdf", "--quiet"});
    CHECK(r.status == 3);
    INFO(r.err);
    const auto err = lines(r.err);
    REQUIRE(err.size() == 3);  // two failures and the summary
    CHECK(err[0].rfind(file.string() + ": ", 0) == 0);
    CHECK(err[0].find(" vs tolerance 1e-30") != std::string::npos);
    CHECK(err[1].find(" vs tolerance 1e-30") != std::string::npos);
    CHECK(err[2].find("2 comparisons beyond their tolerance") != std::string::npos);
    CHECK(names_in(out) ==
          std::vector<std::string>{"paper.pdf", "tight.json", "tight.pdf", "tight.png"});

    const auto relaxed = run({"run", file.string(), "-o", out, "--quiet", "--no-fail"});
    CHECK(relaxed.status == 0);
    CHECK(lines(relaxed.err).size() == 2);  // still named

    const auto fine = d.write("fine.yaml", validation("fine", "1e-6"));
    const auto ok = run({"run", fine.string(), "-o", out, "--quiet"});
    CHECK(ok.status == 0);
    CHECK(ok.err.empty());
}

TEST_CASE("help documents exit status 3", "[hardening][ci]") {
    const auto r = run({"--help"});
    CHECK(r.status == 0);
    CHECK(r.out.find("3 run:") != std::string::npos);
}

// ---- 2. streams ----------------------------------------------------------------------

TEST_CASE("a stderr that cannot be written is exit 1, never an abort", "[hardening][streams]") {
    CHECK(shell_status("check " + quoted(wick), "2>/dev/full") == 1);
    CHECK(shell_status("check " + quoted(wick), "2>&-") == 1);
    CHECK(shell_status("check " + quoted(wick) + " --quiet", "2>&-") == 0);  // nothing to write
    CHECK(shell_status("check /nonexistent.yaml", "2>/dev/full") == 2);
    CHECK(shell_status("params --sigma 1 --gamma 1 --epsilon 1", ">/dev/null 2>/dev/full") == 0);
    CHECK(shell_status("solve --sigma 1 --gamma 1 --epsilon 1 --t 1", ">/dev/null 2>/dev/full") ==
          1);
    CHECK(shell_status("solve --sigma 1 --gamma 1 --epsilon 1 --t 1", ">&- 2>&-") == 1);
}

TEST_CASE("a stdout that cannot be written is exit 1, help included", "[hardening][streams]") {
    CHECK(shell_status("--help", ">/dev/full") == 1);
    CHECK(shell_status("run --help", ">/dev/full") == 1);
    CHECK(shell_status("new validation", ">/dev/full 2>/dev/null") == 1);
    CHECK(shell_status("--help", ">/dev/null") == 0);
}

TEST_CASE("run with a closed stderr writes every file, then exits 1", "[hardening][streams]") {
    TempDir d;
    const auto a = d.write("a.yaml", validation("a", "1e-6"));
    const auto b = d.write("b.yaml", validation("b", "1e-6"));
    CHECK(shell_status(
              "run " + quoted(a.string()) + " " + quoted(b.string()) + " -o " + quoted(d / "out"),
              "2>&-") == 1);
    CHECK(names_in(d / "out") ==
          std::vector<std::string>{"a.json", "a.pdf", "a.png", "b.json", "b.pdf", "b.png"});
}

// ---- 3. outputs ----------------------------------------------------------------------

TEST_CASE("run refuses to overwrite an input, a special file or another output",
          "[hardening][outputs]") {
    TempDir d;
    const auto exp = d.write("exp.yaml", validation("exp", "1e-6"));
    const std::string before = read_file(exp);
    const std::string out = d / "out";
    auto refused = [&](const std::vector<std::string>& args, const std::string& flag,
                       const std::vector<std::string>& named) {
        const auto r = run(args);
        INFO(r.err);
        CHECK(r.status == 2);
        CHECK(r.err.find("quartic-report run: " + flag + ": ") != std::string::npos);
        for (const auto& n : named) CHECK(r.err.find(n) != std::string::npos);
        CHECK(names_in(out).empty());
    };
    SECTION("--paper naming an input") {
        refused({"run", exp.string(), "-o", out, "--paper", exp.string()}, "--paper",
                {exp.string() + " (the report) would overwrite the input " + exp.string()});
        CHECK(read_file(exp) == before);
    }
    SECTION("an input exp.json written into its own directory") {
        const auto json = d.write("exp.json", validation("exp", "1e-6"));
        const auto r = run({"run", json.string(), "-o", d.path().string()});
        CHECK(r.status == 2);
        CHECK(r.err.find("would overwrite the input " + json.string()) != std::string::npos);
        CHECK(read_file(json) == validation("exp", "1e-6"));
        CHECK_FALSE(fs::exists(d / "exp.png"));
    }
    SECTION("--paper naming a figure's output") {
        refused({"run", wick, "-o", out, "--paper", out + "/figS1-wick.pdf"}, "--paper",
                {out + "/figS1-wick.pdf (the report) would overwrite " + out + "/figS1-wick.pdf",
                 wick});
    }
    SECTION("two inputs of one name from different directories") {
        fs::create_directories(d.path() / "a");
        fs::create_directories(d.path() / "b");
        const auto a = d.write("a/x.yaml", validation("x", "1e-6"));
        const auto b = d.write("b/x.yaml", validation("x", "1e-6"));
        refused({"run", a.string(), b.string(), "-o", out}, "-o",
                {out + "/x.png (the figure of " + b.string() + ")", a.string()});
    }
    SECTION("a special file") {
        struct stat before_dev {};
        REQUIRE(::stat("/dev/full", &before_dev) == 0);
        refused({"run", exp.string(), "-o", out, "--paper", "/dev/full"}, "--paper",
                {"/dev/full (the report) is a special file"});
        struct stat after_dev {};
        REQUIRE(::stat("/dev/full", &after_dev) == 0);
        CHECK(S_ISCHR(after_dev.st_mode));
    }
    SECTION("a directory where an output goes") {
        fs::create_directories(fs::path(out) / "exp.json");
        const auto r = run({"run", exp.string(), "-o", out});
        CHECK(r.status == 2);
        CHECK(r.err.find("exp.json (the figure of " + exp.string() + ") is a directory") !=
              std::string::npos);
        CHECK(names_in(out) == std::vector<std::string>{"exp.json"});
    }
}

namespace {

// Runs `args`, sending `sig` as soon as a temporary file appears in `dir`; the exit
// status, -N for a signal N that killed it (no handler ran: the old behaviour).
int interrupt_on_first_temporary(const std::vector<std::string>& args, const fs::path& dir,
                                 int sig) {
    const int fd = ::inotify_init1(IN_CLOEXEC);
    REQUIRE(fd >= 0);
    REQUIRE(::inotify_add_watch(fd, dir.c_str(), IN_CREATE) >= 0);
    const pid_t pid = quartic::cli::test::spawn_quiet(args);
    bool sent = false;
    alignas(inotify_event) char buf[8192];
    while (!sent) {
        pollfd p{fd, POLLIN, 0};
        if (::poll(&p, 1, 100) <= 0) {
            int st = 0;
            if (::waitpid(pid, &st, WNOHANG) == pid) {  // ended before any temporary
                ::close(fd);
                return WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
            }
            continue;
        }
        const ssize_t n = ::read(fd, buf, sizeof buf);
        for (ssize_t at = 0; at < n;) {
            const auto* e = reinterpret_cast<const inotify_event*>(buf + at);
            if (e->len > 0 && std::string(e->name).find(".tmp-") != std::string::npos) sent = true;
            at += static_cast<ssize_t>(sizeof(inotify_event) + e->len);
        }
        if (sent) ::kill(pid, sig);
    }
    ::close(fd);
    int st = 0;
    REQUIRE(::waitpid(pid, &st, 0) == pid);
    return WIFEXITED(st) ? WEXITSTATUS(st) : -WTERMSIG(st);
}

using FileSet = std::map<std::string, std::string>;  // name -> bytes

FileSet set_of(const fs::path& dir, const std::string& name) {
    FileSet s;
    for (const char* ext : {".png", ".pdf", ".json"})
        if (fs::exists(dir / (name + ext))) s[name + ext] = read_file(dir / (name + ext));
    return s;
}

}  // namespace

TEST_CASE("SIGTERM or SIGINT mid-write leaves no temporary and only complete sets",
          "[hardening][outputs][signals]") {
    const auto [sig, status] = GENERATE(std::pair{SIGTERM, 143}, std::pair{SIGINT, 130});
    TempDir d;
    fs::create_directories(d.path() / "v1");
    fs::create_directories(d.path() / "v2");
    std::vector<std::string> names, v1, v2;
    for (int i = 0; i < 12; ++i) {
        const std::string name = "fig" + std::to_string(i);
        names.push_back(name);
        v1.push_back(d.write("v1/" + name + ".yaml", validation("first " + name, "1")).string());
        v2.push_back(d.write("v2/" + name + ".yaml", validation("second " + name, "1")).string());
    }
    auto args = [](std::vector<std::string> files, const std::string& out) {
        files.insert(files.begin(), "run");
        files.insert(files.end(), {"-o", out, "--quiet", "--jobs", "2"});
        return files;
    };
    REQUIRE(run(args(v1, d / "ref1")).status == 0);
    REQUIRE(run(args(v2, d / "ref2")).status == 0);
    const std::string target = d / "target";
    REQUIRE(run(args(v1, target)).status == 0);  // the previous sets

    bool interrupted = false;
    for (int attempt = 0; attempt < 5 && !interrupted; ++attempt) {
        const int got = interrupt_on_first_temporary(args(v2, target), target, sig);
        INFO("attempt " << attempt << ": exit " << got);
        CHECK((got == status || got == 0));
        interrupted = got == status;
        for (const auto& n : names_in(target)) CHECK(n.front() != '.');  // no temporary
        for (const auto& name : names) {
            INFO(name);
            const FileSet now = set_of(target, name);
            CHECK((now == set_of(d / "ref1", name) || now == set_of(d / "ref2", name)));
        }
    }
    CHECK(interrupted);
}

// The removal of a killed run's leftovers: test_outputs.cpp.

// ---- 4. flags ------------------------------------------------------------------------

TEST_CASE("empty and directory-shaped file flags are refused up front", "[hardening][flags]") {
    TempDir d;
    const auto exp = d.write("exp.yaml", validation("exp", "1e-6"));
    auto refused = [&](const std::vector<std::string>& args, const std::string& start) {
        const auto r = run(args);
        INFO(r.err);
        CHECK(r.status == 2);
        CHECK(lines(r.err).size() == 1);
        CHECK(r.err.rfind(start, 0) == 0);
        CHECK(names_in(d.path()) == std::vector<std::string>{"exp.yaml"});
    };
    refused({"run", exp.string(), "-o", ""},
            "quartic-report run: -o: expected a directory name, got ''");
    refused({"run", exp.string(), "-o", d / "out", "--paper", ""},
            "quartic-report run: --paper: expected a PDF file name, got ''");
    refused({"run", exp.string(), "-o", d / "out", "--paper", d / "reports/"},
            "quartic-report run: --paper: expected a PDF file name, got the directory");
    refused({"run", exp.string(), "-o", "--quiet"},
            "quartic-report: -o: expected a value, got the flag '--quiet'");
    CHECK_FALSE(fs::exists("--quiet"));
}

TEST_CASE("solve and spacecraft cap --dt as the experiment files do", "[hardening][flags]") {
    const auto r =
        run({"solve", "--sigma", "1", "--gamma", "1", "--epsilon", "1", "--t", "1", "--dt", "100"});
    CHECK(r.status == 2);
    CHECK(r.err.find("--dt: expected a step of at most 0.1") != std::string::npos);
    CHECK(r.out.empty());
    CHECK(
        run({"solve", "--sigma", "1", "--gamma", "1", "--epsilon", "1", "--t", "1", "--dt", "0.1"})
            .status == 0);
    const auto s =
        run({"spacecraft", "--inertia", "3,2,1", "--omega", "1,0.1,0", "--t", "1", "--dt", "0.5"});
    CHECK(s.status == 2);
    CHECK(s.err.find("--dt: expected a step of at most 0.1") != std::string::npos);
}

// ---- 6. physics ----------------------------------------------------------------------

TEST_CASE("spacecraft refuses moments no body has, a sphere's ω is constant",
          "[hardening][physics]") {
    const auto r = run({"spacecraft", "--inertia", "10,2,1", "--omega", "1,0.5,0.2"});
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find("--inertia: expected moments a body can have") != std::string::npos);
    CHECK(r.err.find("I1 = 10 > I2 + I3 = 3") != std::string::npos);
    CHECK(run({"spacecraft", "--inertia", "2,1,1", "--omega", "1,0.5,0.2"}).status == 0);  // a rod
    const auto sphere = run({"spacecraft", "--inertia", "5,5,5", "--omega", "1,0.5,0.2"});
    CHECK(sphere.status == 0);
    CHECK(sphere.out.find("\"branch\": \"constant\"") != std::string::npos);
}

// ---- 7. check refuses what run refuses -------------------------------------------------

TEST_CASE("check refuses what run refuses, at FILE:LINE:COL, with ok beside",
          "[hardening][check]") {
    TempDir d;
    const auto good = d.write("good.yaml", validation("good", "1e-6"));
    for (const std::string c :
         {"{sigma: 1, gamma: -1, epsilon: 5e-324}", "{sigma: 1, gamma: -1, epsilon: -5e-324}",
          "{c4: 1e308, c2: -1e308, energy: 1e308}", "{c4: 1, c2: 1, x0: 1e200, v0: 0}"}) {
        INFO(c);
        const auto bad = d.write("bad.yaml", "kind: validation\ncases:\n  - " + c + "\n");
        const auto checked = run({"check", bad.string(), good.string()});
        INFO(checked.err);
        CHECK(checked.status == 2);
        const auto err = lines(checked.err);
        REQUIRE(err.size() == 2);
        CHECK(err[0].rfind(bad.string() + ":3:", 0) == 0);  // at the value that fails
        CHECK(err[0].find(": error: expected case 1 to ") != std::string::npos);
        CHECK(err[1] == good.string() + ": ok (validation)");
        const auto ran = run({"run", bad.string(), good.string(), "-o", d / "out"});
        CHECK(ran.status == 2);
        CHECK(lines(ran.err) == std::vector<std::string>{err[0]});
        CHECK(names_in(d / "out").empty());
    }
}
