// Seeded, deterministic scenes of many spheres for the benchmarks and tests: each
// returns a scene that passes rc::validateScene, with spheres[0] (the sphere the viewer's
// drag edits) visible from the eye. Unless a scene says otherwise the camera is the AS4 one
// (eye at the origin, viewport z = -3 spanning -1..1) and the lights are AS4-like (one
// ambient, one directional, one point light).
#pragma once

#include "host/scene/scene.h"

namespace rc::scenes {

// `count` equal spheres on a roughly square grid in the plane z = -kFieldDepth, sized so the
// grid fills the view frustum and neighbouring spheres nearly touch. count >= 1.
Scene sphereField(int count);

// `count` spheres of radius 0.5 one behind another along the view axis (centres at
// z = -10 - 1.5k, with a tiny fixed-seed jitter across it), all inside a few screen tiles:
// the adversarial case for per-tile lists. count >= 1.
Scene depthStack(int count);

// Haines' Standard Procedural Databases "balls" sphereflake of `level` generations
// (1 + 9 + 81 + ... spheres: 820 at level 3, 7381 at level 4), followed by one huge ground
// sphere, seen from SPD's viewpoint (2.1, 1.3, 1.7) looking at the origin, z up, 45 degrees.
// level >= 0.
Scene sphereflake(int level);

// `count` spheres with radii log-uniform in [1e-3, 3] at random positions, mostly in the
// view, some behind the eye and some overlapping a neighbour, followed by one huge ground
// sphere (count + 1 spheres in all). No sphere contains the eye or hides spheres[0].
// count >= 1.
Scene clutter(int count, unsigned seed);

} // namespace rc::scenes
