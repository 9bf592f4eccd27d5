// quartic-report run | check | new: YAML experiments in, figures and reports out
// (docs/design.md §3). Every file is read and checked before anything is written, and every
// output is rendered in memory before it is written, so bad input leaves no output.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "cli/arguments.hpp"
#include "cli/commands.hpp"
#include "cli/flags.hpp"
#include "cli/output.hpp"
#include "report/diagnostics.hpp"
#include "report/pipeline.hpp"
#include "report/style_file.hpp"

namespace quartic::cli {
namespace {

namespace fs = std::filesystem;

struct RunFlags {
    std::vector<std::string> files;
    Flag output, format, jobs, paper;
    bool quiet = false;
};

// The experiments, all read and checked; every file's diagnostics are printed and
// the command stops with status 2 when any file is bad.
std::vector<report::Experiment> load_all(const std::vector<std::string>& files) {
    std::vector<report::Experiment> out;
    std::string problems;
    for (const std::string& f : files) {
        try {
            out.push_back(report::load_experiment(f));
        } catch (const report::InputError& e) {
            problems += e.what();
            if (!problems.ends_with('\n')) problems += '\n';
        }
    }
    if (!problems.empty()) throw InputProblems(problems);
    return out;
}

unsigned read_jobs(const Flag& jobs) {
    if (!jobs.given()) return std::max(1u, std::thread::hardware_concurrency());
    const long long n = parse_integer(jobs.name, jobs.text);
    if (n < 1 || n > 256)
        throw UsageError(fmt::format("{}: expected a whole number from 1 to 256, got '{}'",
                                     jobs.name, jobs.text));
    return static_cast<unsigned>(n);
}

report::Formats read_formats(const Flag& format) {
    if (!format.given()) return {};
    try {
        return report::parse_formats(format.text);
    } catch (const std::invalid_argument& e) {
        throw UsageError(fmt::format("{}: {}", format.name, e.what()));
    }
}

// Runs job(i) for i in [0, n) on `threads` threads; rethrows the first failure.
template <class Job>
void parallel_for(std::size_t n, unsigned threads, const Job& job) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto worker = [&] {
        for (std::size_t i; (i = next++) < n;) {
            try {
                job(i);
            } catch (...) {
                std::lock_guard lock(failure_mutex);
                if (!failure) failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < std::min<std::size_t>(threads, n); ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
}

void make_directory(const fs::path& dir, const std::string& flag) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw OutputError(fmt::format("{}: cannot create the directory '{}': {}", flag,
                                      dir.string(),
                                      ec ? ec.message() : "a file of that name exists"));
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

void check_destinations(const RunFlags& f, const fs::path& dir) {
    refuse_file_in_the_way(dir, f.output.given() ? f.output.name : "-o");
    if (!f.paper.given()) return;
    const fs::path paper(f.paper.text);
    std::error_code ec;
    if (fs::is_directory(paper, ec))
        throw UsageError(fmt::format("{}: expected a PDF file name, got the directory '{}'",
                                     f.paper.name, paper.string()));
    refuse_file_in_the_way(paper.parent_path(), f.paper.name);
}

void run_experiments(const RunFlags& f) {
    const fs::path dir = f.output.given() ? fs::path(f.output.text) : fs::path(".");
    const report::Formats formats = read_formats(f.format);
    const unsigned jobs = read_jobs(f.jobs);
    check_destinations(f, dir);
    const std::vector<report::Experiment> experiments = load_all(f.files);

    struct Result {
        std::optional<report::Rendered> rendered;
        std::vector<report::OutputFile> files;
        double seconds = 0;
    };
    std::vector<Result> results(experiments.size());
    std::mutex problems_mutex;
    std::string problems;
    parallel_for(experiments.size(), jobs, [&](std::size_t i) {
        const auto start = std::chrono::steady_clock::now();
        try {
            results[i].rendered = report::build_experiment(experiments[i]);
        } catch (const report::InputError& e) {  // a bad style sheet
            std::lock_guard lock(problems_mutex);
            problems += std::string(e.what()) + "\n";
            return;
        }
        results[i].files = report::render_outputs(*results[i].rendered, formats);
        results[i].seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    if (!problems.empty()) throw InputProblems(problems);

    make_directory(dir, f.output.given() ? f.output.name : "-o");
    std::vector<report::Rendered> rendered;
    for (std::size_t i = 0; i < results.size(); ++i) {
        report::write_files(results[i].files, dir);
        if (!f.quiet) {
            std::string names;
            for (const auto& file : results[i].files)
                names += (names.empty() ? "" : ", ") + file.name;
            fmt::print(stderr, "rendered {} -> {}/{{{}}} in {:.2f} s\n", f.files[i], dir.string(),
                       names, results[i].seconds);
        }
        rendered.push_back(std::move(*results[i].rendered));
    }
    if (f.paper.given()) {
        const fs::path paper(f.paper.text);
        if (paper.has_parent_path()) make_directory(paper.parent_path(), f.paper.name);
        report::write_report_pdf(rendered, paper);
        if (!f.quiet)
            fmt::print(stderr, "assembled {} ({} figures)\n", paper.string(), rendered.size());
    }
}

void check_experiments(const std::vector<std::string>& files, bool quiet) {
    const std::vector<report::Experiment> experiments = load_all(files);
    std::string problems;
    for (const report::Experiment& e : experiments) {
        try {
            if (e.figure.style) (void)report::load_style(*e.figure.style);
        } catch (const report::InputError& err) {
            problems += std::string(err.what()) + "\n";
        }
    }
    if (!problems.empty()) throw InputProblems(problems);
    if (!quiet)
        for (const report::Experiment& e : experiments)
            fmt::print(stderr, "{}: ok ({})\n", e.file.string(), e.kind());
}

}  // namespace

Subcommand add_run(CLI::App& app) {
    auto flags = std::make_shared<RunFlags>();
    CLI::App* sub =
        app.add_subcommand("run", "Render experiment files to NAME.png, NAME.pdf and NAME.json");
    sub->add_option("files", flags->files, "experiment files (YAML)")
        ->required()
        ->type_name("FILE.yaml...");
    add_value_flag(*sub, flags->output, "-o", "DIR",
                   "write into DIR (default: the current directory)");
    add_value_flag(*sub, flags->format, "--format", "png,pdf",
                   "which figure files to write (default png,pdf)");
    add_value_flag(*sub, flags->jobs, "--jobs", "N",
                   "render N files at once (default: the number of cores)");
    add_value_flag(
        *sub, flags->paper, "--paper", "FILE.pdf",
        "also assemble every figure into one report: a validation table, then a page per figure");
    sub->add_flag("--quiet", flags->quiet, "no progress lines");
    sub->footer(
        "Every file is checked before anything is written; bad input writes nothing (exit 2).");
    return {sub, [flags] { run_experiments(*flags); }};
}

Subcommand add_check(CLI::App& app) {
    auto files = std::make_shared<std::vector<std::string>>();
    auto quiet = std::make_shared<bool>(false);
    CLI::App* sub =
        app.add_subcommand("check", "Validate experiment files without writing anything");
    sub->add_option("files", *files, "experiment files (YAML)")
        ->required()
        ->type_name("FILE.yaml...");
    sub->add_flag("--quiet", *quiet, "print nothing for good files");
    return {sub, [files, quiet] { check_experiments(*files, *quiet); }};
}

Subcommand add_new(CLI::App& app) {
    auto kind = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand("new", "Print a commented starter experiment of one kind");
    sub->add_option("kind", *kind, "the figure kind")->required()->type_name("KIND");
    const std::string kinds = fmt::format("{}", fmt::join(report::kind_names(), ", "));
    sub->footer("Kinds: " + kinds + ".");
    return {
        sub, [kind, kinds] {
            const auto text = report::starter_text(*kind);
            if (!text)
                throw UsageError(fmt::format("KIND: expected one of {}, got '{}'", kinds, *kind));
            write_stdout(*text);
        }};
}

}  // namespace quartic::cli
