// The oracle's shadows and mirror reflections (docs/spec.md, "Shadows and mirrors") against what
// the formulas give by hand: shadow rays over the open segment or ray, the hit sphere's own shadow
// exactly where l.n < 0, reflections that stop at max_depth, and no acne or self-reflection at any
// scale (the other-root rule is exact, not an epsilon).
#include "host/reference/reference.h"
#include "host/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rc {
namespace {

constexpr double kExact = 1e-12;

void expectNear(Rgb got, Rgb expected, double tolerance = kExact)
{
    EXPECT_NEAR(got.x, expected.x, tolerance);
    EXPECT_NEAR(got.y, expected.y, tolerance);
    EXPECT_NEAR(got.z, expected.z, tolerance);
}

// The AS4 camera, seen as a 1x1 image: the one ray is d = (0, 0, -3) from the origin.
// One sphere at (0, 0, -10), R = 1, hit at p = (0, 0, -9) with n = (0, 0, 1).
Scene onAxisScene()
{
    Scene s = as4Scene();
    Sphere chalky = s.spheres[2]; // C (0.5, 0.9, 0.4), ka .5 kd .5 ks .3 ksp 4 ksm .5
    chalky.center = {0, 0, -10};
    chalky.radius = 1;
    s.spheres = {chalky};
    s.lights = {AmbientLight{{0.5, 0.2, 0.2}}};
    return s;
}

Rgb ambientOf(const Sphere& s, Rgb ambient)
{
    return s.material.ka * (s.color * ambient);
}

Rgb pixel(const Scene& s)
{
    return referenceColor(s, 1, 1, 0, 0);
}

Sphere blocker(Vec3 centre, double radius)
{
    Sphere b;
    b.center = centre;
    b.radius = radius;
    b.color = {1, 1, 1};
    b.material = {0.1, 0.5, 0.5, 10, 0};
    return b;
}

// A point light at (0, 4, -5) lights p = (0, 0, -9) from above and in front: l.n > 0. A
// sphere on the segment's middle (0, 2, -7) hides it; one on the line beyond the light
// (t = 1.25 of p + t (q - p)) or behind p (t = -0.5) does not. The eye's ray, on the
// axis, passes them all.
TEST(ReferenceShadows, APointLightIsHiddenOnlyByWhatLiesOnTheOpenSegment)
{
    Scene s = onAxisScene();
    const Rgb ambient = ambientOf(s.spheres[0], {0.5, 0.2, 0.2});
    s.lights.push_back(PointLight{{0, 4, -5}, {1, 1, 1}, true});
    const Rgb lit = pixel(s);
    EXPECT_GT(lit.x, ambient.x + 0.1); // kd C I l.n with l.n = 1/sqrt(2)

    s.spheres.push_back(blocker({0, 2, -7}, 0.5));
    expectNear(pixel(s), ambient);
    std::get<PointLight>(s.lights[1]).shadows = false;
    expectNear(pixel(s), lit); // the same blocker, a light without shadows

    std::get<PointLight>(s.lights[1]).shadows = true;
    s.spheres[1] = blocker({0, 5, -4}, 0.5); // beyond the light
    expectNear(pixel(s), lit);
    s.spheres[1] = blocker({0, -2, -11}, 0.5); // behind p
    expectNear(pixel(s), lit);
}

TEST(ReferenceShadows, ADirectionalLightIsHiddenAlongTheWholeRayTowardsIt)
{
    Scene s = onAxisScene();
    const Rgb ambient = ambientOf(s.spheres[0], {0.5, 0.2, 0.2});
    s.lights.push_back(DirectionalLight{{0, -1, -1}, {1, 1, 1}, true}); // towards it: (0,1,1)
    const Rgb lit = pixel(s);
    s.spheres.push_back(blocker({0, 1000, -9 + 1000}, 10)); // far along the ray: still hides
    expectNear(pixel(s), ambient);
    s.spheres[1] = blocker({0, -1000, -9 - 1000}, 10); // the other way: does not
    expectNear(pixel(s), lit);
}

// The light behind the sphere: l.n = -1, r.v = -1, and with ksp = 0 the literal specular
// term max(r.v, 0)^0 = 1 survives there. With shadows the sphere itself hides the light,
// so that term goes: exactly the point light's ks S I (reference_test's ZeroExponent).
TEST(ReferenceShadows, TheHitSphereHidesTheLightWhereLightDotNormalIsNegative)
{
    Scene s = onAxisScene();
    s.spheres[0].material.ksp = 0;
    s.lights.push_back(PointLight{{0, 0, -14}, {1.39, 0.2, 0.2}, false});
    const Rgb unshadowed = pixel(s);
    std::get<PointLight>(s.lights[1]).shadows = true;
    const Rgb shadowed = pixel(s);
    expectNear(unshadowed - shadowed, {0.31275, 0.057, 0.042}); // .3 (1.0425, .19, .14)
    expectNear(shadowed, ambientOf(s.spheres[0], {0.5, 0.2, 0.2}));
}

// A light inside a closed sphere lights nothing outside it; the inside of that sphere,
// where the eye is, it lights.
TEST(ReferenceShadows, ALightInsideASphereIsHiddenFromEverythingOutside)
{
    Scene s = onAxisScene();
    const Rgb ambient = ambientOf(s.spheres[0], {0.5, 0.2, 0.2});
    s.spheres.push_back(blocker({0, 4, -5}, 1)); // off the eye's ray
    s.lights.push_back(PointLight{{0, 4.5, -5}, {1, 1, 1}, true});
    expectNear(pixel(s), ambient);

    Scene inside = s; // the eye at the light's sphere's centre, looking at its wall
    inside.camera.eye = {0, 4, -5};
    inside.camera.lower_left = {-1, 3, -8};
    inside.camera.upper_left = {-1, 5, -8};
    inside.camera.lower_right = {1, 3, -8};
    inside.camera.upper_right = {1, 5, -8};
    const Sphere& wall = s.spheres[1];
    const Rgb wall_ambient = ambientOf(wall, {0.5, 0.2, 0.2});
    EXPECT_GT(pixel(inside).x, wall_ambient.x + 1e-3); // its specular: r.v > 0 from inside
}

// A mirror alone: the reflected ray leaves outwards and meets nothing, so the mirror
// adds kr times the background, for every channel.
TEST(ReferenceMirrors, ALoneMirrorShowsTheBackground)
{
    Scene s = onAxisScene();
    s.background = {0.2, 0.4, 0.6};
    const Rgb matte = pixel(s);
    s.spheres[0].material.kr = {0.5, 0.25, 1};
    expectNear(pixel(s), matte + Rgb{0.1, 0.1, 0.6});
    s.max_depth = 0;
    expectNear(pixel(s), matte);
}

// The eye's ray comes back along +z from p = (0, 0, -9) and meets a sphere behind the
// eye, at (0, 0, 5) with R = 1: it shows that sphere's ambient, times kr.
TEST(ReferenceMirrors, AMirrorShowsTheSphereItFaces)
{
    Scene s = onAxisScene();
    const Rgb a{0.5, 0.2, 0.2};
    s.spheres[0].material.kr = {0.5, 0.5, 0.5};
    Sphere behind = blocker({0, 0, 5}, 1);
    s.spheres.push_back(behind);
    expectNear(pixel(s), ambientOf(s.spheres[0], a) + 0.5 * ambientOf(behind, a));
    s.spheres[1].material.kr = {1, 1, 1}; // and back again, to depth 2 ... up to max_depth
    s.max_depth = 1;
    expectNear(pixel(s), ambientOf(s.spheres[0], a) + 0.5 * ambientOf(behind, a));
}

// The eye at the centre of a mirror sphere (R = 2): every reflected ray meets its inside
// again, so a path takes exactly max_depth reflections: rho = ka C A sum_k (kr)^k.
TEST(ReferenceMirrors, InsideAMirrorSpherePathsStopAtMaxDepth)
{
    Scene s = onAxisScene();
    s.spheres[0].center = {0, 0, 0};
    s.spheres[0].radius = 2;
    s.spheres[0].material.kr = {0.5, 0.5, 0.5};
    const Rgb local = ambientOf(s.spheres[0], {0.5, 0.2, 0.2});
    for (int depth : {0, 1, 5, 16}) {
        s.max_depth = depth;
        const double series = (1 - std::pow(0.5, depth + 1)) / (1 - 0.5);
        expectNear(pixel(s), series * local);
    }
}

// Scale: a lone sphere far from the eye, alone with a shadowing light, can only hide the
// light where l.n < 0, which with ks = 0 changes nothing; and its reflected rays never
// meet it again from outside. So shadows and a mirror change each pixel by exactly what
// the formulas say, at 1 as at 1e5: no acne, no speckle.
TEST(ReferenceRaytrace, NoAcneAndNoSelfReflectionAtAnyScale)
{
    constexpr int kSize = 48;
    for (double scale : {1.0, 1e3, 1e5}) {
        Scene s = onAxisScene();
        s.spheres[0].center = {0, 0, -10 * scale};
        s.spheres[0].radius = 2.5 * scale;
        s.spheres[0].material.ks = 0;
        s.background = {0.2, 0.4, 0.6};
        s.lights.push_back(DirectionalLight{{0.5, 0.5, -0.5}, {1, 1, 1}, false});
        s.lights.push_back(PointLight{{scale, 3 * scale, -2 * scale}, {1, 1, 1}, false});
        Scene traced = s;
        std::get<DirectionalLight>(traced.lights[1]).shadows = true;
        std::get<PointLight>(traced.lights[2]).shadows = true;
        traced.spheres[0].material.kr = {0.5, 0.25, 1};
        int hits = 0;
        for (int j = 0; j < kSize; ++j)
            for (int i = 0; i < kSize; ++i) {
                const Rgb plain = referenceColor(s, kSize, kSize, i, j);
                const Rgb got = referenceColor(traced, kSize, kSize, i, j);
                const Vec3 d = referenceViewportPoint(s.camera, kSize, kSize, i, j) - s.camera.eye;
                if (!referenceIntersect(s, s.camera.eye, d)) {
                    expectNear(got, plain);
                    continue;
                }
                ++hits;
                expectNear(got, plain + Rgb{0.1, 0.1, 0.6});
            }
        EXPECT_GT(hits, kSize * kSize / 8) << scale;
    }
}

} // namespace
} // namespace rc
