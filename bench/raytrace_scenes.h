// The scenes of shadows and mirror reflections for the benchmarks, the tests
// and make_scene: the AS4 scene with both its lights casting shadows, that with mirrors,
// and a hall of mirrors. Fixed, not random: each is one scene.
#pragma once

#include "host/scene/scene.h"

namespace rc::scenes {

// AS4, with its directional and point light casting shadows.
Scene as4Shadows();

// as4Shadows, with kr 0.5 on all three spheres and max_depth 5.
Scene as4Mirrors();

// Two large spheres facing each other across a narrow gap, kr 0.9, max_depth 16, lit as
// AS4 with shadows: the eye sees each in the other, over and over.
Scene hallOfMirrors();

// scenes::clutter(count, seed) traced: every light casting shadows, kr `kr` on every sphere
// but the ground, max_depth 5 (whitted_bench's clutter scene at count 1000 and kr 0.3).
Scene tracedClutter(int count, unsigned seed, double kr);

// Haines' sphereflake of `level` generations (scenes::sphereflake) as SPD's "balls" lights
// it: three point lights casting shadows, at balls.c's positions; kr 0.5 on the flake (not
// the ground) and max_depth 5 (whitted_bench's sphereflake at level 4, 7,381 spheres).
Scene whittedSphereflake(int level);

// scenes::sphereField(count) with shadows from its point light and, where
// `directional_too`, from its directional light (whitted_bench's grid field at 10,000 spheres
// with both, and at 100,000 with the point light's alone).
Scene shadowedField(int count, bool directional_too);

// `scene` as a raycaster sees it: no light casts shadows and nothing reflects. The eye-ray
// frame the traced scenes' costs are measured against.
Scene withoutTracing(Scene scene);

} // namespace rc::scenes
