#!/usr/bin/env python3
"""make bench: the whole tsun command, stage by stage, as a farm pays for it.

Runs `tsun render` (and `tsun prepare`) from process start to exit on the Li River samples, at
960x540, 1920x1080 and 3840x2160 and at subdivision levels 0-2, once each, and prints one table:
seconds per stage (from --stats), the whole command (/usr/bin/time) and peak memory. Then the
fitted growth of each stage against pixels and against triangles, 1 against 2 threads, the
share of a one-frame task spent outside the frame, Blender Freestyle's outline time on the same
mesh, camera and resolution, the diffusion's bandwidth against a plain copy
(build/bin/tsun_bench_diffusion) with its byte count checked by cachegrind (when valgrind is
installed; not with --quick), and what the Cryptomatte mattes add to a frame.

The table is kept in bench/out/table.md, and every run is appended to bench/out/history.jsonl:
the `before` column is the previous run's whole-command time for the same case, so a slower
change shows.

Run from the project root after a release build:  bench/table.py [--quick] [--no-freestyle]
  --quick         skip 3840x2160 and subdivision level 2 (a few minutes instead of about ten)
  --no-freestyle  do not run Blender
"""
import argparse
import datetime
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TSUN = os.path.join(ROOT, "build", "bin", "tsun")
OUT = os.path.join(ROOT, "bench", "out")
MATTE_PAIRS = 7  # alternating pairs for the mattes' cost
FOUR = os.path.join(ROOT, "samples", "li_river", "li_river_tsun.yaml")
OUTLINE = os.path.join(ROOT, "samples", "li_river", "li_river.yaml")

SETUP = ["before_main", "image_library", "scene", "read", "subdivide", "mesh", "shot", "surface"]
FRAME = ["view", "strokes", "brush", "diffusion", "compose"]
STAGES = SETUP + FRAME + ["write"]


def size(w, h):
    return ["--set", f"render.width={w}", "--set", f"render.height={h}"]


def dem_4000():
    """The Li River DEM resampled (Lanczos) to 4000x4000 samples, made once in bench/out by
    OpenImageIO's oiiotool; the --set arguments that render it over the sample's ground."""
    source = os.path.join(ROOT, "samples", "li_river", "yangshuo_li_river_648x648_u16_feet.png")
    dem = os.path.join(OUT, "li_river_4000x4000_u16_feet.png")
    if not os.path.exists(dem):
        tmp = dem + ".tmp.png"
        subprocess.run(["oiiotool", source, "--resize:filter=lanczos3", "4000x4000",
                        "-d", "uint16", "-o", tmp], check=True)
        os.replace(tmp, dem)
    # 647 cells of 90 m become 3999 cells over the same ground.
    return ["--set", f"terrain.source={dem}", "--set", f"terrain.cell_size={90 * 647 / 3999}"]


def level(n):
    return ["--set", f"terrain.subdivision.level={n}"]


def timed(cmd, env):
    """Runs cmd under /usr/bin/time: (elapsed seconds, peak resident MiB)."""
    with tempfile.NamedTemporaryFile("r", suffix=".time") as t:
        r = subprocess.run(["/usr/bin/time", "-o", t.name, "-f", "%e %M"] + cmd, env=env,
                           stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if r.returncode != 0:
            sys.exit(f"bench/table.py: {' '.join(cmd)} failed:\n{r.stderr}")
        elapsed, kb = t.read().split()[-2:]
        return float(elapsed), int(kb) / 1024.0


def render(name, scene, args, cache, fresh=False, threads=0):
    """One whole `tsun render` of frame 1; returns its row."""
    if fresh and os.path.isdir(cache):
        shutil.rmtree(cache)
    os.makedirs(cache, exist_ok=True)
    env = dict(os.environ, TSUN_CACHE_DIR=cache)
    work = tempfile.mkdtemp(prefix="tsun-bench-")
    try:
        stats = os.path.join(work, "stats.json")
        # The preview the scene asks for too (a task writes it), but into the scratch folder:
        # the scene's own goes to out/, which a fresh clone does not have.
        cmd = [TSUN, "render", scene, "-f", "1", "-o", os.path.join(work, "f.####.exr"),
               "--stats", stats, "--progress", "none", "--threads", str(threads),
               "--set", "output.preview=" + os.path.join(work, "f.####.jpg")] + args
        whole, peak = timed(cmd, env)
        s = json.load(open(stats))
    finally:
        shutil.rmtree(work)
    f = s["frames"][0]["seconds"]
    setup = s["setup_seconds"]
    t = s["terrain"]
    row = {"case": name, "triangles": t["triangles"], "whole": whole, "peak_mib": peak,
           "before_main": setup["before_main"],
           # OpenImageIO's load, beside the frame (core/image_io.h): not added to `outside`.
           "image_library": setup.get("image_library", 0.0), "scene": setup["scene"],
           "read": t["read_seconds"], "subdivide": t["subdivide_seconds"],
           "mesh": t["mesh_seconds"], "shot": setup["shot"], "surface": setup["surface"]}
    for k in FRAME + ["write"]:
        row[k] = f.get(k, 0.0)
    row["diffusion_steps"] = s["frames"][0].get("diffusion_steps", 0)
    row["deflater"] = s.get("exr_zip_deflater", "zlib")
    row["frame"] = sum(row[k] for k in FRAME)
    row["outside"] = (whole - row["frame"]) / whole
    return row


def prepare(name, scene, args, cache):
    if os.path.isdir(cache):
        shutil.rmtree(cache)
    os.makedirs(cache)
    work = tempfile.mkdtemp(prefix="tsun-bench-")
    try:
        stats = os.path.join(work, "stats.json")
        whole, peak = timed([TSUN, "prepare", scene, "--stats", stats] + args,
                            dict(os.environ, TSUN_CACHE_DIR=cache))
        s = json.load(open(stats))
    finally:
        shutil.rmtree(work)
        shutil.rmtree(cache)
    return {"case": name, "triangles": s["terrain"]["triangles"], "whole": whole,
            "peak_mib": peak, "analysis": s["surface"]["seconds"],
            "write": s["surface"]["write_seconds"],
            "cache_bytes_per_triangle": s["surface"]["cache_bytes_per_triangle"]}


def slope(xs, ys):
    """Least-squares exponent b of y = a x^b (None where a stage took no time)."""
    pts = [(math.log(x), math.log(y)) for x, y in zip(xs, ys) if y > 1e-4]
    if len(pts) < 2:
        return None
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    sxx = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / sxx if sxx > 0 else None


def freestyle():
    """Blender's Freestyle outline time on the outline benchmark's mesh, camera, 1920x1080."""
    if not shutil.which("blender"):
        return None
    subprocess.run([os.path.join(ROOT, "build", "bin", "tsun_bench_export"),
                    os.path.join(OUT, "li_river.obj"), os.path.join(OUT, "camera.json")],
                   check=True)
    log = os.path.join(OUT, "blender.log")
    with open(log, "w") as out:
        r = subprocess.run(["blender", "-b", "--factory-startup", "-P",
                            os.path.join(ROOT, "bench", "freestyle", "render_freestyle.py"),
                            "--", os.path.join(OUT, "li_river.obj"),
                            os.path.join(OUT, "camera.json"), OUT], stdout=out,
                           stderr=subprocess.STDOUT)
    for line in open(log):
        if line.startswith("FREESTYLE_RESULT"):
            fields = dict(kv.split("=") for kv in line.split()[1:])
            return float(fields["freestyle_only"])
    print(f"bench/table.py: Blender gave no result (exit {r.returncode}); see {log}")
    return None


def diffusion_bandwidth():
    """The diffusion benchmark's bytes a second and the copy's, from the same run."""
    out = subprocess.run([os.path.join(ROOT, "build", "bin", "tsun_bench_diffusion"),
                          "--benchmark_format=json"], capture_output=True, text=True,
                         check=True).stdout
    runs = {b["name"]: b for b in json.loads(out)["benchmarks"]}
    d = runs["BM_DiffuseSampleFrame1080p/real_time"]
    c = runs["BM_CopySameArrays/real_time"]
    return {"diffusion_seconds": d["real_time"] / 1000, "diffusion_bytes_per_s": d["bytes_per_s"],
            "copy_bytes_per_s": c["bytes_per_s"],
            "fraction": d["bytes_per_s"] / c["bytes_per_s"],
            "bytes_per_update": d.get("bytes_per_update")}


def last_level_cache():
    """This machine's last-level cache as cachegrind's --LL wants it: size,ways,line."""
    base = "/sys/devices/system/cpu/cpu0/cache"
    best = None
    for index in sorted(os.listdir(base)) if os.path.isdir(base) else []:
        d = os.path.join(base, index)
        try:
            kind = open(os.path.join(d, "type")).read().strip()
            level = int(open(os.path.join(d, "level")).read())
            size = open(os.path.join(d, "size")).read().strip()
            ways = int(open(os.path.join(d, "ways_of_associativity")).read())
            line = int(open(os.path.join(d, "coherency_line_size")).read())
        except (OSError, ValueError):
            continue
        if kind == "Instruction" or (best and best[0] >= level):
            continue
        factor = {"K": 1024, "M": 1024 * 1024}.get(size[-1], 1)
        best = (level, int(size.rstrip("KM")) * factor, ways, line)
    return f"{best[1]},{best[2]},{best[3]}" if best else None


def diffusion_cachegrind():
    """The bytes that reach main memory in the diffusion benchmark, as cachegrind simulates this
    machine's last-level cache: its misses (reads, and writes, which allocate a line) times the
    line, on one thread so every tile runs where the collection is on. None without valgrind."""
    ll = last_level_cache()
    if not shutil.which("valgrind") or not ll:
        return None
    work = tempfile.mkdtemp(prefix="tsun-bench-")
    try:
        out = os.path.join(work, "callgrind.out")
        r = subprocess.run(["valgrind", "--tool=callgrind", "--cache-sim=yes", f"--LL={ll}",
                            "--toggle-collect=tsun::diffuse*", f"--callgrind-out-file={out}",
                            os.path.join(ROOT, "build", "bin", "tsun_bench_diffusion"),
                            "--threads=1", "--benchmark_filter=BM_DiffuseSampleFrame1080p",
                            "--benchmark_min_time=0.01", "--benchmark_format=json"],
                           capture_output=True, text=True)
        if r.returncode != 0:
            print(f"bench/table.py: cachegrind's run failed (exit {r.returncode}):\n"
                  f"{r.stderr[-2000:]}")
            return None
        bench = json.loads(r.stdout)["benchmarks"][0]
        events = totals = None
        for line in open(out):
            if line.startswith("events:"):
                events = line.split()[1:]
            elif line.startswith("totals:"):
                totals = [int(v) for v in line.split()[1:]]
    finally:
        shutil.rmtree(work)
    misses = dict(zip(events, totals))
    line = int(ll.split(",")[2])
    updates = bench["papel_updates"] * bench["iterations"]
    return {"ll": ll, "measured_bytes_per_update":
            (misses["DLmr"] + misses["DLmw"]) * line / updates,
            "counted_bytes_per_update": bench["bytes_per_update"]}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--no-freestyle", action="store_true")
    a = ap.parse_args()
    if not os.access(TSUN, os.X_OK):
        sys.exit("bench/table.py: no build/bin/tsun (make build first)")
    os.makedirs(OUT, exist_ok=True)
    caches = os.path.join(OUT, "cache")

    rows = []

    def run(*args, **kw):
        row = render(*args, **kw)
        print(f"  {row['case']}: {row['whole']:.2f} s, {row['peak_mib']:.0f} MiB", flush=True)
        rows.append(row)
        return row

    print("whole commands, frame 1 (one run each):", flush=True)
    c0 = os.path.join(caches, "level0")
    first = run("four-style 1920x1080 L0, first render", FOUR, size(1920, 1080), c0, fresh=True)
    sizes = [(960, 540), (1920, 1080)] + ([] if a.quick else [(3840, 2160)])
    # A farm's task finds its shot's paper sheet made (by `tsun prepare`, or the first task):
    # each other size's is made once, unmeasured, before its row.
    for w, h in sizes:
        if (w, h) != (1920, 1080):
            render("paper sheet", FOUR, size(w, h), c0)
    by_size = [run(f"four-style {w}x{h} L0", FOUR, size(w, h), c0) for w, h in sizes]
    one = run("four-style 1920x1080 L0, 1 thread", FOUR, size(1920, 1080), c0, threads=1)
    two = by_size[1]
    # The outline frame against Freestyle is a goal with little margin, and one run is within
    # this machine's noise (its write alone 0.36-0.58 s between runs): the median of three.
    outlines = sorted((render("outline 1920x1080 L0", OUTLINE, size(1920, 1080), c0)
                       for _ in range(3)), key=lambda r: r["whole"])
    outline = outlines[1]
    print(f"  {outline['case']} (median of 3): {outline['whole']:.2f} s, "
          f"{outline['peak_mib']:.0f} MiB", flush=True)
    rows.append(outline)
    # What the Cryptomatte mattes cost (issue 18): the frame without and with all three types,
    # in alternating pairs, as one run each is within this machine's noise (a pair's ratio
    # ranges over +-15%); the median of each, and the median of the pairs' ratios.
    mattes = ["--set", "output.cryptomatte=[style,region,stroke]"]
    plain, matted = [], []
    for _ in range(MATTE_PAIRS):
        plain.append(render("four-style 1920x1080 L0, no mattes", FOUR, size(1920, 1080), c0))
        matted.append(render("four-style 1920x1080 L0, style, region and stroke mattes", FOUR,
                             size(1920, 1080) + mattes, c0))
    pair_ratios = sorted(m["whole"] / p["whole"] for p, m in zip(plain, matted))
    matte_pair_ratio = pair_ratios[len(pair_ratios) // 2]
    plain, matted = (sorted(rs, key=lambda r: r["whole"])[len(rs) // 2] for rs in (plain, matted))
    for r in (plain, matted):
        print(f"  {r['case']} (median of {MATTE_PAIRS}): {r['whole']:.2f} s, "
              f"{r['peak_mib']:.0f} MiB", flush=True)
        rows.append(r)
    levels = [first]
    for n in [1] + ([] if a.quick else [2]):
        levels.append(run(f"four-style 1920x1080 L{n}, first render", FOUR,
                          size(1920, 1080) + level(n), os.path.join(caches, f"level{n}"),
                          fresh=True))
    # What each farm task of a dense terrain pays once the shot's caches are made.
    if not a.quick:
        run("four-style 1920x1080 L2, caches made", FOUR, size(1920, 1080) + level(2),
            os.path.join(caches, "level2"))
    # The goals' largest terrain: a 4000x4000 DEM (32 M triangles) must fit this machine. The
    # Li River sample resampled to 4000x4000 over the same ground (not in the growth fits,
    # which span the sample and its two subdivision levels).
    if not a.quick:
        run("four-style 1920x1080, 4000x4000 DEM, first render", FOUR,
            size(1920, 1080) + dem_4000(), os.path.join(caches, "dem4000"), fresh=True)
    prep = prepare("prepare L1", FOUR, level(1), os.path.join(caches, "prepare"))
    print(f"  {prep['case']}: {prep['whole']:.2f} s", flush=True)
    shutil.rmtree(caches, ignore_errors=True)

    fs = None if a.no_freestyle else freestyle()
    bw = diffusion_bandwidth()
    # A few minutes under valgrind: not with --quick.
    cg = None if a.quick else diffusion_cachegrind()

    history = os.path.join(OUT, "history.jsonl")
    before = {}
    if os.path.exists(history):
        lines = [json.loads(l) for l in open(history) if l.strip()]
        if lines:
            before = {r["case"]: r["whole"] for r in lines[-1]["rows"]}

    lines = []
    head = ["case", "triangles"] + STAGES + ["frame", "whole", "before", "peak GiB", "outside"]
    lines.append("| " + " | ".join(head) + " |")
    lines.append("|" + "---|" * len(head))
    for r in rows:
        cells = [r["case"], f"{r['triangles'] / 1e6:.2f} M"]
        cells += [f"{r[k]:.2f}" for k in STAGES]
        b = before.get(r["case"])
        cells += [f"{r['frame']:.2f}", f"**{r['whole']:.2f}**", f"{b:.2f}" if b else "",
                  f"{r['peak_mib'] / 1024:.2f}", f"{r['outside']:.0%}"]
        lines.append("| " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("Seconds; `outside` is the share of the whole command spent outside the frame "
                 "itself (view, strokes, brush, diffusion, compose). `image_library` is "
                 "OpenImageIO's load on a thread of its own beside the frame: on 2 cores the "
                 "frame's stages include what it took from them.")
    lines.append("")
    lines.append(f"- `tsun prepare` at level 1 ({prep['triangles'] / 1e6:.2f} M triangles): "
                 f"{prep['whole']:.2f} s whole (analysis {prep['analysis']:.2f} s, cache write "
                 f"{prep['write']:.2f} s), {prep['cache_bytes_per_triangle']:.0f} B a triangle "
                 f"on disk, peak {prep['peak_mib'] / 1024:.2f} GiB (goals: 6 s, 150 B).")
    lines.append(f"- 2 threads against 1 (four-style 1920x1080): whole "
                 f"{one['whole'] / two['whole']:.2f}x, frame {one['frame'] / two['frame']:.2f}x "
                 f"(goal 1.7x).")
    px = [w * h for w, h in sizes]
    tris = [r["triangles"] for r in levels]
    for label, xs, rs in (("pixels", px, by_size), ("triangles", tris, levels)):
        if len(xs) < 2:
            continue
        exps = []
        for k in STAGES + ["frame", "whole"]:
            if k == "image_library":  # a fixed cost, not the frame's work
                continue
            e = slope(xs, [r[k] for r in rs])
            if e is not None:
                exps.append(f"{k} {e:.2f}")
        # A frame under 1080 lines diffuses in fewer, longer steps (diffusion_time_step), so
        # its diffusion is cheaper than its pixels alone say: the cost of a simulated step
        # is the figure that shows how the work grows with the papels.
        if label == "pixels" and all(r["diffusion_steps"] > 0 for r in rs):
            e = slope(xs, [r["diffusion"] / r["diffusion_steps"] for r in rs])
            if e is not None:
                exps.append(f"diffusion per simulated step {e:.2f}")
        lines.append(f"- Growth against {label} (exponent of a power-law fit, goal 1.1 at "
                     f"most): " + ", ".join(exps) + ".")
    lines.append(f"- Cryptomatte (style, region and stroke) on the four-style 1920x1080 frame, "
                 f"medians of {MATTE_PAIRS} alternating pairs: whole {matted['whole']:.2f} s "
                 f"against {plain['whole']:.2f} s, {matted['whole'] / plain['whole'] - 1:+.0%} "
                 f"(the pairs' median ratio {matte_pair_ratio - 1:+.0%}); frame and "
                 f"write {matted['frame'] + matted['write']:.2f} s against "
                 f"{plain['frame'] + plain['write']:.2f} s, "
                 f"{(matted['frame'] + matted['write']) / (plain['frame'] + plain['write']) - 1:+.0%}"
                 f"; peak {matted['peak_mib'] / plain['peak_mib'] - 1:+.0%} (goal +25% at most).")
    if fs:
        lines.append(f"- Blender Freestyle's outlines alone, same mesh, camera and 1920x1080: "
                     f"{fs:.2f} s. tsun whole command: four-style {two['whole'] / fs:.2f}x "
                     f"(the median of the {MATTE_PAIRS} runs without mattes "
                     f"{plain['whole'] / fs:.2f}x; goal 0.25), outline {outline['whole'] / fs:.2f}x "
                     f"(median of 3; goal 0.10).")
    lines.append(f"- Diffusion benchmark (outline sample, 1920x1080): "
                 f"{bw['diffusion_seconds']:.2f} s, {bw['diffusion_bytes_per_s'] / 2**30:.1f} "
                 f"GiB/s against a copy's {bw['copy_bytes_per_s'] / 2**30:.1f} GiB/s in the same "
                 f"run: {bw['fraction']:.2f} (goal 0.5; bytes counted as bench/diffusion_bench.cpp "
                 f"states).")
    if cg:
        mib = int(cg["ll"].split(",")[0]) / 2**20
        lines.append(f"- The diffusion's bytes checked by cachegrind ({mib:.0f} MiB last-level "
                     f"cache, one thread): {cg['measured_bytes_per_update']:.1f} B a papel update "
                     f"reach memory against the {cg['counted_bytes_per_update']:.1f} counted; "
                     f"with cachegrind's bytes the diffusion is "
                     f"{bw['fraction'] * cg['measured_bytes_per_update'] / cg['counted_bytes_per_update']:.2f}"
                     f" of a copy's bandwidth.")
    lines.append(f"- The EXRs' zip blocks deflated by {rows[0]['deflater']} "
                 f"(src/tsun/output/zip_deflate.h).")
    table = "\n".join(lines)
    stamp = datetime.datetime.now().isoformat(timespec="seconds")
    commit = subprocess.run(["git", "-C", ROOT, "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    text = f"# tsun benchmark, {stamp}, commit {commit}, {os.cpu_count()} cores\n\n{table}\n"
    print("\n" + text)
    open(os.path.join(OUT, "table.md"), "w").write(text)
    with open(history, "a") as h:
        h.write(json.dumps({"time": stamp, "commit": commit, "rows": rows, "prepare": prep,
                            "freestyle": fs, "diffusion": bw, "cachegrind": cg}) + "\n")
    print(f"(kept in {os.path.relpath(os.path.join(OUT, 'table.md'), ROOT)} and "
          f"{os.path.relpath(history, ROOT)})")


if __name__ == "__main__":
    main()
