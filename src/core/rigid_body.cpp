#include "core/rigid_body.hpp"
