#!/usr/bin/env python3
"""Writes the hard-case scenes of docs/spec.md, "Hard cases"
into this folder as scene files. Run it again after changing a case; the JSON files are
checked in so the tests need no Python."""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def normalize(v):
    n = math.sqrt(sum(c * c for c in v))
    return [c / n for c in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def viewport(eye, towards, half_width, half_height=None, distance=1.0, up=(0, 1, 0)):
    """Corners of a viewport `distance` from `eye` along `towards`, square by default."""
    half_height = half_width if half_height is None else half_height
    f = normalize(towards)
    r = normalize(cross(f, up))
    u = cross(r, f)
    c = [eye[i] + distance * f[i] for i in range(3)]

    def at(sx, sy):
        return [c[i] + sx * half_width * r[i] + sy * half_height * u[i] for i in range(3)]

    return {"ll": at(-1, -1), "ul": at(-1, 1), "lr": at(1, -1), "ur": at(1, 1)}


def material(ka=0.1, kd=0.6, ks=0.5, ksp=30, ksm=0.3):
    return {"ka": ka, "kd": kd, "ks": ks, "ksp": ksp, "ksm": ksm}


AS4_LIGHTS = [
    {"type": "ambient", "color": [0.5, 0.2, 0.2]},
    {"type": "directional", "direction": [0.5, 0.5, -0.5], "color": [0.4, 0.8, 1.2]},
    {"type": "point", "position": [0, 0, -14], "color": [1.39, 0.2, 0.2]},
]


def scene(eye, vp, spheres, lights, size=256, background=(0, 0, 0)):
    return {
        "image": {"width": size, "height": size},
        "camera": {"eye": eye, "viewport": vp},
        "background": list(background),
        "spheres": spheres,
        "lights": lights,
    }


def sphere(center, radius, color, mat):
    return {"center": center, "radius": radius, "color": color, "material": mat}


def far_sphere(distance, direction):
    """A unit sphere `distance` away, seen through a viewport just wider than it."""
    d = normalize(direction)
    center = [distance * c for c in d]
    half = 1.3 / distance  # the sphere's angular radius is ~1/distance
    light_dir = [-(d[0] + 0.3), -(d[1] - 0.4), -(d[2])]  # lights it from the side
    lights = [
        {"type": "ambient", "color": [0.2, 0.2, 0.2]},
        {"type": "directional", "direction": light_dir, "color": [0.9, 0.8, 0.7]},
        {"type": "point", "position": [center[0] + 3, center[1] + 2, center[2] + 4],
         "color": [0.6, 0.6, 1.0]},
    ]
    return scene([0, 0, 0], viewport([0, 0, 0], d, half),
                 [sphere(center, 1.0, [0.8, 0.6, 0.4], material(ksp=60))], lights)


def as4_eye_far_from_zero(offset, shrink):
    """The AS4 scene shrunk `shrink` times about its eye, then moved by `offset`: the eye
    and every sphere far from 0, where float's spacing is larger than the spheres' detail and
    float's ray directions, formed from the viewport's corners less the eye, are off."""
    place = lambda p: [o + c / shrink for o, c in zip(offset, p)]
    return scene(offset, viewport(offset, [0, 0, -1], 1 / shrink, distance=3 / shrink),
                 [sphere(place([-2.5, -1.5, -17]), 2 / shrink, [0.4, 0.5, 0.9],
                         material(ka=0.1, kd=0.5, ks=0.5, ksp=150, ksm=1.0)),
                  sphere(place([0, 4, -25]), 2.5 / shrink, [0.9, 0.4, 0.5],
                         material(ka=0.4, kd=0.2, ks=0.5, ksp=20, ksm=0.0)),
                  sphere(place([1.5, -1.5, -10]), 1 / shrink, [0.5, 0.9, 0.4],
                         material(ka=0.5, kd=0.5, ks=0.3, ksp=4, ksm=0.5))],
                 [dict(AS4_LIGHTS[0]), dict(AS4_LIGHTS[1]),
                  dict(AS4_LIGHTS[2], position=place(AS4_LIGHTS[2]["position"]))], size=192)


CASES = {
    "far_sphere_1e3": far_sphere(1e3, [0, 0, -1]),
    "far_sphere_1e4_oblique": far_sphere(1e4, [1, 1, -1]),
    "far_sphere_1e5_oblique": far_sphere(1e5, [0.6, -0.3, -1]),
    "eye_far_from_zero": as4_eye_far_from_zero([49827.3, -24913.6, -83045.5], 20),
    # The limb of a sphere at ten radii, magnified so that the whole image lies within
    # about a thousandth of a radius of the silhouette.
    "grazing_silhouette": scene(
        [0, 0, 0],
        viewport([0, 0, 0], [1 / math.sqrt(99), 0, -1], 1.5e-4),
        [sphere([0, 0, -10], 1.0, [0.3, 0.7, 0.9], material(ksp=20))], AS4_LIGHTS),
    "tiny_sphere": scene(
        [0, 0, 0], viewport([0, 0, 0], [0, 0, -1], 1.5e-3),
        [sphere([0, 0, -1], 1e-3, [0.9, 0.5, 0.2], material(ksp=80, ksm=0.8))],
        [{"type": "ambient", "color": [0.1, 0.1, 0.1]},
         {"type": "directional", "direction": [1, -1, -1], "color": [1, 1, 1]},
         {"type": "point", "position": [0.002, 0.002, -0.998], "color": [0.5, 0.5, 1.5]}]),
    # The eye one unit above a sphere of radius 1e5, looking at the horizon.
    "huge_sphere_horizon": scene(
        [0, 0, 0], viewport([0, 0, 0], [0, -0.05, -1], 0.3),
        [sphere([0, -1e5 - 1, 0], 1e5, [0.4, 0.8, 0.3], material(ksp=10, ks=0.2))],
        [{"type": "ambient", "color": [0.2, 0.2, 0.3]},
         {"type": "directional", "direction": [0.2, -1, -0.5], "color": [1, 0.9, 0.8]},
         {"type": "point", "position": [0, 0.5, -5], "color": [1.5, 0.5, 0.5]}]),
    # The eye a thousandth of a unit above a sphere of radius 1e5: float cannot even tell
    # whether the eye is inside.
    "huge_sphere_eye_grazing": scene(
        [0, 0, 0], viewport([0, 0, 0], [0, -0.2, -1], 0.3),
        [sphere([0, -1e5 - 1e-3, 0], 1e5, [0.4, 0.8, 0.3], material(ksp=10, ks=0.2))],
        [{"type": "ambient", "color": [0.2, 0.2, 0.3]},
         {"type": "directional", "direction": [0.2, -1, -0.5], "color": [1, 0.9, 0.8]},
         {"type": "point", "position": [0, 0.5, -5], "color": [1.5, 0.5, 0.5]}]),
    "eye_inside_sphere": scene(
        [0, 0, 0], viewport([0, 0, 0], [0, 0, -1], 1.0),
        [sphere([0, 0, -1], 5.0, [0.7, 0.7, 0.9], material(ksp=10)),
         sphere([0.5, -0.3, -3], 0.7, [0.9, 0.3, 0.3], material(ksp=100, ksm=1))],
        [{"type": "ambient", "color": [0.3, 0.3, 0.3]},
         {"type": "point", "position": [0, 1, -1], "color": [1, 1, 1]},
         {"type": "directional", "direction": [0, 0, -1], "color": [0.3, 0.3, 0.3]}]),
    "light_inside_and_on_sphere": scene(
        [0, 0, 0], viewport([0, 0, 0], [0, 0, -1], 0.4),
        [sphere([-1, 0, -8], 1.0, [0.6, 0.9, 0.6], material(ksp=30)),
         sphere([1.2, 0, -8], 1.0, [0.9, 0.6, 0.6], material(ksp=30))],
        [{"type": "point", "position": [-1, 0, -8], "color": [1, 1, 1]},
         {"type": "point", "position": [1.2, 0, -7], "color": [1, 0.5, 0.2]},
         {"type": "ambient", "color": [0.1, 0.1, 0.1]}]),
    "extreme_materials": scene(
        [0, 0, 0], viewport([0, 0, 0], [0, 0, -1], 0.5),
        [sphere([-1.2, 0.8, -6], 0.9, [0.5, 0.5, 0.9], material(ksp=0, ksm=0)),
         sphere([1.2, 0.8, -6], 0.9, [0.9, 0.5, 0.5], material(ksp=1, ksm=1)),
         sphere([0, -0.9, -6], 0.9, [0.5, 0.9, 0.5], material(ksp=1e4, ksm=0.5, ks=1.0))],
        [{"type": "ambient", "color": [3, 3, 3]},
         {"type": "directional", "direction": [0.1, -0.2, -1], "color": [2.5, 2.5, 2.5]},
         {"type": "point", "position": [0, 3, -2], "color": [4, 1, 1]}]),
    "parallel_light_and_behind_eye": scene(
        [0, 0, 0], viewport([0, 0, 0], [0, 0, -1], 1.0),
        [sphere([0, 0, -6], 1.5, [0.8, 0.8, 0.8], material(ksp=50)),
         sphere([0, 0, 6], 3.0, [1, 0, 0], material()),
         sphere([2, 2, 0.5], 1.0, [0, 1, 0], material())],
        [{"type": "directional", "direction": [0, 0, -1], "color": [0.7, 0.7, 0.7]},
         {"type": "directional", "direction": [0, 0, 1], "color": [0.3, 0.3, 0.6]},
         {"type": "ambient", "color": [0.1, 0.1, 0.1]}]),
}

if __name__ == "__main__":
    for name, content in CASES.items():
        with open(os.path.join(HERE, name + ".json"), "w") as f:
            json.dump(content, f, indent=1)
            f.write("\n")
        print("wrote", name + ".json")
