// Everything a plugin author needs.
#pragma once

#include "perspecta/geometry.hpp"
#include "perspecta/messages.hpp"
#include "perspecta/node.hpp"
#include "perspecta/plugin.hpp"
#include "perspecta/ports.hpp"
#include "perspecta/roles.hpp"
