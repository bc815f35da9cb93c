#include <gtest/gtest.h>

#include "subsystems/fe/gas_cavity.h"
