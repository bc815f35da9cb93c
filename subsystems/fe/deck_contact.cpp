#include "subsystems/fe/deck_contact.h"
