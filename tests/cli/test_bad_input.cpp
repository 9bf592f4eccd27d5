// SPDX-License-Identifier: BSD-3-Clause
// Every malformed flag or value ends with exit status 2, exactly one line on stderr
// that names the flag, and nothing on stdout (docs/design.md §3).
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "run_binary.hpp"

namespace {

using quartic::cli::test::lines;
using quartic::cli::test::run;
using Args = std::vector<std::string>;

void check_refused(const Args& args, const std::string& mentions) {
    const auto r = run(args);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.out.empty());
    CHECK(lines(r.err).size() == 1);
    CHECK(r.err.ends_with('\n'));
    CHECK(r.err.find(mentions) != std::string::npos);
}

Args params(const std::string& sigma, const std::string& gamma, const std::string& eps) {
    return {"params", "--sigma", sigma, "--gamma", gamma, "--epsilon", eps};
}

const Args body_times = {"--t", "0,1"};

}  // namespace

TEST_CASE("no subcommand, an unknown subcommand or an unknown flag", "[cli][bad]") {
    check_refused({}, "subcommand");
    check_refused({"fly"}, "fly");
    check_refused({"params", "--sigma", "1", "--gamma", "0", "--epsilon", "1", "--foo", "2"},
                  "--foo");
    check_refused({"--bogus"}, "--bogus");
    // --x0 belongs to solve, not to params.
    check_refused({"params", "--sigma", "1", "--gamma", "0", "--x0", "1"}, "--x0");
}

TEST_CASE("a missing flag or a missing value", "[cli][bad]") {
    check_refused({"params", "--sigma", "1", "--gamma", "0"}, "--epsilon");
    check_refused({"params", "--sigma", "1", "--epsilon", "0.5"}, "--gamma");
    check_refused({"params", "--gamma", "1", "--epsilon", "0.5"}, "--sigma");
    check_refused({"params", "--c4", "1", "--energy", "0.5"}, "--c2");
    check_refused({"params", "--c2", "1", "--energy", "0.5"}, "--c4");
    check_refused({"params", "--c4", "1", "--c2", "1"}, "--energy");
    check_refused({"params"}, "--sigma");
    check_refused({"params", "--sigma", "1", "--gamma", "0", "--epsilon"}, "--epsilon");
    check_refused({"params", "--sigma", "--gamma", "0", "--epsilon", "1"}, "--sigma");
    check_refused({"spacecraft", "--omega", "1,2,3"}, "--inertia");
    check_refused({"spacecraft", "--inertia", "1,2,3"}, "--omega");
}

TEST_CASE("a flag given twice", "[cli][bad]") {
    check_refused({"params", "--sigma", "1", "--sigma", "0", "--gamma", "1", "--epsilon", "1"},
                  "--sigma");
}

TEST_CASE("numbers that are not finite doubles", "[cli][bad]") {
    for (const std::string bad :
         {"abc", "nan", "NaN", "inf", "-inf", "infinity", "1e999", "-1e999", "1e-999", "1.5x", " 1",
          "1 ", "", "0x10", "1,2", "--1", "++1", "1e", "."}) {
        INFO("value '" << bad << "'");
        check_refused(params("1", "1", bad), "--epsilon");
        check_refused({"params", "--c4", bad, "--c2", "1", "--energy", "1"}, "--c4");
    }
    const auto r = run(params("1", "1", "abc"));
    CHECK(r.err.find("--epsilon: expected a finite number, got 'abc'") != std::string::npos);
    check_refused(params("1", "1", "1e999"), "out of the range");
}

TEST_CASE("sigma and gamma outside {-1, 0, 1}", "[cli][bad]") {
    for (const std::string bad : {"2", "-2", "0.5", "-0.5", "1.0000001", "x", "nan"}) {
        INFO("value '" << bad << "'");
        check_refused(params(bad, "1", "0.5"), "--sigma");
        check_refused(params("1", bad, "0.5"), "--gamma");
    }
}

TEST_CASE("the backbone and the physical form at once", "[cli][bad]") {
    check_refused({"params", "--sigma", "1", "--gamma", "0", "--epsilon", "1", "--c4", "1"},
                  "--c4");
    check_refused({"params", "--c4", "1", "--c2", "1", "--energy", "1", "--epsilon", "1"},
                  "--energy");
    check_refused({"solve", "--sigma", "1", "--gamma", "0", "--c2", "1", "--x0", "1", "--v0", "0",
                   "--t", "1"},
                  "--c2");
}

TEST_CASE("an energy below the potential minimum", "[cli][bad]") {
    // (+1,-1): V = q^4/2 - q^2 has its minimum -1/2 at q = ±1.
    check_refused(params("1", "-1", "-0.5000001"), "--epsilon");
    // (+1,+1), (0,+1): minimum 0.
    check_refused(params("1", "1", "-1e-300"), "--epsilon");
    check_refused(params("0", "1", "-0.1"), "--epsilon");
    // U = x^4 - 2x^2: minimum -1 at x = ±1.
    check_refused({"params", "--c4", "1", "--c2", "-2", "--energy", "-1.5"}, "--energy");
    check_refused({"solve", "--c4", "1", "--c2", "-2", "--energy", "-1.5", "--t", "1"}, "--energy");
}

TEST_CASE("tol: outside (0, 1) is refused", "[cli][bad]") {
    for (const std::string bad : {"0", "1", "1.5", "-1e-3", "nan", "inf", "x"}) {
        INFO("value '" << bad << "'");
        auto args = params("1", "1", "0.5");
        args.insert(args.end(), {"--tol", bad});
        check_refused(args, "--tol");
    }
}

TEST_CASE("solve without times, with bad times, sample counts or steps", "[cli][bad]") {
    const Args eq = {"solve", "--sigma", "1", "--gamma", "1", "--epsilon", "0.5"};
    auto with = [&](Args extra) {
        Args args = eq;
        args.insert(args.end(), extra.begin(), extra.end());
        return args;
    };
    check_refused(eq, "--t");
    check_refused(with({"--t", "0,,1"}), "--t");
    check_refused(with({"--t", "0,1,"}), "--t");
    check_refused(with({"--t", ",1"}), "--t");
    check_refused(with({"--t", "0,x"}), "--t");
    check_refused(with({"--t", "0,nan"}), "--t");
    check_refused(with({"--t", "1", "--t-end", "2", "--samples", "3"}), "--t");
    check_refused(with({"--t-end", "2"}), "--samples");
    check_refused(with({"--samples", "3"}), "--t-end");
    check_refused(with({"--t-end", "0", "--samples", "3"}), "--t-end");
    check_refused(with({"--t-end", "inf", "--samples", "3"}), "--t-end");
    for (const std::string bad : {"0", "1", "-3", "2.5", "1e3", "x", "", "99999999999999999999"}) {
        INFO("--samples '" << bad << "'");
        check_refused(with({"--t-end", "2", "--samples", bad}), "--samples");
    }
    for (const std::string bad : {"0", "-1e-3", "-0", "nan", "inf", "x"}) {
        INFO("--dt '" << bad << "'");
        check_refused(with({"--t", "1", "--dt", bad}), "--dt");
    }
    // A step so small the integration would never end.
    check_refused(with({"--t", "1000", "--dt", "1e-12"}), "--dt");
    check_refused(with({"--t", "1e300"}), "--t");
    // The initial state needs both halves, and excludes the energy.
    check_refused({"solve", "--sigma", "1", "--gamma", "1", "--x0", "1", "--t", "1"}, "--v0");
    check_refused({"solve", "--sigma", "1", "--gamma", "1", "--v0", "1", "--t", "1"}, "--x0");
    check_refused({"solve", "--sigma", "1", "--gamma", "1", "--epsilon", "1", "--x0", "1", "--v0",
                   "0", "--t", "1"},
                  "--x0");
}

TEST_CASE("solve refuses unbound motion and says so", "[cli][bad]") {
    auto unbound = [](Args args, const std::string& flag) {
        const auto r = run(args);
        check_refused(args, flag);
        CHECK(r.err.find("unbound") != std::string::npos);
    };
    // (-1,+1) above the barrier top 1/2, and the runaway archetypes.
    unbound({"solve", "--sigma", "-1", "--gamma", "1", "--epsilon", "0.7", "--t", "1"},
            "--epsilon");
    unbound({"solve", "--sigma", "0", "--gamma", "-1", "--epsilon", "1", "--t", "1"}, "--epsilon");
    unbound({"solve", "--sigma", "-1", "--gamma", "-1", "--epsilon", "-1", "--t", "1"},
            "--epsilon");
    unbound({"solve", "--c4", "-0.5", "--c2", "1", "--energy", "0.7", "--t", "1"}, "--energy");
    // Below the barrier top but outside the barriers at q = ±1.
    unbound({"solve", "--sigma", "-1", "--gamma", "1", "--x0", "1.5", "--v0", "0", "--t", "1"},
            "--x0");
}

TEST_CASE("spacecraft with bad moments or rates", "[cli][bad]") {
    auto body = [](const std::string& inertia, const std::string& omega) {
        Args args = {"spacecraft", "--inertia", inertia, "--omega", omega};
        return args;
    };
    for (const std::string bad : {"1,2", "1", "1,2,3,4", "1,2,0", "1,-2,3", "0,0,0", "1,2,x",
                                  "1,,3", "1,2,inf", "1,2,nan", "1,2,1e999", ""}) {
        INFO("--inertia '" << bad << "'");
        check_refused(body(bad, "1,0.1,0.1"), "--inertia");
    }
    for (const std::string bad : {"0,0,0", "1,2", "1,2,3,4", "1,2,nan", "-0,0,0", "a,b,c"}) {
        INFO("--omega '" << bad << "'");
        check_refused(body("3,2,1", bad), "--omega");
    }
    Args no_times_step = body("3,2,1", "1,0.1,0.1");
    no_times_step.insert(no_times_step.end(), {"--dt", "1e-3"});
    check_refused(no_times_step, "--dt");
    Args bad_samples = body("3,2,1", "1,0.1,0.1");
    bad_samples.insert(bad_samples.end(), {"--t-end", "1", "--samples", "0"});
    check_refused(bad_samples, "--samples");
    Args bad_step = body("3,2,1", "1,0.1,0.1");
    bad_step.insert(bad_step.end(), body_times.begin(), body_times.end());
    bad_step.insert(bad_step.end(), {"--dt", "-1"});
    check_refused(bad_step, "--dt");
}

TEST_CASE("values that start with a minus sign are values, not flags", "[cli][bad]") {
    // "-.5" and "-inf" would be short options to a plain CLI11 parser; here they reach
    // the number reader, which accepts the first and names the flag for the second.
    const auto ok = run({"params", "--sigma", "1", "--gamma", "-1", "--epsilon", "-.25"});
    CHECK(ok.status == 0);
    check_refused(params("1", "1", "-inf"), "--epsilon: expected a finite number, got '-inf'");
    check_refused(params("1", "1", "-x"), "--epsilon");
}

TEST_CASE("extreme values: a result without NaN, or a refusal on one line", "[cli][bad]") {
    const std::vector<Args> cases = {
        {"params", "--c4", "1e300", "--c2", "1e300", "--energy", "1e300"},
        {"params", "--c4", "1e-300", "--c2", "1e-300", "--energy", "1e300"},
        {"params", "--sigma", "1", "--gamma", "1", "--epsilon", "1e300"},
        {"params", "--sigma", "1", "--gamma", "1", "--epsilon", "5e-324"},
        {"params", "--sigma", "1", "--gamma", "-1", "--epsilon", "-1e-300"},
        {"params", "--sigma", "-1", "--gamma", "1", "--epsilon", "0.49999999999999994"},
        {"solve", "--c4", "1e300", "--c2", "1", "--x0", "1e100", "--v0", "0", "--t", "1"},
        {"solve", "--sigma", "1", "--gamma", "1", "--x0", "1e-300", "--v0", "0", "--t", "1"},
        {"spacecraft", "--inertia", "1e300,1,1e-300", "--omega", "1,1,1"},
        {"spacecraft", "--inertia", "3,2,1", "--omega", "1e200,1e200,1e200"},
        {"spacecraft", "--inertia", "3,2,1", "--omega", "1e-200,0,0"},
    };
    for (const auto& args : cases) {
        std::string text;
        for (const auto& a : args) text += a + " ";
        INFO(text);
        const auto r = run(args);
        INFO("stderr: " << r.err);
        if (r.status == 0) {
            CHECK(r.out.find("nan") == std::string::npos);
            CHECK(r.out.find("inf") == std::string::npos);
        } else {
            CHECK(r.status == 2);
            CHECK(r.out.empty());
            CHECK(lines(r.err).size() == 1);
            CHECK(r.err.find(" --") != std::string::npos);
        }
    }
}
