// The Python module `quartic` (docs/design.md §3, "The Python module"): params, solve,
// spacecraft and run of the command layer (src/api). Keyword arguments mirror the
// command's flags (--t-end is t_end) and reach the same checks as their text, so a bad
// argument raises ValueError with the message the command prints after its
// "quartic-report SUB: " prefix.
#include <dlfcn.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "api/commands.hpp"
#include "convert.hpp"
#include "core/errors.hpp"
#include "plugin/loader.hpp"

namespace py = pybind11;
namespace api = quartic::api;
using namespace quartic::python;

namespace {

void set_equation(api::EquationArgs& e, const py::handle& sigma, const py::handle& gamma,
                  const py::handle& epsilon, const py::handle& c4, const py::handle& c2,
                  const py::handle& energy) {
    set_text(e.sigma, sigma);
    set_text(e.gamma, gamma);
    set_text(e.epsilon, epsilon);
    set_text(e.c4, c4);
    set_text(e.c2, c2);
    set_text(e.energy, energy);
}

py::object params(py::object sigma, py::object gamma, py::object epsilon, py::object c4,
                  py::object c2, py::object energy, py::object tol) {
    api::ParamsArgs a;
    set_equation(a.equation, sigma, gamma, epsilon, c4, c2, energy);
    set_text(a.tol, tol);
    return to_python(api::params(a));
}

py::dict solve(py::object sigma, py::object gamma, py::object epsilon, py::object c4, py::object c2,
               py::object energy, py::object x0, py::object v0, py::object t, py::object t_end,
               py::object samples, py::object dt) {
    api::SolveArgs a;
    set_equation(a.equation, sigma, gamma, epsilon, c4, c2, energy);
    set_text(a.equation.x0, x0);
    set_text(a.equation.v0, v0);
    const auto shape = set_times(a.times, t);
    set_text(a.times.t_end, t_end);
    set_text(a.times.samples, samples);
    set_text(a.times.dt, dt);
    api::Solution s;
    {
        py::gil_scoped_release computing;
        s = api::solve(a);
    }
    return to_python(s, shape);
}

py::object spacecraft(py::object inertia, py::object omega, py::object t, py::object t_end,
                      py::object samples, py::object dt) {
    api::SpacecraftArgs a;
    set_list_text(a.inertia, inertia);
    set_list_text(a.omega, omega);
    const auto shape = set_times(a.times, t);
    set_text(a.times.t_end, t_end);
    set_text(a.times.samples, samples);
    set_text(a.times.dt, dt);
    std::variant<quartic::report::Json, api::BodyRates> result;
    {
        py::gil_scoped_release computing;
        result = api::spacecraft(a);
    }
    if (const auto* doc = std::get_if<quartic::report::Json>(&result)) return to_python(*doc);
    return to_python(std::get<api::BodyRates>(result), shape);
}

// A path or a list of them, at least one.
std::vector<std::string> experiment_files(const py::handle& path) {
    api::Arg file{"FILE"};
    std::vector<std::string> files;
    if (py::isinstance<py::str>(path) || py::isinstance<py::bytes>(path) ||
        py::hasattr(path, "__fspath__")) {
        set_path_text(file, path, "path");
        return {*file.text};
    }
    for (const py::handle item : path) {
        set_path_text(file, item, "path");
        files.push_back(*file.text);
    }
    if (files.empty())
        throw py::value_error("path: expected an experiment file or a list of them, got " +
                              py::repr(path).cast<std::string>());
    return files;
}

// No progress lines, no bar; cancelled once the watcher says so.
class Quiet : public api::Events {
public:
    bool cancelled() const noexcept override { return stop.load(); }
    std::atomic<bool> stop{false};
};

// api::run on a thread of its own, SIGINT, SIGTERM and SIGHUP blocked there (they go to
// the interpreter's thread), while this one, the GIL released, looks at the interpreter's
// signals every 20 ms: a handler that raises (Ctrl-C's KeyboardInterrupt) cancels the run,
// which stops at its next figure, frame or set and leaves no temporary, and the exception
// is raised here. Python runs signal handlers in the main thread only, so a run called
// from another thread is not interrupted.
api::RunResult run_watched(const api::RunArgs& a) {
    Quiet events;
    api::RunResult result;
    std::exception_ptr failure;
    bool interrupted = false;
    {
        py::gil_scoped_release computing;
        std::mutex m;
        std::condition_variable ended;
        bool done = false;
        sigset_t block, old;
        sigemptyset(&block);
        for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&block, sig);
        pthread_sigmask(SIG_BLOCK, &block, &old);  // the worker starts with them blocked
        std::thread worker([&] {
            try {
                result = api::run(a, events);
            } catch (...) {
                failure = std::current_exception();
            }
            std::lock_guard lock(m);
            done = true;
            ended.notify_all();
        });
        pthread_sigmask(SIG_SETMASK, &old, nullptr);
        std::unique_lock lock(m);
        while (!ended.wait_for(lock, std::chrono::milliseconds(20), [&] { return done; })) {
            if (interrupted) continue;
            lock.unlock();
            {
                py::gil_scoped_acquire watching;
                interrupted = PyErr_CheckSignals() != 0;  // the exception stays set
            }
            events.stop = interrupted;
            lock.lock();
        }
        lock.unlock();
        worker.join();
    }
    if (interrupted) throw py::error_already_set();
    if (failure) std::rethrow_exception(failure);
    return result;
}

py::list run(py::object path, py::object outdir, py::object formats, py::object jobs,
             py::object paper, py::object html, bool no_fail) {
    api::RunArgs a;
    a.files = experiment_files(path);
    set_path_text(a.output, outdir, "outdir");
    set_list_text(a.format, formats);
    set_text(a.jobs, jobs);
    set_path_text(a.paper, paper, "paper");
    set_path_text(a.html, html, "html");
    a.no_fail = no_fail;
    const api::RunResult result = run_watched(a);
    py::list written;
    for (const auto& f : result.written) written.append(f.string());
    return written;
}

// The message of an error that ends in a newline (InputProblems' lines), without it.
std::string trimmed(std::string message) {
    while (!message.empty() && message.back() == '\n') message.pop_back();
    return message;
}

// The 3D and MP4 modules are found from this file's directory, where it is installed
// (QUARTIC_MODULE_DIR_FROM_PYTHON, python/CMakeLists.txt) or in the build tree.
void set_module_home() {
    Dl_info self{};
    if (::dladdr(reinterpret_cast<void*>(&set_module_home), &self) == 0 || !self.dli_fname) return;
    std::error_code ec;
    const auto file = std::filesystem::canonical(self.dli_fname, ec);
    if (!ec) quartic::plugin::set_home(file.parent_path(), QUARTIC_MODULE_DIR_FROM_PYTHON);
}

}  // namespace

PYBIND11_MODULE(quartic, m) {
    set_module_home();
    m.doc() =
        "Exact Fourier series of the quartic oscillator and the torque-free rigid body "
        "(quartic-report's commands params, solve, spacecraft and run). Keyword arguments "
        "mirror the command's flags; a bad one raises ValueError with the command's message.";

    // run() wrote every file but a comparison failed its tolerance (the command's exit
    // status 3); .files and .failures say which. Never destroyed: the interpreter owns it.
    static const auto& comparisons_failed =
        *new py::exception<api::ComparisonsFailed>(m, "ComparisonsFailed");
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const api::ComparisonsFailed& e) {
            py::object error = py::handle(comparisons_failed.ptr())(e.what());  // an instance
            py::list files, failures;
            for (const auto& f : e.result.written) files.append(f.string());
            for (const auto& f : e.result.failures) failures.append(f);
            error.attr("files") = files;
            error.attr("failures") = failures;
            PyErr_SetObject(comparisons_failed.ptr(), error.ptr());
        } catch (const api::UsageError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const api::InputProblems& e) {
            PyErr_SetString(PyExc_ValueError, trimmed(e.what()).c_str());
        } catch (const quartic::core::DomainError& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const api::OutputError& e) {
            PyErr_SetString(PyExc_OSError, e.what());
        }
    });

    using namespace py::literals;
    const py::none none;
    m.def("params", &params, py::kw_only(), "sigma"_a = none, "gamma"_a = none, "epsilon"_a = none,
          "c4"_a = none, "c2"_a = none, "energy"_a = none, "tol"_a = none,
          "The spectral parameters and harmonics of one motion: the dict of `quartic-report "
          "params` (backbone sigma, gamma, epsilon or physical c4, c2, energy; tol).");
    m.def("solve", &solve, py::kw_only(), "sigma"_a = none, "gamma"_a = none, "epsilon"_a = none,
          "c4"_a = none, "c2"_a = none, "energy"_a = none, "x0"_a = none, "v0"_a = none,
          "t"_a = none, "t_end"_a = none, "samples"_a = none, "dt"_a = none,
          "q(t) from the series and from RK4 at the times t (an array) or t_end/samples: "
          "{t, q_spectral, q_rk4, dt, energy_drift, extent, left_forward, left_backward}, "
          "as `quartic-report solve`.");
    m.def("spacecraft", &spacecraft, py::kw_only(), "inertia"_a = none, "omega"_a = none,
          "t"_a = none, "t_end"_a = none, "samples"_a = none, "dt"_a = none,
          "A torque-free body: without times the dict of `quartic-report spacecraft`, with "
          "them {t, w_spectral, w_rk4 (t's shape + (3,)), dt, energy_drift, L2_drift}.");
    m.def("run", &run, "path"_a, "outdir"_a = none, "formats"_a = none, py::kw_only(),
          "jobs"_a = none, "paper"_a = none, "html"_a = none, "no_fail"_a = false,
          "Runs experiment files as `quartic-report run` (outdir is -o, formats --format, "
          "a str or a list) and returns the paths written.");
}
