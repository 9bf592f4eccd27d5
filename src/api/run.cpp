// SPDX-License-Identifier: BSD-3-Clause
// run and check (docs/design.md §3): the arguments checked and translated into one
// report::Run, whose refusals become the command layer's errors.
#include <algorithm>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "api/commands.hpp"
#include "io/error.hpp"
#include "report/run.hpp"

namespace quartic::api {
namespace {

namespace fs = std::filesystem;

unsigned read_jobs(const Param<long long>& jobs) {
    if (!jobs.given()) return std::max(1u, std::thread::hardware_concurrency());
    if (*jobs < 1 || *jobs > 256)
        throw UsageError(fmt::format("{}: expected a whole number from 1 to 256, got {}", jobs.name,
                                     shown(jobs)));
    return static_cast<unsigned>(*jobs);
}

// png, pdf, svg, gif and mp4, each at most once, naming the whole set of files.
report::Formats read_formats(const Param<std::vector<std::string>>& format) {
    if (!format.given()) return {};
    const auto refuse = [&format](std::string_view got) {
        throw UsageError(fmt::format("{}: expected {} of png, pdf, svg, gif and mp4{}", format.name,
                                     format.text ? "a comma-separated list" : "a list", got));
    };
    if (format->empty()) refuse(fmt::format(", got {}", shown(format)));
    report::Formats f{false, false, false, std::vector<report::AnimationFormat>{}};
    for (auto item = format->begin(); item != format->end(); ++item) {
        if (std::find(format->begin(), item, *item) != item)
            refuse(fmt::format(", each once, got '{}' twice in {}", *item, shown(format)));
        if (*item == "png")
            f.png = true;
        else if (*item == "pdf")
            f.pdf = true;
        else if (*item == "svg")
            f.svg = true;
        else if (*item == "gif")
            f.animation->push_back(report::AnimationFormat::gif);
        else if (*item == "mp4")
            f.animation->push_back(report::AnimationFormat::mp4);
        else
            refuse(
                fmt::format(", got {}{}", shown(format), item->empty() ? " (an empty item)" : ""));
    }
    return f;
}

// The nearest part of `path` that exists must be a directory, or nothing could be written
// below it: refused with the flag before anything is rendered.
void refuse_file_in_the_way(const fs::path& path, const std::string& flag) {
    std::error_code ec;
    fs::path p = path;
    while (!p.empty() && !fs::exists(p, ec)) p = p.parent_path();
    if (!p.empty() && !fs::is_directory(p, ec))
        throw UsageError(
            fmt::format("{}: expected a directory at '{}', got a file", flag, p.string()));
}

// A flag naming one output file (--paper, --html): a name, not a directory.
void check_file_flag(const Param<fs::path>& flag, const char* expected) {
    if (!flag.given()) return;
    const std::string text = flag->string();
    if (text.empty()) throw UsageError(fmt::format("{}: expected {}, got ''", flag.name, expected));
    const fs::path file(text);
    std::error_code ec;
    if (text.ends_with('/') || !file.has_filename() || file.filename() == "." ||
        file.filename() == ".." || fs::is_directory(file, ec))
        throw UsageError(
            fmt::format("{}: expected {}, got the directory '{}'", flag.name, expected, text));
    refuse_file_in_the_way(file.parent_path(), flag.name);
}

// The flags that name files, checked before any experiment is read.
void check_destinations(const RunArgs& f, const fs::path& dir) {
    if (f.output.given() && f.output->empty())
        throw UsageError(fmt::format("{}: expected a directory name, got ''", f.output.name));
    refuse_file_in_the_way(dir, f.output.name);
    check_file_flag(f.paper, "a PDF file name");
    check_file_flag(f.html, "an HTML file name");
}

// The run the arguments ask for.
report::RunSettings settings(const RunArgs& f) {
    report::RunSettings s;
    s.files = f.files;
    s.output = {f.output.name, f.output.given() ? *f.output : fs::path(".")};
    s.formats = read_formats(f.format);
    s.formats_name = f.format.name;
    s.jobs = read_jobs(f.jobs);
    check_destinations(f, s.output.path);
    if (f.paper.given()) s.paper = report::Destination{f.paper.name, *f.paper};
    if (f.html.given()) s.html = report::Destination{f.html.name, *f.html};
    s.interrupt_cleanup = f.interrupt_cleanup;
    return s;
}

// What report refuses, as the command layer's errors: a bad argument, else bad input.
[[noreturn]] void refused(const report::RunRefused& e) {
    if (e.cause == report::RunRefused::Cause::argument) throw UsageError(e.what());
    throw InputProblems(e.what());
}

}  // namespace

RunResult run(const RunArgs& f, Events& events) {
    if (f.files.empty()) throw UsageError("FILE: expected at least one experiment file, got none");
    RunResult result;
    try {
        result = report::Run(settings(f)).execute(events);
    } catch (const report::RunRefused& e) {
        refused(e);
    } catch (const io::Error& e) {
        throw OutputError(e.what());
    }
    const std::size_t failed = result.failures.size();
    if (failed > 0 && !f.no_fail)
        throw ComparisonsFailed(
            fmt::format(
                "{} comparison{} beyond {} tolerance (every file was written; --no-fail exits 0)",
                failed, failed == 1 ? "" : "s", failed == 1 ? "its" : "their"),
            std::move(result));
    return result;
}

std::vector<Checked> check(const std::vector<std::string>& files, Events& events) {
    try {
        return report::check(files, events);
    } catch (const report::RunRefused& e) {
        refused(e);
    }
}

}  // namespace quartic::api
