#include <gtest/gtest.h>

#include "subsystems/fe/vtk_writer.h"
