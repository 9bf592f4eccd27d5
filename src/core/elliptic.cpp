#include "core/elliptic.hpp"
