#include "subsystems/fe/tyre_mesh.h"
