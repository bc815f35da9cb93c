#include <gtest/gtest.h>

#include "subsystems/fe/tyre_mesh.h"
