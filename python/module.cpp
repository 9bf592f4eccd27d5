// SPDX-License-Identifier: BSD-3-Clause
// The Python module `quartic` (docs/design.md §3, "The Python module"): params, solve,
// spacecraft, attitude, pendulum, run and figure of the command layer (src/api). Keyword arguments mirror the
// command's flags (--t-end is t_end), cast to the api's typed arguments and named by the
// keyword: a wrong type raises TypeError, a bad value ValueError from the same checks as
// the command's, its message starting with the keyword ("epsilon: expected a finite
// number, got nan").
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
#include <utility>
#include <variant>
#include <vector>

#include <pybind11/numpy.h>
#include <fmt/format.h>
#include <pybind11/pybind11.h>

#include "api/commands.hpp"
#include "api/environment.hpp"
#include "api/attitude.hpp"
#include "api/pendulum.hpp"
#include "convert.hpp"
#include "core/error.hpp"
#include "docstrings.hpp"
#include "figure.hpp"
#include "plugin/loader.hpp"
#include "report/provenance.hpp"

namespace py = pybind11;
namespace api = quartic::api;
using namespace quartic::python;

namespace {

api::EquationArgs equation(const py::handle& sigma, const py::handle& gamma,
                           const py::handle& epsilon, const py::handle& c4, const py::handle& c2,
                           const py::handle& energy) {
    api::EquationArgs e;
    e.sigma = real("sigma", sigma);
    e.gamma = real("gamma", gamma);
    e.epsilon = real("epsilon", epsilon);
    e.c4 = real("c4", c4);
    e.c2 = real("c2", c2);
    e.energy = real("energy", energy);
    e.x0 = {"x0"};
    e.v0 = {"v0"};
    return e;
}

// The times' arguments; returns the shape of the results.
Shape set_times(api::TimeArgs& times, const py::handle& t, const py::handle& t_end,
                const py::handle& samples, const py::handle& dt) {
    times.t_end = real("t_end", t_end);
    times.samples = integer("samples", samples);
    times.dt = real("dt", dt);
    return read_times(times.t, t);
}

// A command that returns its JSON or, with times, its samples, run with the GIL released.
template <class Samples, class Command, class Args>
py::object json_or_samples(Command command, const Args& a, const Shape& shape) {
    std::variant<quartic::report::Json, Samples> result;
    {
        py::gil_scoped_release computing;
        result = command(a);
    }
    if (const auto* doc = std::get_if<quartic::report::Json>(&result)) return to_python(*doc);
    return to_python(std::move(std::get<Samples>(result)), shape);
}

py::object params(py::object sigma, py::object gamma, py::object epsilon, py::object c4,
                  py::object c2, py::object energy, py::object tol) {
    api::ParamsArgs a;
    a.equation = equation(sigma, gamma, epsilon, c4, c2, energy);
    a.tol = real("tol", tol);
    return to_python(api::params(a));
}

py::dict solve(py::object sigma, py::object gamma, py::object epsilon, py::object c4, py::object c2,
               py::object energy, py::object x0, py::object v0, py::object t, py::object t_end,
               py::object samples, py::object dt, py::object rk4) {
    api::SolveArgs a;
    a.rk4 = flag("rk4", rk4);
    a.equation = equation(sigma, gamma, epsilon, c4, c2, energy);
    a.equation.with_state = true;
    a.equation.x0 = real("x0", x0);
    a.equation.v0 = real("v0", v0);
    const auto shape = set_times(a.times, t, t_end, samples, dt);
    api::Solution s;
    {
        py::gil_scoped_release computing;
        s = api::solve(std::move(a));
    }
    return to_python(std::move(s), shape);
}

py::object spacecraft(py::object inertia, py::object omega, py::object t, py::object t_end,
                      py::object samples, py::object dt, py::object rk4) {
    api::SpacecraftArgs a;
    a.rk4 = flag("rk4", rk4);
    a.inertia = reals("inertia", inertia);
    a.omega = reals("omega", omega);
    const auto shape = set_times(a.times, t, t_end, samples, dt);
    return json_or_samples<api::BodyRates>(api::spacecraft, a, shape);
}

py::object attitude(py::object inertia, py::object omega, py::object t, py::object t_end,
                    py::object samples) {
    api::AttitudeArgs a;
    a.inertia = reals("inertia", inertia);
    a.omega = reals("omega", omega);
    const Shape shape = set_times(a.times, t, t_end, samples, py::none());
    return json_or_samples<api::AttitudeSamples>(api::attitude, a, shape);
}

py::object pendulum(py::object omega0, py::object energy, py::object theta0, py::object dtheta0,
                    py::object tol, py::object t, py::object t_end, py::object samples,
                    py::object dt, py::object rk4) {
    api::PendulumArgs a;
    a.rk4 = flag("rk4", rk4);
    a.omega0 = real("omega0", omega0);
    a.energy = real("energy", energy);
    a.theta0 = real("theta0", theta0);
    a.dtheta0 = real("dtheta0", dtheta0);
    a.tol = real("tol", tol);
    const Shape shape = set_times(a.times, t, t_end, samples, dt);
    return json_or_samples<api::PendulumSamples>(api::pendulum, a, shape);
}

// A path or a list of them, at least one.
std::vector<std::string> experiment_files(const py::handle& paths) {
    if (py::isinstance<py::str>(paths) || py::isinstance<py::bytes>(paths) ||
        py::hasattr(paths, "__fspath__"))
        return {path("path", paths)->string()};
    if (!py::isinstance<py::iterable>(paths))
        throw py::type_error(fmt::format("path: expected a path or a list of paths, got {}",
                                         Py_TYPE(paths.ptr())->tp_name));
    std::vector<std::string> files;
    for (const py::handle item : paths) files.push_back(path("path", item)->string());
    if (files.empty())
        throw py::value_error("path: expected an experiment file or a list of them, got " +
                              py::repr(paths).cast<std::string>());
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
    a.output = quartic::python::path("outdir", outdir);
    a.format = names("formats", formats);
    a.jobs = integer("jobs", jobs);
    a.paper = quartic::python::path("paper", paper);
    a.html = quartic::python::path("html", html);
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
    quartic::api::sanitize_environment();  // before this module starts any thread
    set_module_home();
    m.doc() = quartic::python::doc::module;
    m.attr("__version__") = std::string(quartic::report::program_version());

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
    namespace doc = quartic::python::doc;
    const py::none none;
    const py::bool_ yes(true);
    m.def("params", &params, py::kw_only(), "sigma"_a = none, "gamma"_a = none, "epsilon"_a = none,
          "c4"_a = none, "c2"_a = none, "energy"_a = none, "tol"_a = none, doc::params);
    m.def("solve", &solve, py::kw_only(), "sigma"_a = none, "gamma"_a = none, "epsilon"_a = none,
          "c4"_a = none, "c2"_a = none, "energy"_a = none, "x0"_a = none, "v0"_a = none,
          "t"_a = none, "t_end"_a = none, "samples"_a = none, "dt"_a = none, "rk4"_a = yes,
          doc::solve);
    m.def("spacecraft", &spacecraft, py::kw_only(), "inertia"_a = none, "omega"_a = none,
          "t"_a = none, "t_end"_a = none, "samples"_a = none, "dt"_a = none, "rk4"_a = yes,
          doc::spacecraft);
    m.def("attitude", &attitude, py::kw_only(), "inertia"_a = none, "omega"_a = none, "t"_a = none,
          "t_end"_a = none, "samples"_a = none, doc::attitude);
    m.def("pendulum", &pendulum, py::kw_only(), "omega0"_a = none, "energy"_a = none,
          "theta0"_a = none, "dtheta0"_a = none, "tol"_a = none, "t"_a = none, "t_end"_a = none,
          "samples"_a = none, "dt"_a = none, "rk4"_a = true, doc::pendulum);
    m.def("run", &run, "path"_a, "outdir"_a = none, "formats"_a = none, py::kw_only(),
          "jobs"_a = none, "paper"_a = none, "html"_a = none, "no_fail"_a = false, doc::run);
    bind_figure(m);
}
