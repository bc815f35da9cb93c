#include "subsystems/fe/hex8.h"
