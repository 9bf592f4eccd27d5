// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The command's value flags (docs/design.md §3, "The command layer"): each fills one
// argument of the command layer (api/), named by the flag, with the value its text
// reads as (cli/text.hpp). The texts are read once the command line is parsed, in the
// order the flags were registered, so a malformed value is refused with exit status 2.
#include <cstddef>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/commands.hpp"
#include "api/equation.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace quartic::cli {

// The value flags of one subcommand. Keep it where the arguments it fills live (it holds
// references to them and is referred to by the app's callbacks).
class ValueFlags {
public:
    ValueFlags() = default;
    ValueFlags(const ValueFlags&) = delete;
    ValueFlags& operator=(const ValueFlags&) = delete;

    // Registers `name` on app as a flag taking one value (shown as value_name) and names p
    // by it (by the first of "-o,--output"); when given, read() sets p to read(p.name, text)
    // and p.text to the text.
    template <class T, class Read>
    void add(CLI::App& app, api::Param<T>& p, std::string name, std::string value_name,
             std::string description, Read read) {
        p.name = name.substr(0, name.find(','));
        const std::size_t slot = texts_.size();
        texts_.emplace_back();
        add_text(app, std::move(name), std::move(value_name), std::move(description), slot);
        reads_.push_back([this, &p, slot, read] {
            const std::optional<std::string>& text = texts_[slot];
            if (!text) return;
            p.value = read(p.name, *text);
            p.text = *text;
        });
    }

    // A flag whose value is a finite number (read_finite).
    void add_number(CLI::App& app, api::Param<double>& p, std::string name, std::string value_name,
                    std::string description);

    // Reads the text of every flag given into its argument.
    void read() const;

private:
    void add_text(CLI::App& app, std::string name, std::string value_name, std::string description,
                  std::size_t slot);
    std::deque<std::optional<std::string>> texts_;
    std::vector<std::function<void()>> reads_;
};

// Every subcommand of `app`, in the order of --help.
std::vector<const CLI::App*> subcommands(const CLI::App& app);

// "-o --output": every name of a flag.
std::vector<std::string> flag_names(const CLI::Option& opt);

// The names of every flag of `app`, or of those alone that take a value.
enum class Flags { all, taking_values };
std::vector<std::string> flag_names(const CLI::App& app, Flags which = Flags::all);

// --sigma --gamma --epsilon --c4 --c2 --energy, and --x0 --v0 when f.with_state.
void add_equation_flags(CLI::App& app, ValueFlags& flags, api::EquationArgs& f);

// --inertia --omega: the torque-free body of spacecraft and attitude.
void add_body_flags(CLI::App& app, ValueFlags& flags, api::Param<std::vector<double>>& inertia,
                    api::Param<std::vector<double>>& omega);

// --t --t-end --samples, and --dt when with_step.
void add_time_flags(CLI::App& app, ValueFlags& flags, api::TimeArgs& f, bool with_step = true);

}  // namespace quartic::cli
