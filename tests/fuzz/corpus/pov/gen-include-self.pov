#include "fuzz.pov"
