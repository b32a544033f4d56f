#pragma once

// A core header that includes a module above core: the layering check must refuse it.
#include "reliefseg/relief/contour.h"
