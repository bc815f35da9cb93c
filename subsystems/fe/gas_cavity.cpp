#include "subsystems/fe/gas_cavity.h"
