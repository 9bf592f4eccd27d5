// SPDX-License-Identifier: BSD-3-Clause
#include "io/detail/cleanup.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>

#include <fmt/format.h>

#include "io/error.hpp"
#include "io/interrupt.hpp"

namespace quartic::io {
namespace detail {

// The registered paths: a list that only grows, each entry reused once released, so that a
// handler can walk it at any moment (entries are published whole and never freed). An entry
// reused while a handler reads it must not give the handler a mix of two paths: its
// `version` is odd while its path changes, and the handler removes only a copy that the
// same even version held before and after (a seqlock).
constexpr std::size_t path_capacity = 4096;
constexpr int entry_free = 0, entry_held = 1, entry_setting_up = 2;

struct Entry {
    std::atomic<int> state{entry_setting_up};
    std::atomic<unsigned> version{0};
    std::atomic<bool> directory{false};
    Entry* next = nullptr;  // set before it is published, never changed
    char path[path_capacity];
};
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<unsigned>::is_always_lock_free);

namespace {

// Byte by byte through atomic_ref: the handler may read while an owner writes.
void store_path(Entry& e, const std::string& path) {
    e.version.fetch_add(1);
    for (std::size_t i = 0; i <= path.size(); ++i)
        std::atomic_ref<char>(e.path[i]).store(path.c_str()[i], std::memory_order_relaxed);
    e.version.fetch_add(1);
}

// The entry's path into `out` as one registration wrote it; false when it changed meanwhile.
bool load_path(Entry& e, char (&out)[path_capacity]) {
    const unsigned before = e.version.load();
    if (before % 2 != 0) return false;
    for (std::size_t i = 0; i < path_capacity; ++i) {
        out[i] = std::atomic_ref<char>(e.path[i]).load(std::memory_order_relaxed);
        if (out[i] == '\0') break;
    }
    std::atomic_thread_fence(std::memory_order_acquire);
    return e.version.load() == before;
}

std::atomic<Entry*> entries{nullptr};

// The sets being renamed, or `ending` once a signal ends the process; the signal.
constexpr int ending = -1;
std::atomic<int> renaming{0};
std::atomic<int> pending_signal{0};

Entry* claim() {
    for (Entry* e = entries.load(); e != nullptr; e = e->next) {
        int free = entry_free;
        if (e->state.compare_exchange_strong(free, entry_setting_up)) return e;
    }
    auto* e = new Entry;  // never freed: a handler may be reading the list
    e->next = entries.load();
    while (!entries.compare_exchange_weak(e->next, e)) {}
    return e;
}

[[noreturn]] void remove_registered_and_exit(int sig) {
    static char path[path_capacity];  // one handler gets here (renaming is `ending`)
    for (const bool directories : {false, true})
        for (Entry* e = entries.load(); e != nullptr; e = e->next)
            if (e->state.load() == entry_held && e->directory.load() == directories &&
                load_path(*e, path))
                directories ? ::rmdir(path) : ::unlink(path);
    ::_exit(128 + sig);
}

extern "C" void on_interrupt(int sig) {
    pending_signal.store(sig);
    int idle = 0;
    if (renaming.compare_exchange_strong(idle, ending)) remove_registered_and_exit(sig);
    // Sets are being renamed: the last to finish ends the process (~RenamePhase).
}

}  // namespace

Registered::Registered(const std::string& path, Kind kind) {
    if (path.size() >= path_capacity)
        throw Error(fmt::format("cannot write '{}': File name too long", path));
    entry_ = claim();
    store_path(*entry_, path);
    entry_->directory.store(kind == Kind::directory);
    entry_->state.store(entry_held);  // from here a handler removes whatever it names
}

Registered::~Registered() { entry_->state.store(entry_free); }

RenamePhase::RenamePhase() {
    int n = renaming.load();
    for (;;) {
        if (n == ending)
            for (;;) ::pause();  // a handler is ending the process
        if (renaming.compare_exchange_weak(n, n + 1)) return;
    }
}

RenamePhase::~RenamePhase() {
    if (renaming.fetch_sub(1) != 1) return;  // other sets still renaming: the last one ends it
    const int sig = pending_signal.load();
    int idle = 0;
    if (sig != 0 && renaming.compare_exchange_strong(idle, ending)) remove_registered_and_exit(sig);
}

}  // namespace detail

void install_interrupt_cleanup() {
    struct sigaction sa {};
    sa.sa_handler = detail::on_interrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;
    for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
        struct sigaction old {};
        // A signal ignored by the parent (nohup, a background job's SIGINT) stays ignored.
        if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        ::sigaction(sig, &sa, nullptr);
    }
}

}  // namespace quartic::io
