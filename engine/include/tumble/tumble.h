// Tumble: one header that brings in the whole engine. Per-module headers can be included instead.
#pragma once

// Common
#include "tumble/aabb.h"
#include "tumble/error.h"
#include "tumble/growable_stack.h"
#include "tumble/math.h"
#include "tumble/settings.h"
#include "tumble/sweep.h"
