#include "subsystems/fe/membrane.h"
