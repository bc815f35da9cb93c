#include <gtest/gtest.h>

#include "subsystems/fe/deck_contact.h"
