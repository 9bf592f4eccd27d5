// SPDX-License-Identifier: BSD-3-Clause
// run and check: YAML experiments in, figures and reports out (docs/design.md §3). Every
// file is read and checked before anything is written, and every output is rendered in
// memory before it is written, so bad input leaves no output.
#include "report/run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <sys/stat.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/error.hpp"
#include "io/error.hpp"
#include "io/interrupt.hpp"
#include "io/output_directory.hpp"
#include "plot/style.hpp"
#include "render3d/renderer.hpp"
#include "report/diagnostics.hpp"
#include "report/html.hpp"
#include "report/kinds/registry.hpp"
#include "report/layout_warnings.hpp"
#include "report/parallel.hpp"
#include "report/provenance.hpp"

namespace quartic::report {
namespace {

namespace fs = std::filesystem;

// Standard input can be read once: `-` at most once among the files, refused before any
// is read.
void refuse_stdin_twice(const std::vector<std::string>& files) {
    const auto times = std::count(files.begin(), files.end(), stdin_file);
    if (times > 1)
        throw RunRefused(
            RunRefused::Cause::argument,
            fmt::format("FILE: expected '{}' (standard input) at most once, got it {} times",
                        stdin_file, times));
}

// The experiments, all read and checked; every file's diagnostics are gathered and the
// run is refused when any file is bad.
std::vector<Experiment> load_all(const std::vector<std::string>& files) {
    refuse_stdin_twice(files);
    std::vector<Experiment> out;
    std::string problems;
    for (const std::string& f : files) {
        try {
            out.push_back(load_experiment(f));
        } catch (const InputError& e) {
            problems += e.what();
            if (!problems.ends_with('\n')) problems += '\n';
        }
    }
    if (!problems.empty()) throw RunRefused(RunRefused::Cause::input, problems);
    return out;
}

// The run's animation formats replace each experiment's own; naming one when no
// experiment animates is a mistake worth a word.
void apply_formats(std::vector<Experiment>& experiments, const Formats& formats,
                   const std::string& name) {
    const auto refuse = [&name](const std::string& what) {
        throw RunRefused(RunRefused::Cause::argument, fmt::format("{}: {}", name, what));
    };
    try {
        for (auto& e : experiments) apply_formats(e, formats);
    } catch (const std::invalid_argument& e) {
        refuse(e.what());
    }
    if (!formats.animation || formats.animation->empty()) return;
    const bool any = std::any_of(experiments.begin(), experiments.end(),
                                 [](const auto& e) { return animation_frame_count(e) > 0; });
    if (!any)
        refuse(fmt::format("expected an experiment that animates (kind {}) for {}, got none",
                           fmt::join(animated_kind_names(), ", "),
                           to_string(formats.animation->front())));
}

void make_directory(const fs::path& dir, const std::string& name) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir))
        throw io::Error(fmt::format("{}: cannot create the directory '{}': {}", name, dir.string(),
                                    ec ? ec.message() : "a file of that name exists"));
}

// The directory a file destination writes into.
fs::path directory_of(const Destination& file) {
    return file.path.has_parent_path() ? file.path.parent_path() : fs::path(".");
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
    std::string flag;  // the argument that placed it: -o or --paper
    std::string from;  // "the figure of FILE" or "the report"
    Identity id;
};

// What the HTML page adds to each figure's set (pipeline.hpp, PageFiles): the experiment's
// copy, unless the experiment is that very file (read from the figures' directory), and
// the poster of its MP4.
std::vector<PageFiles> page_files(const RunSettings& s,
                                  const std::vector<Experiment>& experiments) {
    std::vector<PageFiles> out(experiments.size());
    if (!s.html) return out;
    for (std::size_t i = 0; i < experiments.size(); ++i) {
        const Experiment& e = experiments[i];
        out[i].experiment =
            from_stdin(e) ||
            !same_file(identity(e.file), identity(s.output.path / experiment_copy_name(e)));
        out[i].poster = writes_mp4(e);
    }
    return out;
}

// Every file the run will write, in the order written.
std::vector<Planned> planned_outputs(const RunSettings& s,
                                     const std::vector<Experiment>& experiments,
                                     const std::vector<PageFiles>& page) {
    std::vector<Planned> outputs;
    for (std::size_t i = 0; i < experiments.size(); ++i) {
        std::vector<std::string> names = output_names(experiments[i], s.formats);
        for (std::string& n : page_output_names(experiments[i], page[i])) names.push_back(n);
        for (const auto& n : names)
            outputs.push_back({s.output.path / n,
                               s.output.name,
                               fmt::format("the figure of {}", s.files[i]),
                               {}});
    }
    if (s.paper) outputs.push_back({s.paper->path, s.paper->name, "the report", {}});
    if (s.html) outputs.push_back({s.html->path, s.html->name, "the HTML page", {}});
    for (auto& o : outputs) o.id = identity(o.path);
    return outputs;
}

using Inputs = std::vector<std::pair<fs::path, Identity>>;

// The files the run reads: the experiments and their style sheets.
Inputs inputs_of(const std::vector<Experiment>& experiments) {
    Inputs inputs;
    for (const auto& e : experiments) {
        if (!from_stdin(e)) inputs.emplace_back(e.file, identity(e.file));
        if (e.figure.style) inputs.emplace_back(*e.figure.style, identity(*e.figure.style));
    }
    return inputs;
}

// Why outputs[i] may not be written ("" when it may): it is a directory or a special
// file, or it would replace an input or an earlier output of the run.
std::string clash(const std::vector<Planned>& outputs, std::size_t i, const Inputs& inputs) {
    const Planned& o = outputs[i];
    if (o.id.exists && S_ISDIR(o.id.mode)) return "is a directory, not a file it may replace";
    if (o.id.exists && !S_ISREG(o.id.mode))
        return "is a special file (a device, FIFO or socket), not a file it may replace";
    for (const auto& [in, in_id] : inputs)
        if (same_file(o.id, in_id)) return fmt::format("would overwrite the input {}", in.string());
    for (std::size_t j = 0; j < i; ++j)
        if (same_output(o.path, outputs[j].path))
            return fmt::format("would overwrite {} ({}), written by the same run",
                               outputs[j].path.string(), outputs[j].from);
    return {};
}

// Refuses, before anything is rendered, an output that would replace an input (an
// experiment or its style sheet), a special file or directory, or another output of the
// same run: one line per clash, naming both, exit 2.
void refuse_clashes(const RunSettings& s, const std::vector<Experiment>& experiments,
                    const std::vector<PageFiles>& page) {
    const std::vector<Planned> outputs = planned_outputs(s, experiments, page);
    const Inputs inputs = inputs_of(experiments);
    std::string problems;
    for (std::size_t i = 0; i < outputs.size(); ++i)
        if (const std::string what = clash(outputs, i, inputs); !what.empty())
            problems += fmt::format("quartic-report run: {}: {} ({}) {}\n", outputs[i].flag,
                                    outputs[i].path.string(), outputs[i].from, what);
    if (!problems.empty()) throw RunRefused(RunRefused::Cause::input, problems);
}

// An internal failure while building or rendering e's figure, named by its file (exit 1,
// as every other exception that is not bad input).
[[noreturn]] void internal_failure(const Experiment& e, const std::exception& err) {
    throw std::runtime_error(fmt::format("{}: {}", e.file.string(), err.what()));
}

// Cancelled once the events say so (RunEvents::cancelled).
void stop_if_cancelled(const RunEvents& events) {
    if (events.cancelled()) throw Cancelled();
}

// RunEvents::finished when the scope ends, however it ends.
struct Finish {
    RunEvents& events;
    ~Finish() { events.finished(); }
};

// One figure of the run, built and rendered in memory.
struct Built {
    std::optional<Rendered> rendered;
    std::vector<OutputFile> files;
    std::vector<std::string> warnings;  // its layout faults (report/layout_warnings.hpp)
    double seconds = 0;
};

// What build_all makes: every figure, and the report PDF when the run asks for one.
struct BuiltRun {
    std::vector<Built> figures;
    std::optional<std::string> paper;
};

// A figure on its way: its output jobs (output_jobs, then the page's files) and their
// files, each in its own place so that the order does not depend on the threads.
struct Progress {
    std::chrono::steady_clock::time_point start;
    std::vector<OutputJob> jobs;
    std::vector<std::vector<OutputFile>> parts;
    std::atomic<std::size_t> left{0};
};

// One step of a run: build figure `figure` (job < 0), render its output job `job`, or
// assemble the report PDF (figure past the last), once every figure is built.
struct Step {
    std::size_t figure;
    int job = -1;
};

// Builds figure i and spawns the renderings of its files.
template <class Spawn>
void build_step(std::size_t i, const Experiment& e, const Formats& formats, PageFiles page,
                RunEvents& events, Built& built, Progress& p, std::string& problems,
                const Spawn& spawn) {
    p.start = std::chrono::steady_clock::now();
    built.rendered = build_or_refuse(e, problems);
    if (!built.rendered) {
        if (!problems.ends_with('\n')) problems += '\n';
        return;
    }
    const Rendered& r = *built.rendered;
    built.warnings = layout_warnings(r);
    p.jobs = output_jobs(r, formats, [&events] {
        events.frame_done();
        stop_if_cancelled(events);
    });
    if (page.experiment || page.poster)
        p.jobs.push_back({[&r, page] { return page_outputs(r, page); }, page.poster});
    p.parts.resize(p.jobs.size());
    p.left = p.jobs.size();
    for (std::size_t k = p.jobs.size(); k-- > 0;) spawn(Step{i, int(k)});
}

// Renders output job k of a built figure; the last of them hands the figure's files over
// in order and counts it done.
void render_step(int k, const Experiment& e, RunEvents& events, Built& built, Progress& p) {
    try {
        p.parts[std::size_t(k)] = p.jobs[std::size_t(k)].render();
    } catch (const Cancelled&) {
        throw;
    } catch (const std::exception& err) {
        internal_failure(e, err);
    }
    if (--p.left > 0) return;
    for (auto& part : p.parts)
        for (OutputFile& f : part) built.files.push_back(std::move(f));
    events.figure_done();
    built.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - p.start).count();
}

// The report PDF of every figure, in the order of the files (report_pdf).
std::string assemble_paper(const std::vector<Built>& figures) {
    std::vector<const Rendered*> rendered;
    for (const Built& b : figures) rendered.push_back(&*b.rendered);
    return report_pdf(rendered);
}

// A figure's work as a share of the budgets (kinds/work.hpp: each about a minute on the
// 2-core machine; a 3D view about 0.1 s, 1/600 of one), only to start the longest first:
// a run then does not end waiting for a long one begun last.
double budget_share(const Experiment& e) {
    const Work w = estimate_work(e.spec, e.figure);
    return w.rk4_steps.value / rk4_step_budget + w.frame_pixels.value / frame_pixel_budget +
           w.views.count / 600.0;
}

// Whether a figure draws both 3D views and an animation: its frames wait for the GL
// module, and its build (the motion, the meshes) shapes little text, so the module can
// load beside it. Loaded that early, the stills' builds, whose text starts Pango's
// threads, would wait on the load instead (docs/design.md §4).
bool animates_views(const std::vector<Experiment>& experiments) {
    return std::any_of(experiments.begin(), experiments.end(), [](const Experiment& e) {
        const Work w = estimate_work(e.spec, e.figure);
        return w.views.count > 0 && w.frame_pixels.value > 0;
    });
}

// Loads the GL module on a thread of its own; a failure is left to the first view that
// needs the module, which reports it.
std::jthread load_gl_module() {
    return std::jthread([] {
        try {
            (void)render3d::module_path();
        } catch (const std::exception&) {  // reported again where it matters
        }
    });
}

// Builds and renders every figure on `jobs` threads, each of its files a job of its own
// (run_tasks: a figure's files are rendered once it is built, beside the other figures'
// work; its rasters one at a time, so that the run keeps one), and the report PDF when
// `paper`, once every figure is built; counts them on `events`. The problems of bad
// files, one line each, are thrown together as RunRefused.
BuiltRun build_all(const std::vector<Experiment>& experiments, unsigned jobs,
                   const Formats& formats, const std::vector<PageFiles>& page, bool paper,
                   RunEvents& events) {
    long frames = 0;
    for (const auto& e : experiments) frames += animation_frame_count(e);
    events.started(long(experiments.size()), frames);
    const Finish finish{events};
    const std::size_t n = experiments.size();
    BuiltRun run{std::vector<Built>(n), std::nullopt};
    std::vector<Progress> progress(n);
    std::vector<std::string> problems(n);
    std::atomic<std::size_t> unbuilt{n}, refused{0};
    std::vector<Step> builds;
    for (std::size_t i = 0; i < n; ++i) builds.push_back({i});
    std::vector<double> cost;
    for (const Experiment& e : experiments) cost.push_back(budget_share(e));
    std::stable_sort(builds.begin(), builds.end(),
                     [&](const Step& a, const Step& b) { return cost[a.figure] > cost[b.figure]; });
    run_tasks(
        std::move(builds), jobs,
        [&](const Step& s, const auto& spawn) {
            stop_if_cancelled(events);
            const std::size_t i = s.figure;
            if (i == n) {
                run.paper = assemble_paper(run.figures);
            } else if (s.job >= 0) {
                render_step(s.job, experiments[i], events, run.figures[i], progress[i]);
            } else {
                build_step(i, experiments[i], formats, page[i], events, run.figures[i], progress[i],
                           problems[i], spawn);
                if (!run.figures[i].rendered) ++refused;
                if (--unbuilt == 0 && paper && refused == 0) spawn(Step{n});
            }
        },
        [&](const Step& s) {
            return s.job >= 0 && progress[s.figure].jobs[std::size_t(s.job)].draws_raster;
        });
    std::string all;
    for (const auto& p : problems) all += p;
    if (!all.empty()) throw RunRefused(RunRefused::Cause::input, all);
    return run;
}

// Each comparison beyond its tolerance, one line each.
std::vector<std::string> failed_comparisons(const std::vector<Built>& results,
                                            const std::vector<std::string>& files,
                                            RunEvents& events) {
    std::vector<std::string> failures;
    for (std::size_t i = 0; i < results.size(); ++i)
        for (const Metric& m : results[i].rendered->built.metrics)
            if (!m.passed()) {
                failures.push_back(fmt::format("{}: {}: {:.3g} vs tolerance {:.3g}", files[i],
                                               m.name, m.value, m.tolerance));
                events.failure(failures.back());
            }
    return failures;
}

// Each layout fault of the figures, one line each (report/layout_warnings.hpp).
std::vector<std::string> layout_faults(const std::vector<Built>& results, RunEvents& events) {
    std::vector<std::string> warnings;
    for (const Built& b : results)
        for (const std::string& w : b.warnings) {
            events.warning(w);
            warnings.push_back(w);
        }
    return warnings;
}

// The HTML page of the run (report/html.hpp).
std::string page_html(const RunSettings& s, const std::vector<Built>& results,
                      const std::vector<Rendered>& rendered) {
    std::vector<PageFigure> figures;
    for (std::size_t i = 0; i < results.size(); ++i) {
        PageFigure page{&rendered[i], {}, {}};
        for (const auto& file : results[i].files) page.files.push_back(file.name);
        page.experiment_sha256 = rendered[i].experiment.sha256;
        figures.push_back(std::move(page));
    }
    return report_html(figures, s.html->path, {std::string(program_version()), s.output.path});
}

// The output directories of a run, each once (two names of one directory are one, compared
// by identity), made and locked in the order of their canonical paths: a concurrent run
// into one of them waits (RunEvents::cancelled gives up), so sets never mix, and what killed
// runs left there is removed (io::OutputDirectory).
class Outputs {
public:
    Outputs(const RunSettings& s, const RunEvents& events) {
        make_directory(s.output.path, s.output.name);
        std::vector<fs::path> dirs{s.output.path};
        for (const std::optional<Destination>* file : {&s.paper, &s.html}) {
            if (!*file) continue;
            const fs::path d = directory_of(**file);
            make_directory(d, (*file)->name);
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
    void write(const fs::path& dir, const std::vector<OutputFile>& files) {
        std::vector<io::FileBytes> set;
        for (const auto& file : files) set.push_back({file.name, file.bytes});
        const Identity id = identity(dir);
        for (auto& d : dirs_)
            if (same_file(identity(d.path()), id)) return d.write(set);
        throw std::logic_error("report::Run: an output directory not locked: " + dir.string());
    }

private:
    std::vector<io::OutputDirectory> dirs_;
};

// Writes every figure's set into the output directory; the files written.
RunResult write_figures(Outputs& outputs, const RunSettings& s, const std::vector<Built>& results,
                        RunEvents& events) {
    const fs::path& dir = s.output.path;
    RunResult result;
    for (std::size_t i = 0; i < results.size(); ++i) {
        stop_if_cancelled(events);
        outputs.write(dir, results[i].files);
        std::string names;
        for (const auto& file : results[i].files) {
            names += (names.empty() ? "" : ", ") + file.name;
            result.written.push_back(dir / file.name);
        }
        events.progress(fmt::format("rendered {} -> {}/{{{}}} in {:.2f} s", s.files[i],
                                    dir.string(), names, results[i].seconds));
    }
    return result;
}

// Writes the report PDF and the HTML page when asked for, adding them to `result`.
void write_documents(Outputs& outputs, const RunSettings& s, BuiltRun& run, RunEvents& events,
                     RunResult& result) {
    std::vector<Built>& results = run.figures;
    std::vector<Rendered> rendered;
    for (auto& r : results) rendered.push_back(std::move(*r.rendered));
    if (s.paper) {
        stop_if_cancelled(events);
        const fs::path& paper = s.paper->path;
        outputs.write(directory_of(*s.paper), {{paper.filename().string(), *run.paper}});
        result.written.push_back(paper);
        events.progress(fmt::format("assembled {} ({} figures)", paper.string(), rendered.size()));
    }
    if (s.html) {
        stop_if_cancelled(events);
        const std::string name = s.html->path.filename().string();
        outputs.write(directory_of(*s.html), {{name, page_html(s, results, rendered)}});
        result.written.push_back(directory_of(*s.html) / name);
        events.progress(
            fmt::format("wrote {} ({} figures)", s.html->path.string(), rendered.size()));
    }
}

}  // namespace

// A core refusal while building a figure is said against its file (the readers already
// refuse what they can with FILE:LINE:COL; what is left is the figure as a whole).
std::optional<Rendered> build_or_refuse(const Experiment& e, std::string& problems) {
    try {
        return build_experiment(e);
    } catch (const InputError& err) {  // a bad style sheet
        problems = err.what();
    } catch (const core::DomainError& err) {
        problems =
            Diagnostic{e.file.string(), Position{},
                       fmt::format("expected a figure the core can compute, got {}", err.what())}
                .to_string();
    } catch (const std::exception& err) {
        internal_failure(e, err);
    }
    return std::nullopt;
}

Run::Run(RunSettings settings) : settings_(std::move(settings)) {
    plot::start_loading_fonts();  // while the files are read and the figures computed
    experiments_ = load_all(settings_.files);
    apply_formats(experiments_, settings_.formats, settings_.formats_name);
    page_files_ = page_files(settings_, experiments_);
    refuse_clashes(settings_, experiments_, page_files_);
}

RunResult Run::execute(RunEvents& events) {
    if (settings_.interrupt_cleanup) io::install_interrupt_cleanup();  // before the threads
    const std::jthread gl_loader = animates_views(experiments_) ? load_gl_module() : std::jthread();
    BuiltRun run = build_all(experiments_, settings_.jobs, settings_.formats, page_files_,
                             settings_.paper.has_value(), events);
    Outputs outputs(settings_, events);
    RunResult result = write_figures(outputs, settings_, run.figures, events);
    result.failures = failed_comparisons(run.figures, settings_.files, events);
    result.warnings = layout_faults(run.figures, events);
    write_documents(outputs, settings_, run, events, result);
    return result;
}

std::vector<Checked> check(const std::vector<std::string>& files, RunEvents& events) {
    refuse_stdin_twice(files);
    std::vector<std::optional<Experiment>> loaded(files.size());
    std::vector<Checked> out(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        try {
            loaded[i] = load_experiment(files[i]);
            out[i].file = loaded[i]->file.string();
            out[i].kind = loaded[i]->kind();
        } catch (const InputError& e) {
            out[i].file = files[i];
            out[i].problems = e.what();
        }
    }
    events.started(long(files.size()), 0);
    const Finish finish{events};
    parallel_for(files.size(), std::max(1u, std::thread::hardware_concurrency()),
                 [&](std::size_t i) {
                     if (loaded[i])
                         if (const auto r = build_or_refuse(*loaded[i], out[i].problems))
                             out[i].warnings = layout_warnings(*r);
                     events.figure_done();
                 });
    for (const Checked& c : out)
        for (const std::string& w : c.warnings) events.warning(w);
    return out;
}

}  // namespace quartic::report
