// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The shared pieces of the figure builders, for the kinds still built in one function
// (figures/KIND.cpp): each header holds one purpose (docs/design.md §1, "Adding a figure
// kind"); a kind in its own folder includes only those it uses.
#include "report/figures/built_figure.hpp"
#include "report/figures/data_json.hpp"
#include "report/figures/frame.hpp"
#include "report/figures/rk4_check.hpp"
#include "report/figures/samples.hpp"
#include "report/figures/text.hpp"
