#include "core/spectral.hpp"
