#include "subsystems/fe/mooney_rivlin.h"
