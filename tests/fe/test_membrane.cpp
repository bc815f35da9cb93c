#include <gtest/gtest.h>

#include "subsystems/fe/membrane.h"
