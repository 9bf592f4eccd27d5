// SPDX-License-Identifier: BSD-3-Clause
// run and check: YAML experiments in, figures and reports out (docs/design.md §3). Every
// file is read and checked before anything is written, and every output is rendered in
// memory before it is written, so bad input leaves no output.
#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <sys/stat.h>

#include <fmt/format.h>

#include "api/commands.hpp"
#include "core/error.hpp"
#include "io/error.hpp"
#include "io/interrupt.hpp"
#include "io/output_directory.hpp"
#include "report/diagnostics.hpp"
#include "report/html.hpp"
#include "report/parallel.hpp"
#include "report/pipeline.hpp"
#include "report/provenance.hpp"

namespace quartic::api {
namespace {

namespace fs = std::filesystem;

// Standard input can be read once: `-` at most once among the files.
void refuse_stdin_twice(const std::vector<std::string>& files) {
    const auto times = std::count(files.begin(), files.end(), report::stdin_file);
    if (times > 1)
        throw UsageError(
            fmt::format("FILE: expected '{}' (standard input) at most once, got it {} times",
                        report::stdin_file, times));
}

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

// --format's animation formats replace each experiment's own; naming one when no
// experiment animates is a mistake worth a word.
void apply_formats(std::vector<report::Experiment>& experiments, const report::Formats& formats,
                   const std::string& flag) {
    try {
        for (auto& e : experiments) report::apply_formats(e, formats);
    } catch (const std::invalid_argument& e) {
        throw UsageError(fmt::format("{}: {}", flag, e.what()));
    }
    if (!formats.animation || formats.animation->empty()) return;
    const bool any = std::any_of(experiments.begin(), experiments.end(), [](const auto& e) {
        return report::animation_frame_count(e) > 0;
    });
    if (!any)
        throw UsageError(
            fmt::format("{}: expected an experiment that animates (kind attitude) for {}, got none",
                        flag, to_string(formats.animation->front())));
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

// The directory a file flag writes into.
fs::path directory_of(const Param<fs::path>& flag) {
    const fs::path& file = *flag;
    return file.has_parent_path() ? file.parent_path() : fs::path(".");
}

// Where a path leads: its canonical form and, when it exists, its device and inode (two
// names of one file, through links, are one file).
struct Identity {
    fs::path canonical;
    bool exists = false;
    dev_t device = 0;
    ino_t inode = 0;
    mode_t mode = 0;
};

Identity identity(const fs::path& p) {
    Identity id;
    std::error_code ec;
    id.canonical = fs::weakly_canonical(fs::absolute(p, ec), ec);
    if (ec) id.canonical = fs::absolute(p).lexically_normal();
    struct stat st {};
    if (::stat(p.c_str(), &st) == 0) {
        id.exists = true;
        id.device = st.st_dev;
        id.inode = st.st_ino;
        id.mode = st.st_mode;
    }
    return id;
}

bool same_file(const Identity& a, const Identity& b) {
    if (a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
    return a.canonical == b.canonical;
}

// Two outputs are one when they have one name in one directory: each is renamed into place,
// replacing the name (a link included) and never writing through it. Their own inodes
// would not do: another run renaming into the directory meanwhile frees inodes that the
// next file it makes may take again.
bool same_output(const fs::path& a, const fs::path& b) {
    auto parent = [](const fs::path& p) { return p.has_parent_path() ? p.parent_path() : "."; };
    return a.filename() == b.filename() && same_file(identity(parent(a)), identity(parent(b)));
}

struct Planned {
    fs::path path;
    std::string flag;  // the flag that placed it: -o or --paper
    std::string from;  // "the figure of FILE" or "the report"
    Identity id;
};

// Refuses, before anything is rendered, an output that would replace an input (an
// experiment or its style sheet), a special file or directory, or another output of the
// same run: one line per clash, naming both, exit 2.
void refuse_clashes(const RunArgs& f, const fs::path& dir, const report::Formats& formats,
                    const std::vector<report::Experiment>& experiments) {
    std::vector<Planned> outputs;
    for (std::size_t i = 0; i < experiments.size(); ++i) {
        const auto& e = experiments[i];
        for (const auto& n : report::output_names(e, formats))
            outputs.push_back(
                {dir / n, f.output.name, fmt::format("the figure of {}", f.files[i]), {}});
    }
    if (f.paper.given()) outputs.push_back({*f.paper, f.paper.name, "the report", {}});
    if (f.html.given()) outputs.push_back({*f.html, f.html.name, "the HTML page", {}});
    for (auto& o : outputs) o.id = identity(o.path);

    std::vector<std::pair<fs::path, Identity>> inputs;
    for (const auto& e : experiments) {
        if (!report::from_stdin(e)) inputs.emplace_back(e.file, identity(e.file));
        if (e.figure.style) inputs.emplace_back(*e.figure.style, identity(*e.figure.style));
    }

    std::string problems;
    auto refuse = [&](const Planned& o, const std::string& what) {
        problems += fmt::format("quartic-report run: {}: {} ({}) {}\n", o.flag, o.path.string(),
                                o.from, what);
    };
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const Planned& o = outputs[i];
        if (o.id.exists && S_ISDIR(o.id.mode)) {
            refuse(o, "is a directory, not a file it may replace");
            continue;
        }
        if (o.id.exists && !S_ISREG(o.id.mode)) {
            refuse(o, "is a special file (a device, FIFO or socket), not a file it may replace");
            continue;
        }
        bool clash = false;
        for (const auto& [in, in_id] : inputs)
            if (!clash && same_file(o.id, in_id)) {
                refuse(o, fmt::format("would overwrite the input {}", in.string()));
                clash = true;
            }
        for (std::size_t j = 0; j < i && !clash; ++j)
            if (same_output(o.path, outputs[j].path)) {
                refuse(o, fmt::format("would overwrite {} ({}), written by the same run",
                                      outputs[j].path.string(), outputs[j].from));
                clash = true;
            }
    }
    if (!problems.empty()) throw InputProblems(problems);
}

// A core refusal while building a figure, said against its file (the readers already
// refuse what they can with FILE:LINE:COL; what is left is the figure as a whole).
std::string build_problem(const report::Experiment& e, const std::exception& err) {
    return report::Diagnostic{
        e.file.string(), report::Position{},
        fmt::format("expected a figure the core can compute, got {}", err.what())}
        .to_string();
}

// An internal failure while building or rendering e's figure, named by its file (exit 1,
// as every other exception that is not bad input).
[[noreturn]] void internal_failure(const report::Experiment& e, const std::exception& err) {
    throw std::runtime_error(fmt::format("{}: {}", e.file.string(), err.what()));
}

// What building e's figure refuses, "" when it builds.
std::string build_problems(const report::Experiment& e) {
    try {
        (void)report::build_experiment(e);
    } catch (const report::InputError& err) {  // a bad style sheet
        return err.what();
    } catch (const core::DomainError& err) {
        return build_problem(e, err);
    } catch (const std::exception& err) {
        internal_failure(e, err);
    }
    return {};
}

// Cancelled once the events say so (Events::cancelled).
void stop_if_cancelled(const Events& events) {
    if (events.cancelled()) throw Cancelled();
}

// Events::finished when the scope ends, however it ends.
struct Finish {
    Events& events;
    ~Finish() { events.finished(); }
};

// Builds and renders every figure, `jobs` at once, counting them on `events`; the
// problems of bad files, one line each, are thrown together as InputProblems.
struct Built {
    std::optional<report::Rendered> rendered;
    std::vector<report::OutputFile> files;
    double seconds = 0;
};
std::vector<Built> build_all(const std::vector<report::Experiment>& experiments, unsigned jobs,
                             const report::Formats& formats, Events& events) {
    long frames = 0;
    for (const auto& e : experiments) frames += report::animation_frame_count(e);
    events.started(long(experiments.size()), frames);
    const Finish finish{events};
    std::vector<Built> results(experiments.size());
    std::vector<std::string> problems(experiments.size());
    report::parallel_for(experiments.size(), jobs, [&](std::size_t i) {
        stop_if_cancelled(events);
        const auto start = std::chrono::steady_clock::now();
        try {
            results[i].rendered = report::build_experiment(experiments[i]);
        } catch (const report::InputError& e) {  // a bad style sheet
            problems[i] = e.what();
            if (!problems[i].ends_with('\n')) problems[i] += '\n';
            return;
        } catch (const core::DomainError& e) {
            problems[i] = build_problem(experiments[i], e) + "\n";
            return;
        } catch (const std::exception& e) {
            internal_failure(experiments[i], e);
        }
        stop_if_cancelled(events);
        try {
            results[i].files = report::render_outputs(
                *results[i].rendered, formats,
                [&events] {
                    events.frame_done();
                    stop_if_cancelled(events);
                },
                [&events] { stop_if_cancelled(events); });
        } catch (const Cancelled&) {
            throw;
        } catch (const std::exception& e) {
            internal_failure(experiments[i], e);
        }
        events.figure_done();
        results[i].seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    });
    std::string all;
    for (const auto& p : problems) all += p;
    if (!all.empty()) throw InputProblems(all);
    return results;
}

// Each comparison beyond its tolerance, one line each.
std::vector<std::string> failed_comparisons(const std::vector<Built>& results,
                                            const std::vector<std::string>& files, Events& events) {
    std::vector<std::string> failures;
    for (std::size_t i = 0; i < results.size(); ++i)
        for (const report::Metric& m : results[i].rendered->built.metrics)
            if (!m.passed()) {
                failures.push_back(fmt::format("{}: {}: {:.3g} vs tolerance {:.3g}", files[i],
                                               m.name, m.value, m.tolerance));
                events.failure(failures.back());
            }
    return failures;
}

// The HTML page of the run (report/html.hpp).
std::string page_html(const RunArgs& f, const fs::path& dir, const std::vector<Built>& results,
                      const std::vector<report::Rendered>& rendered) {
    std::vector<report::PageFigure> figures;
    for (std::size_t i = 0; i < results.size(); ++i) {
        report::PageFigure page{&rendered[i], {}, {}};
        for (const auto& file : results[i].files) page.files.push_back(file.name);
        page.experiment_sha256 = rendered[i].experiment.sha256;
        figures.push_back(std::move(page));
    }
    return report::report_html(figures, *f.html, {std::string(report::program_version()), dir});
}

// The output directories of a run, each once (two names of one directory are one, compared
// by identity), made and locked in the order of their canonical paths: a concurrent run
// into one of them waits (Events::cancelled gives up), so sets never mix, and what killed
// runs left there is removed (io::OutputDirectory).
class Outputs {
public:
    Outputs(const RunArgs& f, const fs::path& dir, const Events& events) {
        make_directory(dir, f.output.name);
        std::vector<fs::path> dirs{dir};
        for (const Param<fs::path>* file : {&f.paper, &f.html}) {
            if (!file->given()) continue;
            const fs::path d = directory_of(*file);
            make_directory(d, file->name);
            if (std::none_of(dirs.begin(), dirs.end(), [&](const fs::path& o) {
                    return same_file(identity(d), identity(o));
                }))
                dirs.push_back(d);
        }
        std::sort(dirs.begin(), dirs.end(), [](const fs::path& a, const fs::path& b) {
            return identity(a).canonical < identity(b).canonical;
        });
        for (const fs::path& d : dirs)
            dirs_.emplace_back(d, [&events] { stop_if_cancelled(events); });
    }

    // Writes `files` into dir as a set (io::OutputDirectory::write).
    void write(const fs::path& dir, const std::vector<report::OutputFile>& files) {
        std::vector<io::FileBytes> set;
        for (const auto& file : files) set.push_back({file.name, file.bytes});
        const Identity id = identity(dir);
        for (auto& d : dirs_)
            if (same_file(identity(d.path()), id)) return d.write(set);
        throw std::logic_error("api::run: an output directory not locked: " + dir.string());
    }

private:
    std::vector<io::OutputDirectory> dirs_;
};

// Writes every figure's set into dir; the files written.
RunResult write_figures(Outputs& outputs, const RunArgs& f, const fs::path& dir,
                        const std::vector<Built>& results, Events& events) {
    RunResult result;
    for (std::size_t i = 0; i < results.size(); ++i) {
        stop_if_cancelled(events);
        outputs.write(dir, results[i].files);
        std::string names;
        for (const auto& file : results[i].files) {
            names += (names.empty() ? "" : ", ") + file.name;
            result.written.push_back(dir / file.name);
        }
        events.progress(fmt::format("rendered {} -> {}/{{{}}} in {:.2f} s", f.files[i],
                                    dir.string(), names, results[i].seconds));
    }
    return result;
}

// Writes the report PDF and the HTML page when asked for, adding them to `result`.
void write_documents(Outputs& outputs, const RunArgs& f, const fs::path& dir,
                     std::vector<Built>& results, Events& events, RunResult& result) {
    std::vector<report::Rendered> rendered;
    for (auto& r : results) rendered.push_back(std::move(*r.rendered));
    if (f.paper.given()) {
        stop_if_cancelled(events);
        const fs::path& paper = *f.paper;
        outputs.write(directory_of(f.paper),
                      {{paper.filename().string(), report::report_pdf(rendered)}});
        result.written.push_back(paper);
        events.progress(fmt::format("assembled {} ({} figures)", paper.string(), rendered.size()));
    }
    if (f.html.given()) {
        stop_if_cancelled(events);
        const std::string name = f.html->filename().string();
        outputs.write(directory_of(f.html), {{name, page_html(f, dir, results, rendered)}});
        result.written.push_back(directory_of(f.html) / name);
        events.progress(fmt::format("wrote {} ({} figures)", f.html->string(), rendered.size()));
    }
}

}  // namespace

RunResult run(const RunArgs& f, Events& events) {
    if (f.files.empty()) throw UsageError("FILE: expected at least one experiment file, got none");
    const fs::path dir = f.output.given() ? *f.output : fs::path(".");
    const report::Formats formats = read_formats(f.format);
    const unsigned jobs = read_jobs(f.jobs);
    check_destinations(f, dir);
    refuse_stdin_twice(f.files);
    std::vector<report::Experiment> experiments = load_all(f.files);
    apply_formats(experiments, formats, f.format.name);
    refuse_clashes(f, dir, formats, experiments);
    if (f.interrupt_cleanup) io::install_interrupt_cleanup();  // before the threads start
    std::vector<Built> results = build_all(experiments, jobs, formats, events);
    RunResult result;
    try {
        Outputs outputs(f, dir, events);
        result = write_figures(outputs, f, dir, results, events);
        result.failures = failed_comparisons(results, f.files, events);
        write_documents(outputs, f, dir, results, events, result);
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
    refuse_stdin_twice(files);
    std::vector<std::optional<report::Experiment>> loaded(files.size());
    std::vector<Checked> out(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        try {
            loaded[i] = report::load_experiment(files[i]);
            out[i].file = loaded[i]->file.string();
            out[i].kind = loaded[i]->kind();
        } catch (const report::InputError& e) {
            out[i].file = files[i];
            out[i].problems = e.what();
        }
    }
    events.started(long(files.size()), 0);
    const Finish finish{events};
    report::parallel_for(files.size(), std::max(1u, std::thread::hardware_concurrency()),
                         [&](std::size_t i) {
                             if (loaded[i]) out[i].problems = build_problems(*loaded[i]);
                             events.figure_done();
                         });
    return out;
}

}  // namespace quartic::api
