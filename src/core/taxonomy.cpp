#include "core/taxonomy.hpp"
