#include "subsystems/fe/vtk_writer.h"
