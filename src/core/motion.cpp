#include "core/motion.hpp"
