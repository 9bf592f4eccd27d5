#include "core/rk4.hpp"
