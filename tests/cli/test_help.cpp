// SPDX-License-Identifier: BSD-3-Clause
// --help and --version: text on stdout, exit status 0, nothing on stderr; and the
// status 1 of an output failure.
#include <catch2/catch.hpp>

#include <string>

#include "run_binary.hpp"

using quartic::cli::test::run;

TEST_CASE("version: the flag prints the name and version", "[cli]") {
    const auto r = run({"--version"});
    CHECK(r.status == 0);
    CHECK(r.out == "quartic-report 0.1.0\n");
    CHECK(r.err.empty());
}

TEST_CASE("help: the flag lists the subcommands", "[cli]") {
    const auto r = run({"--help"});
    CHECK(r.status == 0);
    CHECK(r.err.empty());
    for (const char* word : {"params", "solve", "spacecraft", "--version", "Exit status"})
        CHECK(r.out.find(word) != std::string::npos);
}

TEST_CASE("help: each subcommand lists its flags", "[cli]") {
    const auto params = run({"params", "--help"});
    CHECK(params.status == 0);
    CHECK(params.err.empty());
    for (const char* flag :
         {"--sigma", "--gamma", "--epsilon", "--c4", "--c2", "--energy", "--tol"})
        CHECK(params.out.find(flag) != std::string::npos);

    const auto solve = run({"solve", "--help"});
    CHECK(solve.status == 0);
    for (const char* flag : {"--x0", "--v0", "--t", "--t-end", "--samples", "--dt", "--quiet"})
        CHECK(solve.out.find(flag) != std::string::npos);

    const auto body = run({"spacecraft", "-h"});
    CHECK(body.status == 0);
    for (const char* flag : {"--inertia", "--omega", "--t-end", "--samples"})
        CHECK(body.out.find(flag) != std::string::npos);
}

TEST_CASE("a full stdout is an I/O failure: exit status 1, one line", "[cli]") {
    const auto r = run({"params", "--sigma", "1", "--gamma", "1", "--epsilon", "1"}, "/dev/full");
    CHECK(r.status == 1);
    CHECK(quartic::cli::test::lines(r.err).size() == 1);
    CHECK(r.err.find("cannot write to standard output") != std::string::npos);
}
