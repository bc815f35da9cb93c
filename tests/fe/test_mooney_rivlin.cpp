#include <gtest/gtest.h>

#include "subsystems/fe/mooney_rivlin.h"
