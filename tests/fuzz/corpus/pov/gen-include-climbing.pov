#include "../../../../../../../../dev/zero"
