#!/usr/bin/env python3
"""Regenerates the benchmark tables of docs/performance.md from the JSON beside them.

Every region of a markdown file between a line
    <!-- table: KIND docs/FILE.json -->   (or docs/A.json,docs/B.json for a kind that compares)
and the next line
    <!-- end table -->
is replaced (the two marker lines stay) by a line in italics naming the JSON's source (CPU
model, vendor and vector ISA from its context, its date, the executable and the kernel code
path from the benchmarks' labels; "not recorded" where the JSON lacks one), wrapped at 100
characters, and the table(s) that KIND makes of it. The path in a marker is relative to
the repository root, the folder above this script's.

    python3 docs/make_performance.py [--check] [FILE.md...]     (default: docs/performance.md)

--check writes nothing and exits 1, naming the file and the first table that differs, if
regenerating would change anything. Standard library only (runs with /usr/bin/python3).

The JSONs are Google Benchmark's output (--benchmark_format=json, or --benchmark_out with
--benchmark_out_format=json) with --benchmark_report_aggregates_only=true: each table takes
the medians. Numbers have 3 significant figures, in ms unless a unit is given. The plots
(docs/make_*_plot.sh) come from the same JSONs.
"""
import argparse
import json
import math
import os
import re
import sys
import textwrap

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
START = re.compile(r"^<!-- table: (\S+) (\S+) -->$")
END = "<!-- end table -->"
WIDTH = 100  # the longest line outside a table
KERNEL_PATH = "kernel path: "


# ---------------------------------------------------------------------------------------
# Reading a benchmark JSON

class Run:
    """One benchmark JSON: its context and its medians by name (run_name less /real_time
    and /iterations:N); a benchmark that reported an error (Google Benchmark then gives
    no aggregates) is kept with its message in `skipped`."""

    def __init__(self, path):
        self.path = path
        with open(os.path.join(ROOT, path)) as f:
            doc = json.load(f)
        self.context = doc.get("context", {})
        self.medians = {}
        self.skipped = {}
        for b in doc["benchmarks"]:
            name = clean_name(b["run_name"])
            if b.get("error_occurred"):
                self.skipped.setdefault(name, b.get("error_message", "skipped"))
            elif b.get("aggregate_name", "median") == "median":
                self.medians[name] = b

    def get(self, name):
        return self.medians.get(name)

    def names(self, pattern):
        """Names matching a regular expression (whole name), in the JSON's order, errors
        included."""
        seen = list(self.medians) + [n for n in self.skipped if n not in self.medians]
        return [n for n in seen if re.fullmatch(pattern, n)]


def clean_name(run_name):
    parts = [p for p in run_name.split("/")
             if p != "real_time" and not p.startswith("iterations:")]
    return "/".join(parts)


def pixels(size):
    w, h = size.split("x")
    return int(w) * int(h)


# ---------------------------------------------------------------------------------------
# Numbers

def num(x):
    """3 significant figures, without exponents for large numbers."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if x == 0:
        return "0"
    if math.isinf(x):
        return "inf"
    digits = int(math.floor(math.log10(abs(x))))
    if digits >= 3:
        return f"{round(x, 2 - digits):.0f}"
    return f"{x:.3g}"


def count(x):
    """A count (spheres, list entries): exact where it is a whole number."""
    if x is None:
        return ""
    return str(int(x)) if float(x).is_integer() else num(x)


def ratio(a, b):
    if a is None or b is None or b == 0:
        return ""
    return num(a / b)


def ms(bench):
    return bench["real_time"] if bench else None


def share(fraction, size):
    """A share of pixels: a count where it is a few, else a percentage."""
    if fraction is None:
        return ""
    count = round(fraction * pixels(size))
    if count == 0:
        return "0"
    if count < 100:
        return f"{count} px"
    return f"{num(fraction * 100)}%"


def psnr(db):
    return "inf" if db >= 999 else num(db)


def per_size(values):
    values = list(values)
    if not any(values):
        return ""
    return ", ".join(v if v != "" else "-" for v in values)


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines


# ---------------------------------------------------------------------------------------
# The line that names the source

def source_line(run, labelled=(), note="", path_note=""):
    """`labelled`: (row name, benchmark) pairs whose labels name the kernel code path."""
    ctx = run.context
    model = ctx.get("cpu_model")
    if model:
        cpu = (f"{model} ({ctx.get('cpu_vendor', 'vendor not recorded')}, "
               f"{ctx.get('cpu_vector_isa', 'vector ISA not recorded')})")
    else:
        cpu = "CPU (model, vendor, vector ISA) not recorded"
    date = ctx.get("date", "")[:10] or "date not recorded"
    executable = ctx.get("executable")
    executable = f"`{executable}`" if executable else "executable not recorded"
    by_path = {}
    for row, bench in labelled:
        label = (bench or {}).get("label", "")
        if label.startswith(KERNEL_PATH):
            by_path.setdefault(label[len(KERNEL_PATH):], []).append(row)
    if not by_path:
        path = "kernel code path not recorded"
    elif len(by_path) == 1:
        path = f"kernel code path {next(iter(by_path))}"
    else:
        paths = sorted(by_path.items(), key=lambda kv: -len(kv[1]))
        path = f"kernel code path {paths[0][0]}, " + ", ".join(
            f"{p} for {', '.join(rows)}" for p, rows in paths[1:])
    reps = {b.get("repetitions") for b in run.medians.values() if b.get("repetitions")}
    medians = f"medians of {reps.pop()}" if len(reps) == 1 else "medians"
    text = f"*{run.path}: {cpu}, {date}, {executable}; {path}{path_note}; {medians}{note}.*"
    return textwrap.wrap(text, WIDTH, break_long_words=False, break_on_hyphens=False)


# ---------------------------------------------------------------------------------------
# One function per KIND: each returns the region's lines.

AS4_VARIANTS = {  # in the tables' order
    "precise": "kernel, precise (default)",
    "precise_all_spheres": "kernel, precise, every sphere (`--tiles off`)",
    "fast": "kernel, fast",
    "double": "kernel, double",
    "precise_scalar": "kernel, precise, scalar work-items (`--lanes 1`)",
    "precise_portable": "kernel, precise, portable path (`RAYCASTER_AVX512=0`)",
    "openmp_simd": "OpenMP + SIMD C++ baseline",
    "reference_double": "double reference (1 thread)",
}


def kind_as4_frame(run):
    """render_bench: one row per variant (the drags are the viewer's, not in this table)."""
    variants, sizes = [], []
    for name in run.names(r".*/\d+x\d+"):
        *variant, size = name.split("/")
        variant = "/".join(variant)
        if variant.split("/")[-1].startswith("drag"):
            continue
        if variant not in variants:
            variants.append(variant)
        if size not in sizes:
            sizes.append(size)
    sizes.sort(key=pixels)
    order = list(AS4_VARIANTS)
    variants.sort(key=lambda v: (order.index(v.split("/")[-1]) if v.split("/")[-1] in order
                                 else len(order), v))
    largest = sizes[-1]
    devices = {v.split("/")[1] for v in variants if v.startswith("kernel/")}
    baseline = ms(run.get(f"openmp_simd/{largest}"))

    def title(variant):
        short = variant.split("/")[-1]
        text = AS4_VARIANTS.get(short if variant.startswith("kernel/") or "/" not in variant
                                else variant, f"`{variant}`")
        if len(devices) > 1 and variant.startswith("kernel/"):
            text += f" ({variant.split('/')[1]})"
        return text

    labelled = [(variant.split("/")[-1], run.get(f"{variant}/{largest}") or
                 run.get(f"{variant}/{sizes[0]}")) for variant in variants]
    paths = {b.get("label") for _, b in labelled if b and b.get("label")}
    header = ["variant"] + sizes + [f"Mrays/s at {largest}", f"x baseline at {largest}",
                                    "max err (1/255), per size", "share > 1/255, per size"]
    has_psnr = any("psnr_db" in b for b in run.medians.values())
    if has_psnr:
        header.append("PSNR (dB), per size")
    if len(paths) > 1:
        header.append("code path")
    rows = []
    for variant in variants:
        at = {s: run.get(f"{variant}/{s}") for s in sizes}
        top = at[largest]
        row = [title(variant)] + [num(ms(at[s])) for s in sizes]
        row += [num(top["Mrays_per_s"]) if top and "Mrays_per_s" in top else "",
                ratio(baseline, ms(top))]
        row.append(per_size(num(at[s]["max_abs_err"]) if at[s] and "max_abs_err" in at[s]
                            else "" for s in sizes))
        row.append(per_size(share(at[s]["share_off_gt1"], s)
                            if at[s] and "share_off_gt1" in at[s] else "" for s in sizes))
        if has_psnr:
            row.append(per_size(psnr(at[s]["psnr_db"]) if at[s] and "psnr_db" in at[s]
                                else "" for s in sizes))
        if len(paths) > 1:
            label = next((b.get("label", "") for b in at.values() if b), "")
            row.append(label[len(KERNEL_PATH):] if label.startswith(KERNEL_PATH) else "")
        rows.append(row)
    return source_line(run, labelled) + [""] + table(header, rows)


def kind_implementations(run):
    """implementations_bench: per implementation and size the AS4 frame with the default
    launch, as tuned, at the fastest lane count and at 1 lane; and what --tune cost, on
    the row of the size it tuned at."""
    found = {}
    for name, b in run.medians.items():
        found[name] = (b["real_time"], int(b.get("lanes", 0)),
                       b.get("label", "").removeprefix("group "))
    impls = sorted({n.split("/")[1] for n in found if n.startswith("frame/")})
    sizes = sorted({n.split("/")[-1] for n in found if n.startswith("frame/")}, key=pixels)
    rows = []
    for impl in impls:
        for size in sizes:
            default = found.get(f"frame/{impl}/default/{size}")
            tuned = found.get(f"frame/{impl}/tuned/{size}")
            counts = [found[n] for n in found
                      if re.fullmatch(rf"frame/{re.escape(impl)}/\d+/{size}", n)]
            if not default or not tuned or not counts:
                continue
            best = min(counts)
            scalar = found.get(f"frame/{impl}/1/{size}")
            tune = found.get(f"tune/{impl}/{size}")
            # Google Benchmark drops a label that differs between repetitions
            tuning = (f"{num(tune[0] / 1000)} s ({tune[1]}, "
                      f"{tune[2] or 'the group differs between repetitions'})") if tune else ""
            rows.append([impl, size, f"{num(default[0])} ({default[1]})",
                         f"{num(tuned[0])} ({tuned[1]}, {tuned[2] or 'not recorded'})",
                         ratio(default[0], tuned[0]), f"{num(best[0])} ({best[1]})",
                         ratio(default[0], best[0]), num(scalar[0]) if scalar else "", tuning])
    return source_line(run) + [""] + table(
        ["implementation", "size", "default (lanes)", "tuned (lanes, group)",
         "default / tuned", "fastest count (lanes)", "default / fastest", "1 lane",
         "`--tune`, empty program cache (chosen lanes, group)"], rows)


def many_spheres_scenes(run):
    """The scenes of many_spheres_bench (by spheres, then name), its sizes,
    (scene, size) -> {renderer: name} for its frames, and get(scene, size, renderer): that
    frame's benchmark, or None."""
    names = {}
    for name in run.names(r"(ours|ours_all_spheres|ours_tiles_on|embree)/.+/\d+x\d+"):
        renderer, *scene, size = name.split("/")
        names.setdefault(("/".join(scene), size), {})[renderer] = name
    spheres = {}
    for (scene, _), by in names.items():
        if run.get(by.get("ours", "")):
            spheres[scene] = run.get(by["ours"])["spheres"]
    scenes = sorted(spheres, key=lambda sc: (spheres[sc], sc))
    sizes = sorted({size for _, size in names}, key=pixels)
    get = lambda scene, size, renderer: run.get(names.get((scene, size), {}).get(renderer, ""))
    return scenes, sizes, names, get


def joined(values):
    """One cell for several sizes: the values in the sizes' order, or one where they agree."""
    values = list(values)
    if not any(values):
        return ""
    if len(set(values)) == 1:
        return values[0]
    return ", ".join(v or "-" for v in values)


def kind_many_spheres(run):
    """many_spheres_bench: every scene, the default renderer against the all-spheres loop
    and Embree, one row per scene with a value per size."""
    scenes, sizes, names, get = many_spheres_scenes(run)

    def every_sphere(scene, size):
        name = names.get((scene, size), {}).get("ours_all_spheres")
        if name in run.skipped:
            m = re.search(r"about ([\d.]+ s)", run.skipped[name])
            return f"skipped ({m.group(1)})" if m else "skipped"
        return num(ms(run.get(name))) if name else ""

    rows = []
    for scene in scenes:
        ours = [get(scene, s, "ours") for s in sizes]
        embree = [get(scene, s, "embree") for s in sizes]
        as4 = [get("as4", s, "ours") for s in sizes]
        o = next(b for b in ours if b)
        rows.append([scene, count(o["spheres"]),
                     joined(("tile lists" if b.get("tiled") else "every sphere") if b else ""
                            for b in ours),
                     ", ".join(num(ms(b)) for b in ours),
                     ", ".join(ratio(ms(b), ms(a)) for b, a in zip(ours, as4)),
                     ", ".join(num(b.get("tests_per_pixel")) if b else "" for b in ours),
                     ", ".join(every_sphere(scene, s) for s in sizes),
                     ", ".join(num(ms(e)) for e in embree),
                     ", ".join(ratio(ms(e), ms(b)) for e, b in zip(embree, ours))])
    at = f" ({', '.join(sizes)})"
    header = ["scene", "spheres", "kernel `auto` runs", f"default, ms{at}", "x AS4",
              "tests/pixel", "every sphere, ms", "Embree, ms", "Embree / default"]
    return source_line(run) + [""] + table(header, rows)


def kind_cost_rule(run):
    """many_spheres_bench's around_eye/N and covering/N: the lists forced on against the
    all-spheres loop, and which one `--tiles auto` runs."""
    scenes, sizes, _, get = many_spheres_scenes(run)
    rows = []
    scenes = [sc for sc in scenes if any(get(sc, s, "ours_tiles_on") for s in sizes)]
    scenes.sort(key=lambda sc: (sc.split("/")[0], int(sc.split("/")[-1])))
    for scene in scenes:
        on = [get(scene, s, "ours_tiles_on") for s in sizes]
        every = [get(scene, s, "ours_all_spheres") for s in sizes]
        auto = [get(scene, s, "ours") for s in sizes]
        picked = [(o if a.get("tiled") else e) if a else None
                  for o, e, a in zip(on, every, auto)]
        faster = [min(ms(o), ms(e)) if o and e else None for o, e in zip(on, every)]
        rows.append([scene, ", ".join(ratio(ms(o), ms(e)) for o, e in zip(on, every)),
                     joined(("tile lists" if a.get("tiled") else "every sphere") if a else ""
                            for a in auto),
                     ", ".join(ratio(ms(p), f) for p, f in zip(picked, faster))])
    header = ["scene (every sphere covers the view)",
              f"lists forced on / every sphere ({', '.join(sizes)})", "`auto` picks",
              "picked / faster"]
    return source_line(run) + [""] + table(header, rows)


def kind_binning(run):
    """many_spheres_bench: the binning of each scene against its frame."""
    scenes, sizes, _, get = many_spheres_scenes(run)
    rows = []
    for scene in scenes:
        ours = [get(scene, s, "ours") for s in sizes]
        alone = [run.get(f"binning/{scene}/{s}") for s in sizes]
        rows.append([scene, count(next(b for b in ours if b)["spheres"]),
                     ", ".join(num(b.get("binning_ms")) if b else "" for b in ours),
                     ", ".join(num(ms(b)) for b in alone),
                     ", ".join(count(b.get("entries")) if b else "" for b in alone),
                     ", ".join(num(ms(b)) for b in ours),
                     ", ".join(ratio(b.get("binning_ms"), ms(b)) if b else "" for b in ours)])
    at = f" ({', '.join(sizes)})"
    header = ["scene", "spheres", f"binning in the renderer, ms{at}", "`binSpheres` alone, ms",
              "list entries", "frame, ms", "binning / frame"]
    return source_line(run) + [""] + table(header, rows)


PRECISION_SCENES = ["as4", "far_sphere_1e5_oblique", "huge_sphere_eye_grazing",
                    "sphereflake_3", "clutter_1000"]
PRECISION_MODES = ["precise", "precise_ff", "float", "fast", "float_float", "double"]


def kind_precision(run):
    """precision_bench: per scene and size, each mode's frame and share of pixels more than
    2/255 off the double reference."""
    cells, modes = {}, []
    for name in run.names(r"precision/[^/]+/[^/]+/\d+x\d+"):
        _, scene, mode, size = name.split("/")
        cells.setdefault((scene, size), {})[mode] = run.get(name)
        if mode not in modes:
            modes.append(mode)
    modes.sort(key=lambda m: (PRECISION_MODES.index(m) if m in PRECISION_MODES else 99, m))
    known = lambda s: PRECISION_SCENES.index(s) if s in PRECISION_SCENES else 99
    rows = []
    for scene, size in sorted(cells, key=lambda k: (pixels(k[1]), known(k[0]), k[0])):
        by = cells[(scene, size)]
        row = [f"{scene} {size}"]
        for mode in modes:
            b = by.get(mode)
            row.append(f"{num(ms(b))}, {share(b['share_off_gt2'], size)}" if b else "-")
        precise = by.get("precise")
        row.append(count(precise["extended_spheres"]) if precise and
                   "extended_spheres" in precise else "")
        rows.append(row)
    header = ["scene"] + modes + ["spheres on the extended path (precise)"]
    return (source_line(run, note="; each cell: ms, share of pixels > 2/255 off") + [""] +
            table(header, rows))


def trace_scenes(run):
    """raytrace_bench's trace/<device>/<scene>/<size>: scenes, sizes, and which scenes are
    modes (<scene>_fast, <scene>_double) of another."""
    scenes, sizes = [], []
    for name in run.names(r"trace/[^/]+/[^/]+/\d+x\d+"):
        _, device, scene, size = name.split("/")
        if (device, scene) not in scenes:
            scenes.append((device, scene))
        if size not in sizes:
            sizes.append(size)
    names = {s for _, s in scenes}
    modes = {s for s in names for m in ("_fast", "_double")
             if s.endswith(m) and s[: -len(m)] in names}
    return scenes, sorted(sizes, key=pixels), modes


def kind_trace(run):
    """raytrace_bench's traced scenes: frames, against AS4, rays per second, errors."""
    scenes, sizes, modes = trace_scenes(run)
    largest = sizes[-1]
    rows, labelled = [], []
    for device, scene in scenes:
        if scene in modes:
            continue
        at = {s: run.get(f"trace/{device}/{scene}/{s}") for s in sizes}
        as4 = run.get(f"trace/{device}/as4/{largest}")
        top = at[largest]
        labelled.append((scene, top))
        rays = ""
        if top and "eye_Mrays_per_s" in top:
            rays = ", ".join(num(top[f"{k}_Mrays_per_s"]) for k in
                             ("eye", "shadow", "reflected"))
        rows.append([scene] + [num(ms(at[s])) for s in sizes] + [
            ratio(ms(top), ms(as4)), rays,
            per_size(num(at[s]["max_abs_err"]) if at[s] and "max_abs_err" in at[s] else ""
                     for s in sizes),
            per_size(share(at[s]["share_off_gt2"], s) if at[s] and "share_off_gt2" in at[s]
                     else "" for s in sizes)])
    header = (["scene"] + sizes + [f"x AS4 at {largest}",
                                   f"Mrays/s at {largest}: eye, shadow, reflected",
                                   "max err (1/255), per size", "share > 2/255, per size"])
    return source_line(run, labelled) + [""] + table(header, rows)


def kind_secondary(run):
    """raytrace_bench's secondary/: the traced clutter of N spheres, four ways."""
    ways = ("loop", "loop_lists", "bvh", "bvh_lists")
    cases = []
    for name in run.names(r"secondary/[^/]+/[^/]+/[^/]+/\d+x\d+"):
        _, device, scene, _, size = name.split("/")
        if (device, scene, size) not in cases:
            cases.append((device, scene, size))
    count_of = lambda scene: int(re.sub(r"\D", "", scene) or 0)
    cases.sort(key=lambda c: (pixels(c[2]), count_of(c[1])))
    rows = []
    for device, scene, size in cases:
        b = {w: run.get(f"secondary/{device}/{scene}/{w}/{size}") for w in ways}
        both = b["bvh_lists"]
        rays = (f"{num(both['shadow_Mrays_per_s'])}, {num(both['reflected_Mrays_per_s'])}"
                if both else "")
        rows.append([str(count_of(scene)), size] + [num(ms(b[w])) for w in ways] + [
            ratio(ms(b["loop"]), ms(b["bvh"])), ratio(ms(b["bvh"]), ms(b["bvh_lists"])), rays])
    header = ["spheres (and the ground)", "size", "every sphere", "+ lights' lists", "BVH",
              "BVH + lights' lists", "BVH's gain", "lists' gain beside the BVH",
              "BVH + lists: shadow, reflected Mrays/s"]
    return source_line(run) + [""] + table(header, rows)


def whitted_scenes(run):
    """(scene, size) -> {side: benchmark} for whitted_bench's <side>/<scene>/<size>."""
    rows = {}
    for name in run.names(r"[^/]+/[^/]+/\d+x\d+"):
        side, scene, size = name.split("/")
        rows.setdefault((scene, size), {})[side] = run.get(name)
    return rows


def best_embree(by):
    """The faster of the Embree tracer's two ways (packets, single rays), or None."""
    return min((by[s] for s in ("embree_packets", "embree_single") if by.get(s)), key=ms,
               default=None)


def by_size_then_scene(scenes):
    """whitted_scenes' items, the smaller size first, then by scene name."""
    return sorted(scenes.items(), key=lambda kv: (pixels(kv[0][1]), kv[0][0]))


def arithmetic_of(b):
    """What a whitted_bench frame of ours ran in, from its counters."""
    if b.get("fp64"):
        return "fp64"
    return "float + extended" if b.get("extended") else "float"


def kind_whitted(run):
    """whitted_bench: each Whitted scene traced, untraced and by Embree."""
    rows = []
    for (scene, size), by in by_size_then_scene(whitted_scenes(run)):
        o, u, best = by.get("ours"), by.get("ours_untraced"), best_embree(by)
        if not o or not u or not best:
            continue
        d = by.get("ours_default")
        rows.append([scene, size, count(o["spheres"]), num(ms(o)), num(ms(u)),
                     ratio(ms(o), ms(u)), num(o["all_Mrays_per_s"]),
                     num(ms(by.get("embree_packets"))), num(ms(by.get("embree_single"))),
                     ratio(ms(best), ms(o)), num(best["all_Mrays_per_s"]),
                     num(ms(d)) if d else "", arithmetic_of(d) if d else "",
                     ratio(ms(best), ms(d)) if d else ""])
    header = ["scene", "size", "spheres", "ours (ms)", "untraced (ms)", "x untraced",
              "Mrays/s", "Embree packets (ms)", "Embree single (ms)", "best Embree / ours",
              "Embree Mrays/s", "default mode (ms)", "its arithmetic",
              "best Embree / default"]
    # a run from before whitted_bench timed the default mode has no such columns
    if not any(r[-3] for r in rows):
        header, rows = header[:-3], [r[:-3] for r in rows]
    return source_line(run) + [""] + table(header, rows)


def kind_whitted_parts(run):
    """whitted_bench beyond the scenes' table: the cost against sphere count, the
    sphereflake's shadows and mirrors apart, its drag, and the one-off builds."""
    scenes = whitted_scenes(run)
    scaling = {}
    for (scene, size), by in scenes.items():
        m = re.fullmatch(r"scaling_(shadows|mirrors)_(\d+)", scene)
        if m and by.get("ours"):
            scaling.setdefault((int(m.group(2)), size), {})[m.group(1)] = by
    rows = []
    for (n, size), kinds in sorted(scaling.items()):
        row = [str(n), size]
        for kind in ("shadows", "mirrors"):
            by = kinds.get(kind, {})
            row += [num(ms(by.get("ours"))), num(ms(best_embree(by))) if by else "",
                    ratio(ms(best_embree(by)), ms(by.get("ours"))) if by else ""]
        rows.append(row)
    lines = source_line(run) + [""] + table(
        ["spheres", "size", "shadows (grid field): ours, ms", "best Embree, ms",
         "Embree / ours", "mirrors and shadows (clutter): ours, ms", "best Embree, ms",
         "Embree / ours"], rows)

    parts = []
    for (scene, size), by in by_size_then_scene(scenes):
        m = re.fullmatch(r"(.+)_(shadows_only|mirrors_only)", scene)
        base = scenes.get((m.group(1), size), {}) if m else {}
        if m and by.get("ours"):
            parts.append([f"{m.group(1)}, {m.group(2).replace('_', ' ')}", size,
                          num(ms(by["ours"])), num(ms(best_embree(by))),
                          ratio(ms(best_embree(by)), ms(by["ours"])),
                          ratio(ms(by["ours"]), ms(base.get("ours_untraced"))),
                          ratio(ms(by["ours"]), ms(base.get("ours")))])
        if by.get("ours_drag"):
            parts.append([f"{scene}, a drag step", size, num(ms(by["ours_drag"])), "", "",
                          ratio(ms(by["ours_drag"]), ms(by.get("ours_untraced"))),
                          ratio(ms(by["ours_drag"]), ms(by.get("ours")))])
    for name in run.names(r"(bvh_build|light_lists_build)/[^/]+"):
        what, scene = name.split("/")
        b = run.get(name)
        entries = f", {count(b['entries'])} entries" if "entries" in b else ""
        title = "BVH build" if what == "bvh_build" else "lights' lists build"
        # against the scene's frames at its smallest size
        frame_size = min((s for (n, s), by in scenes.items()
                          if n == scene and by.get("ours_untraced")), key=pixels, default="")
        frame = scenes.get((scene, frame_size), {})
        parts.append([f"{scene}, {title} ({count(b['spheres'])} spheres{entries})",
                      f"once per scene; frames at {frame_size}", num(ms(b)), "", "",
                      ratio(ms(b), ms(frame.get("ours_untraced"))),
                      ratio(ms(b), ms(frame.get("ours")))])
    if parts:
        lines += [""] + table(["part", "size", "ours (ms)", "best Embree (ms)",
                               "best Embree / ours", "x eye-ray frame", "x traced frame"],
                              parts)
    return lines


CAMERA_STAGES = ("camera", "marks", "binning", "lists", "kernel", "read")


def kind_camera(run):
    """camera_bench: per scene the median step of an orbit and its stages; then, where the
    JSON has them, the moving/ steps: the window's previews while the camera moves."""
    rows, labels = [], set()
    for name in run.names(r"(orbit|moving)/[^/]+/[^/]+/\d+x\d+"):
        kind, _, scene, size = name.split("/")
        b = run.get(name)
        if b is None:
            continue
        labels.add(b.get("label", ""))
        divisor = b.get("divisor", 1)
        shown = "exact" if kind == "orbit" else (
            "exact (within the budget)" if divisor == 1 else f"preview at 1/{count(divisor)}")
        rows.append([scene, size, shown, num(b["step_median_ms"])] +
                    [num(b.get(f"{stage}_ms")) for stage in CAMERA_STAGES])
    note = f" (label: {', '.join(sorted(l for l in labels if l))})" if any(labels) else ""
    header = ["scene", "size", "frames", "step"] + list(CAMERA_STAGES)
    return (source_line(run, note="; each cell the median over an orbit's steps, in ms",
                        path_note=note) +
            [""] + table(header, rows))


HEADLINE_VARIANTS = {
    "kernel/CPU0.0/precise": "this kernel (default: tile lists)",
    "kernel/CPU0.0/precise_all_spheres": "every sphere at every pixel (`--tiles off`)",
    "openmp_simd": "OpenMP + SIMD C++ loop",
}


def kind_headline(*runs):
    """The README's table: the AS4 frame by the kernel, by its all-spheres loop and by the
    OpenMP baseline, at each size, on each CPU whose render_bench JSON the marker names."""
    lines, rows = [], []
    sizes = sorted({n.split("/")[-1] for run in runs for n in run.names(r".*/\d+x\d+")},
                   key=pixels)
    for run in runs:
        lines += source_line(run, [("kernel", run.get(f"kernel/CPU0.0/precise/{sizes[-1]}"))])
        model = run.context.get("cpu_model", "CPU not recorded")
        isa = run.context.get("cpu_vector_isa")
        cpu = f"{model} ({isa})" if isa else model
        baseline = ms(run.get(f"openmp_simd/{sizes[-1]}"))
        for variant, title in HEADLINE_VARIANTS.items():
            at = [run.get(f"{variant}/{size}") for size in sizes]
            if not any(at):
                continue
            rows.append([title, cpu] + [num(ms(b)) for b in at] +
                        [ratio(baseline, ms(at[-1]))])
    header = ["AS4 frame", "CPU"] + [f"{size} (ms)" for size in sizes] + [
        f"x the baseline at {sizes[-1]}"]
    return lines + [""] + table(header, rows)


KINDS = {name[len("kind_"):]: f for name, f in globals().items() if name.startswith("kind_")}


# ---------------------------------------------------------------------------------------
# The markdown file

def regenerate(text, origin):
    """The file's text with every table region made anew, and the first region that
    changed (its marker's line number and text), or None."""
    lines = text.split("\n")
    out, first_change, i = [], None, 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        i += 1
        m = START.match(line)
        if not m:
            continue
        kind, path = m.groups()
        start = i
        while i < len(lines) and lines[i] != END:
            if START.match(lines[i]):
                sys.exit(f"{origin}:{i + 1}: a table marker before the `{END}` of line {start}")
            i += 1
        if i == len(lines):
            sys.exit(f"{origin}:{start}: `{line}` has no `{END}` after it")
        if kind not in KINDS:
            sys.exit(f"{origin}:{start}: unknown table kind {kind!r} "
                     f"(known: {', '.join(sorted(KINDS))})")
        paths = path.split(",")  # a kind may compare several runs
        for one in paths:
            if not os.path.isfile(os.path.join(ROOT, one)):
                sys.exit(f"{origin}:{start}: no file {one} (relative to {ROOT})")
        region = KINDS[kind](*[Run(one) for one in paths]) + [""]
        if region != lines[start:i] and first_change is None:
            first_change = (start, line)
        out += region
    return "\n".join(out), first_change


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="write nothing; exit 1 if regenerating would change a file")
    parser.add_argument("files", nargs="*", default=["docs/performance.md"])
    args = parser.parse_args()
    stale = False
    for name in args.files:
        path = name if os.path.isabs(name) or os.path.exists(name) else os.path.join(ROOT, name)
        with open(path) as f:
            text = f.read()
        new, change = regenerate(text, name)
        if change is None and new == text:
            continue
        if args.check:
            where = f"line {change[0]}: {change[1]}" if change else "outside the tables"
            print(f"{name}: the table at {where} differs from what "
                  f"docs/make_performance.py makes of its JSON; run "
                  f"`python3 docs/make_performance.py {name}`", file=sys.stderr)
            stale = True
        else:
            with open(path, "w") as f:
                f.write(new)
            print(f"{name}: tables regenerated", file=sys.stderr)
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())
