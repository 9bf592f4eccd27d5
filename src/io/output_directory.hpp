// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A run's files written into one directory (docs/design.md §3, `run`): a reader never sees
// a half-written file, a set of files appears together, two runs into one directory take
// turns, and a run removes only what a run of this program provably left there.
//
//   io::OutputDirectory out("reports");               // waits for another run into it
//   out.write({{"fig.png", png}, {"fig.json", json}});  // both appear, or neither
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace quartic::io {

struct FileBytes {
    std::string name;  // a file name in the directory (no '/')
    std::string_view bytes;
};

// The directories a run stages its files in are named ".quartic-report.tmp-" and twelve
// letters and digits; each holds the file "owner", whose text names the directory's own
// device and inode, so that neither a copy nor a hand-made one passes for a staging
// directory.
inline constexpr std::string_view staging_prefix = ".quartic-report.tmp-";

class OutputDirectory {
public:
    // Takes an exclusive flock on `dir` (which must exist), waiting while another run, in
    // this process or another, holds it; `waiting`, when given, is called every 10 ms while
    // it waits and may throw to give up. Then removes the staging directories killed runs
    // left in `dir` (remove_stale_staging). Throws Error when it cannot lock.
    explicit OutputDirectory(std::filesystem::path dir, const std::function<void()>& waiting = {});
    ~OutputDirectory();  // removes the staging directory, then unlocks
    OutputDirectory(OutputDirectory&&) noexcept;
    OutputDirectory& operator=(OutputDirectory&&) noexcept;

    // Writes the files as a set: each to its temporary in this run's staging directory
    // (made on the first write, mode 0700), fsynced, then every one renamed into place
    // (a signal meanwhile waits for the last rename, interrupt.hpp). A file is created
    // with mode 0666 less the umask, as any program's. Throws Error naming the file on
    // failure (a full disk: "cannot write 'DIR/NAME': No space left on device"), having
    // removed every temporary; files of the set already renamed stay (a rename fails only
    // when the directory itself goes wrong).
    void write(const std::vector<FileBytes>& files);

    const std::filesystem::path& path() const;

private:
    struct State;
    std::unique_ptr<State> s_;
};

// Removes from `dir` every staging directory a killed run left: a directory named
// staging_prefix + 12 letters and digits, owned by this user, whose "owner" file names its
// own device and inode and which holds only regular files. Nothing else is touched (a
// user's ".notes.tmp-backup", another program's temporaries). Call it holding the
// directory's lock (the constructor above does); returns how many it removed.
std::size_t remove_stale_staging(const std::filesystem::path& dir);

}  // namespace quartic::io
