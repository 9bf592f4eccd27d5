#include "report/figures/builders.hpp"
