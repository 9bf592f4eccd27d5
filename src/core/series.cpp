#include "core/series.hpp"
