#include <gtest/gtest.h>

#include "subsystems/fe/hex8.h"
