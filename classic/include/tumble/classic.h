// Part I of the book, "physics by hand" (Chapters 2-4): vectors and angles, reflection and time of impact,
// Euler and Verlet integration, Gauss-Seidel relaxation, and the models of the two Part I programs, the
// Pool End Game and the Ball and Spring Toy. No rigid-body engine is involved; units are pixels and ticks.
#pragma once

#include "tumble/classic/ball_spring.h"
#include "tumble/classic/integration.h"
#include "tumble/classic/pool.h"
#include "tumble/classic/random.h"
#include "tumble/classic/reflection.h"
#include "tumble/classic/relaxation.h"
#include "tumble/classic/soft_body.h"
#include "tumble/classic/vectors.h"
