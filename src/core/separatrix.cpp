#include "core/separatrix.hpp"
