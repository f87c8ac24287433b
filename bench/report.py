#!/usr/bin/env python3
"""The benchmark report: Google Benchmark JSON in, a Markdown table and a
plot out.

    report.py OUT_DIR lanevm.json [mesa-llvmpipe.json mesa-softpipe.json] [--doc docs/speed.md]

Every figure is the median over the run's repetitions, and every ratio sets
two medians of the same run side by side. Writes OUT_DIR/report.md and
OUT_DIR/divergence.svg (with gnuplot, when it is installed), and prints the
report. With --doc, that file's block between the bench markers gets
the machine, the 1,000,000-vertex table and the targets.
"""
import json
import os
import re
import shutil
import subprocess
import sys

SHADERS = ["transform.vert", "directional_light.vert", "spot_light.vert", "cube_map_texgen.vert", "skinning.vert",
           "texture_enable.vert", "texture_enable_const.vert", "fixed_function.vert"]
BACKENDS = ["scalar", "sse4", "avx2", "avx512"]
LANES = {"scalar": 1, "sse4": 8, "avx2": 16, "avx512": 32}  # invocations per batch
NATIVE = {"transform.vert", "directional_light.vert", "skinning.vert"}
FRACTIONS = ["0.000", "0.125", "0.500", "1.000"]
BIG = "1000000"
MESA_VERTICES = "999999"  # whole triangles


def load(paths):
    """{run_name: median entry}, and the contexts by file."""
    medians, contexts = {}, []
    for path in paths:
        with open(path) as f:
            data = json.load(f)
        contexts.append(data.get("context", {}))
        for b in data["benchmarks"]:
            if b.get("aggregate_name", "median") == "median" and not b.get("error_occurred"):
                medians[b.get("run_name", b["name"])] = b
    return medians, contexts


def rate(m, name):
    b = m.get(name)
    return b.get("vertices/s") if b else None


def mega(v):
    if v is None:
        return "–"
    return f"{v / 1e6:.1f} M" if v >= 1e6 else f"{v / 1e3:.0f} k"


def times(v):
    return "–" if v is None else f"{v:.2f}×"


def ratio(a, b):
    return a / b if a and b else None


UNIT_SECONDS = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def seconds(b):
    """An entry's time per iteration in seconds (real time when it was measured so)."""
    return b["real_time"] * UNIT_SECONDS[b.get("time_unit", "ns")] if b else None


THREADED = ["transform.vert", "directional_light.vert", "skinning.vert"]
DRAWCALL = ["transform.vert", "fixed_function.vert"]
DRAWCALL_SIZES = ["1", "16", "1024"]


def thread_scaling(m, shader):
    return ratio(rate(m, f"threads/{shader}/2/real_time"), rate(m, f"threads/{shader}/1/real_time"))


def context_value(contexts, key):
    for c in contexts:
        if key in c:
            return c[key]
    return None


def machine(contexts):
    cpu = context_value(contexts, "cpu_model") or "unknown CPU"
    features = context_value(contexts, "cpu_features") or ""
    mhz = context_value(contexts, "mhz_per_cpu")
    return f"{cpu}{f' ({mhz} MHz)' if mhz else ''}, {features}".strip(", ")


def throughput_table(m, size, out):
    mesa = size == BIG
    header = ["shader"] + BACKENDS + ["native scalar", "native AVX2"]
    if mesa:
        header += ["llvmpipe", "softpipe", "avx2 / llvmpipe", "avx2 / softpipe"]
    out.append("| " + " | ".join(header) + " |")
    out.append("|" + " --- |" * len(header))
    rows = SHADERS + (["passthrough.vert"] if mesa else [])
    for s in rows:
        native = rate(m, f"{s}/native-avx2/{size}")
        cells = [s]
        for b in BACKENDS:
            v = rate(m, f"{s}/{b}/{size}")
            cells.append(mega(v) + (f" ({times(ratio(v, native))})" if native and v else ""))
        cells += [mega(rate(m, f"{s}/native-scalar/{size}")), mega(native)]
        if mesa:
            llvm, soft = rate(m, f"{s}/mesa-llvmpipe/{MESA_VERTICES}/real_time"), rate(m, f"{s}/mesa-softpipe/{MESA_VERTICES}/real_time")
            cells += [mega(llvm), mega(soft), times(mesa_ratio(m, s, "llvmpipe")), times(mesa_ratio(m, s, "softpipe"))]
        out.append("| " + " | ".join(cells) + " |")


def mesa_ratio(m, shader, driver, backend="avx2"):
    """lanevm against Mesa: from the lanevm run interleaved with Mesa's in the
    Mesa binary when there is one, else from lanevm's own binary."""
    beside = rate(m, f"{shader}/{backend}-beside-{driver}/{MESA_VERTICES}/real_time")
    return ratio(beside or rate(m, f"{shader}/{backend}/{BIG}"), rate(m, f"{shader}/mesa-{driver}/{MESA_VERTICES}/real_time"))


def seconds_per_vertex(m, name):
    v = rate(m, name)
    return 1.0 / v if v else None


def divergence_costs(m, backend):
    t = lambda variant: seconds_per_vertex(m, f"divergence/{backend}/{variant}")
    then, other, uniform = t("then"), t("else"), t("uniform")
    mixed_all, coherent = t("mixed:1.000"), t("mixed:0.000")
    return {
        "mixed / (then + else)": ratio(mixed_all, then + other) if then and other else None,
        "uniform / then": ratio(uniform, then),
        "coherent / uniform": ratio(coherent, uniform),
    }


COSTLY_OPCODES = {"pow", "exp", "exp2", "log", "log2", "sin", "cos", "tan", "asin", "acos", "atan", "atan2",
                  "fdiv", "sqrt", "rsq", "nrm3", "nrm4", "tex2d", "texcube"}


def shader_profile(m, s):
    """Where a seed shader's draw goes (bench/bench_profile.cpp): the
    instructions a batch ran and the opcodes run most, from lanevm's
    profiler, and the share of vertex I/O, from its I/O twin's time."""
    p = m.get(f"profile/{s}/iterations:1")
    if not p:
        return "no profile in this run"
    mix = sorted(((v, k[len("opcode:"):]) for k, v in p.items() if k.startswith("opcode:")), reverse=True)
    # The four run most, and the costly ones (tens of cycles each, where
    # most opcodes take a few) wherever they rank.
    shown = mix[:4] + [(v, k) for v, k in mix[4:] if k.split(".")[0] in COSTLY_OPCODES]
    text = f"{p['instructions']:.0f} instructions a batch of 16 (" + ", ".join(f"{k} {v:.0%}" for v, k in shown) + ")"
    if "twin_instructions" not in p:
        return text
    io = ratio(rate(m, f"{s}/avx2/4096"), rate(m, f"io/{s}/avx2/4096"))
    if io is not None:
        text += f"; vertex I/O at most {io:.0%} of the draw (its I/O twin, {p['twin_instructions']:.0f} instructions)"
    return text


def thread_profile(m, s):
    """A 2-thread draw's memory traffic, beside the shader's profile."""
    b = m.get(f"threads/{s}/2/real_time")
    if not b or "bytes/vertex" not in b:
        return shader_profile(m, s)
    copy = m.get("memory/copy/2/real_time")
    ceiling = f" (memcpy on the same pool: {copy['bytes/s'] / 1e9:.1f} GB/s)" if copy else ""
    return (f"{b['bytes/vertex']:.0f} bytes a vertex read and written, {b['bytes/vertex'] * b['vertices/s'] / 1e9:.1f} GB/s "
            f"on 2 threads{ceiling}; " + shader_profile(m, s))


def compile_profile(m, s):
    p = m.get(f"compile-passes/{s}/iterations:5")
    if not p:
        return "no pass timings in this run"
    passes = sorted(((v, k[len("pass:"):]) for k, v in p.items() if k.startswith("pass:")), reverse=True)
    return "slowest passes: " + ", ".join(f"{k} {v:.0%}" for v, k in passes)


def divergence_profile(m, backend):
    """What a coherent branch adds to a batch over the same if on a uniform."""
    coherent = seconds_per_vertex(m, f"divergence/{backend}/mixed:0.000")
    uniform = seconds_per_vertex(m, f"divergence/{backend}/uniform")
    if not coherent or not uniform:
        return ""
    return f"a coherent branch costs {(coherent - uniform) * 16 * 1e9:.0f} ns a batch of 16 more than a uniform one"


def targets(m, backend="avx2"):
    """(target, measured, met, profile) rows; None measured when a figure is
    missing; the profile says where the time goes, for a missed target."""
    rows = []
    for s in sorted(NATIVE, key=SHADERS.index):
        r = ratio(rate(m, f"{s}/{backend}/{BIG}"), rate(m, f"{s}/native-avx2/{BIG}"))
        rows.append((f"{s}: AVX2 ≥ 0.5× native AVX2", r, r is not None and r >= 0.5, shader_profile(m, s)))
    for s in SHADERS:
        llvm, soft = mesa_ratio(m, s, "llvmpipe", backend), mesa_ratio(m, s, "softpipe", backend)
        rows.append((f"{s}: ≥ 2× llvmpipe", llvm, llvm is not None and llvm >= 2, shader_profile(m, s)))
        rows.append((f"{s}: ≥ 30× softpipe", soft, soft is not None and soft >= 30, shader_profile(m, s)))
    for s in SHADERS:
        r = ratio(rate(m, f"{s}/avx512/{BIG}"), rate(m, f"{s}/avx2/{BIG}"))
        rows.append((f"{s}: AVX-512 ≥ AVX2", r, r is not None and r >= 1, shader_profile(m, s)))
    for s in THREADED:
        r = thread_scaling(m, s)
        rows.append((f"{s}: 2 threads ≥ 1.8× one thread", r, r is not None and r >= 1.8, thread_profile(m, s)))
    d = divergence_costs(m, backend)
    for name, limit in (("mixed / (then + else)", 1.1), ("uniform / then", 1.05), ("coherent / uniform", 1.1)):
        rows.append((f"divergence, {name} ≤ {limit}", d[name], d[name] is not None and d[name] <= limit,
                     divergence_profile(m, backend)))
    for s in FRAGMENT_SCENES:
        r = fragment_ratio(m, s)
        rows.append((f"fragments, {s}: the plane path ≥ 1× llvmpipe, one thread", r, r is not None and r >= 1,
                     shader_profile(m, s)))
    for s in SHADERS:
        b = m.get(f"compile/{s}/real_time")
        limit = 50 if s == "fixed_function.vert" else 5
        ms = seconds(b) * 1e3 if b else None
        rows.append((f"compile {s} ≤ {limit} ms", ms, ms is not None and ms <= limit, compile_profile(m, s)))
    return rows


FRAGMENT_SCENES = ["fixed_function.frag", "environment_map.frag", "grid_texture.frag", "vertex_color.frag"]
FRAGMENT_BACKENDS = ["sse4", "avx2", "avx512", "generic"]
VIEWPORT = "1024"


def fragments(m, name):
    b = m.get(name) or m.get(name + "/real_time")
    return b.get("fragments/s") if b else None


def fragment_ratio(m, scene):
    """The plane path on AVX2 against llvmpipe on one thread, from the two
    runs interleaved in the Mesa binary."""
    return ratio(fragments(m, f"fragments/{scene}/planes-avx2-beside-llvmpipe/{VIEWPORT}"),
                 fragments(m, f"fragments/{scene}/mesa-llvmpipe/{VIEWPORT}"))


def fragment_table(m, out):
    header = ["shader"] + [f"{b} planes (rows)" for b in FRAGMENT_BACKENDS] + ["llvmpipe", "avx2 planes / llvmpipe"]
    out.append("| " + " | ".join(header) + " |")
    out.append("|" + " --- |" * len(header))
    for s in FRAGMENT_SCENES:
        cells = [s]
        for b in FRAGMENT_BACKENDS:
            planes = fragments(m, f"fragments/{s}/planes-{b}/{VIEWPORT}")
            rows = fragments(m, f"fragments/{s}/rows-{b}/{VIEWPORT}")
            cells.append(f"{mega(planes)} ({mega(rows)})")
        cells += [mega(fragments(m, f"fragments/{s}/mesa-llvmpipe/{VIEWPORT}")), times(fragment_ratio(m, s))]
        out.append("| " + " | ".join(cells) + " |")


DOC_BEGIN = "<!-- bench results begin: written by make bench (bench/report.py) -->"
DOC_END = "<!-- bench results end -->"


def report(m, contexts):
    """The whole report, and the part of it docs/speed.md shows."""
    out = [f"Machine: {machine(contexts)}; one thread; medians of "
           f"{context_value(contexts, 'repetitions') or 'several'} repetitions."]
    renderer = context_value(contexts, "mesa_llvmpipe")
    if renderer:
        out.append(f"Mesa: {renderer}; softpipe: {context_value(contexts, 'mesa_softpipe') or 'not run'}.")
    else:
        out.append("Mesa peers: not run (EGL, GLES or Mesa's drivers are absent).")
    out.append("")
    out.append(f"### Vertices per second, {int(BIG):,} vertices")
    out.append("")
    out.append("In brackets: the ratio to native AVX2 code on the same rows, where there is a native version.")
    out.append("Mesa draws 999,999 vertices (whole triangles) with transform feedback and the rasterizer discarded; "
               "passthrough.vert (gl_Position = a_position) shows its fixed cost per vertex. "
               "The ratios to Mesa pair each Mesa figure with lanevm's AVX2 run interleaved with it in the same process.")
    out.append("")
    throughput_table(m, BIG, out)
    out.append("")
    doc_tables = len(out)
    out.append("### Vertices per second, 4,096 vertices")
    out.append("")
    throughput_table(m, "4096", out)
    out.append("")
    out.append("### Targets (AVX2 backend, 1,000,000 vertices)")
    out.append("")
    out.append("Beside every missed target, the profile behind it: what the draw ran (lanevm's profiler, AVX2, "
               "4,096 vertices) and the share of vertex I/O (an I/O twin with the shader's inputs and outputs "
               "and nothing between, drawn through the same buffers), or the compile's slowest passes.")
    out.append("")
    out.append("| target | measured | | where the time goes |")
    out.append("| --- | --- | --- | --- |")
    for name, value, met, profile in targets(m):
        shown = "–" if value is None else (f"{value:.2f} ms" if "compile" in name else times(value))
        verdict = "met" if met else ("missed" if value is not None else "not measured")
        out.append(f"| {name} | {shown} | {verdict} | {profile if verdict == 'missed' else ''} |")
    out.append("")
    targets_end = len(out)
    out.append("### Threads and draw calls (AVX2, through the API)")
    out.append("")
    out.append("A 1,000,000-vertex draw on the context's pool (wall time), and what one draw call costs for "
               "the few vertices a rasterizer's tile asks for.")
    out.append("")
    out.append("| shader | 1 thread | 2 threads | scaling |")
    out.append("| --- | --- | --- | --- |")
    for sh in THREADED:
        one, two = rate(m, f"threads/{sh}/1/real_time"), rate(m, f"threads/{sh}/2/real_time")
        out.append(f"| {sh} | {mega(one)} | {mega(two)} | {times(thread_scaling(m, sh))} |")
    out.append("")
    out.append("| shader | " + " | ".join(f"draw of {n}" for n in DRAWCALL_SIZES) + " |")
    out.append("|" + " --- |" * (len(DRAWCALL_SIZES) + 1))
    for sh in DRAWCALL:
        cells = []
        for n in DRAWCALL_SIZES:
            t = seconds(m.get(f"drawcall/{sh}/{n}"))
            cells.append("–" if t is None else f"{t * 1e6:.2f} µs")
        out.append(f"| {sh} | " + " | ".join(cells) + " |")
    out.append("")
    threads_end = len(out)
    out.append(f"### Fragments per second, {VIEWPORT}x{VIEWPORT} (one thread)")
    out.append("")
    out.append("The demo's fragment shaders over a whole viewport (bench/FragmentScenes.h): the plane path "
               "(lvm_draw_quads, colours packed as RGBA8) and, in brackets, the row path (the embedder "
               "interpolates every fragment's inputs into rows for lvm_draw), each with the embedder's share; "
               "llvmpipe with LP_NUM_THREADS=1, the ratio from lanevm's AVX2 run interleaved with it.")
    out.append("")
    fragment_table(m, out)
    out.append("")
    out.append("### Divergence (4,096 vertices)")
    out.append("")
    header = ["backend", "then", "else", "uniform"] + [f"mixed {p}" for p in FRACTIONS] + \
             ["mixed / (then + else)", "uniform / then", "coherent / uniform"]
    out.append("| " + " | ".join(header) + " |")
    out.append("|" + " --- |" * len(header))
    for b in BACKENDS[1:]:
        cells = [b] + [mega(rate(m, f"divergence/{b}/{v}")) for v in ["then", "else", "uniform"]]
        cells += [mega(rate(m, f"divergence/{b}/mixed:{p}")) for p in FRACTIONS]
        cells += [times(v) for v in divergence_costs(m, b).values()]
        out.append("| " + " | ".join(cells) + " |")
    for d in ["llvmpipe", "softpipe"]:
        name = lambda v: f"divergence/mesa-{d}/{v}/real_time"
        if rate(m, name("mixed:0.000")):
            cells = [f"Mesa {d} ({MESA_DIVERGENCE_VERTICES} vertices)"] + [mega(rate(m, name(v))) for v in ["then", "else"]]
            cells += ["–"] + [mega(rate(m, name(f"mixed:{p}"))) for p in FRACTIONS] + ["–"] * 3
            out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("Loops (vertices per second): " + "; ".join(
        f"{b}: constant {mega(rate(m, f'divergence/{b}/loop_constant'))}, "
        f"uniform {mega(rate(m, f'divergence/{b}/loop_uniform'))}, "
        f"per vertex {mega(rate(m, f'divergence/{b}/loop_vertex'))}" for b in BACKENDS[1:]) + ".")
    out.append("")
    out.append("### Cost of one bytecode instruction")
    out.append("")
    out.append("Straight-line multiply-adds, as one dependent chain and as eight independent chains; "
               "time per instruction per batch (8 lanes on SSE4.1, 16 on AVX2, 32 on AVX-512).")
    out.append("")
    mhz = context_value(contexts, "mhz_per_cpu")
    out.append("| backend | dependent | independent |")
    out.append("| --- | --- | --- |")
    for b in BACKENDS[1:]:
        cells = [b]
        for kind in ("dependent", "independent"):
            e = m.get(f"interpreter/{b}/{kind}")
            if not e:
                cells.append("–")
                continue
            lanes = LANES[b]
            ns = 1e9 / e["vertices/s"] * lanes / e["instructions"]
            cells.append(f"{ns:.2f} ns" + (f" ({ns * mhz / 1000:.1f} cycles at {mhz} MHz)" if mhz else ""))
        out.append("| " + " | ".join(cells) + " |")
    out.append("")
    out.append("### Dispatch and the preshader (AVX2, 4,096 vertices)")
    out.append("")
    for s in ("transform.vert", "spot_light.vert"):
        goto, switch = rate(m, f"dispatch/{s}/goto"), rate(m, f"dispatch/{s}/switch")
        out.append(f"- {s}: computed goto {mega(goto)}, switch {mega(switch)}: {times(ratio(goto, switch))}")
    on, off = rate(m, "fixed_function.vert/avx2/4096"), rate(m, "fixed_function.vert/avx2-no-preshader/4096")
    out.append(f"- fixed_function.vert: preshader {mega(on)}, without {mega(off)}: {times(ratio(on, off))}")
    out.append("")
    out.append("### Tools for shader authors: what they cost (4,096 vertices, best backend, side by side)")
    out.append("")
    out.append("| shader | tools present, off | profiling | tracing one vertex |")
    out.append("| --- | --- | --- | --- |")
    for s in ("directional_light.vert", "skinning.vert"):
        cells = [m.get(f"tools/{s}/{t}") for t in ("off", "profile", "trace")]
        out.append(f"| {s} | " + " | ".join(times(c["tool/plain"]) if c else "–" for c in cells) + " |")
    out.append("")
    out.append("### Compile time and size")
    out.append("")
    out.append("| shader | GLSL to verified bytecode | again, from the cache | bytecode | SPIR-V |")
    out.append("| --- | --- | --- | --- | --- |")
    for s in SHADERS + ["color.frag"]:
        b = m.get(f"compile/{s}/real_time")
        cached = seconds(m.get(f"compile-cached/{s}/real_time"))
        if b:
            out.append(f"| {s} | {seconds(b) * 1e3:.2f} ms | " + ("–" if cached is None else f"{cached * 1e6:.1f} µs") +
                       f" | {int(b['bytecode_bytes']):,} B | {int(b['spirv_bytes']):,} B |")
    out.append("")
    out.append("### Vertex fetch, 1,000,000 vertices of one attribute")
    out.append("")
    out.append("| input | format | vertices/s | bytes/s |")
    out.append("| --- | --- | --- | --- |")
    for name, b in m.items():
        if name.startswith("fetch/"):
            _, target, fmt = name.split("/")
            out.append(f"| {target} | {fmt} | {mega(b['vertices/s'])} | {b['bytes/s'] / 1e9:.2f} GB |")
    targets_start = next(i for i, line in enumerate(out) if line.startswith("### Targets"))
    doc = out[:doc_tables] + out[targets_start:threads_end]
    return "\n".join(out) + "\n", "\n".join(doc) + "\n"


MESA_DIVERGENCE_VERTICES = "98,304"


def plot(m, contexts, path):
    """Throughput against the fraction of mixed batches: one line per backend,
    and Mesa's llvmpipe and softpipe on the same shader at the same fractions.
    Dashed: what running both sides one after the other costs, the bound a
    batch whose lanes all disagree should stay near. The y axis is
    logarithmic, so that softpipe, two orders of magnitude below, shows."""
    if not shutil.which("gnuplot"):
        print("report: gnuplot is not installed; no plot", file=sys.stderr)
        return False
    engines = [(b, f"divergence/{b}/{{}}", b) for b in BACKENDS[1:]]
    engines += [(f"Mesa {d}", f"divergence/mesa-{d}/{{}}/real_time", f"Mesa {d} ({MESA_DIVERGENCE_VERTICES} vertices)")
                for d in ["llvmpipe", "softpipe"] if rate(m, f"divergence/mesa-{d}/mixed:0.000/real_time")]
    data = path + ".dat"
    with open(data, "w") as f:
        for p in FRACTIONS:
            f.write(p + " " + " ".join(str((rate(m, name.format(f"mixed:{p}")) or 0) / 1e6) for _, name, _ in engines) + "\n")
    title = machine(contexts).replace('"', "'")
    lines = [f"'{data}' using 1:{i + 2} with linespoints lc {i + 1} title '{label}'" for i, (_, _, label) in enumerate(engines)]
    for i, (engine, name, _) in enumerate(engines):
        then, other = seconds_per_vertex(m, name.format("then")), seconds_per_vertex(m, name.format("else"))
        if then and other:
            lines.append(f"{1e-6 / (then + other)} with lines dt 2 lc {i + 1} title '{engine}: then + else'")
    lines = ", ".join(lines)
    script = (f"set terminal svg size 900,600 dynamic font 'sans,12'\nset output '{path}'\n"
              f"set title \"Divergent if/else, 4,096 vertices per draw on lanevm\\n{title}\" noenhanced\n"
              "set xlabel 'fraction of 32-vertex blocks whose vertices disagree'\n"
              "set ylabel 'M vertices/s (log scale)'\nset logscale y\nset grid\nset key outside right\n"
              f"plot {lines}\n")
    subprocess.run(["gnuplot"], input=script, text=True, check=True)
    os.remove(data)
    return True


def update_doc(path, block):
    with open(path) as f:
        text = f.read()
    begin, end = text.find(DOC_BEGIN), text.find(DOC_END)
    if begin < 0 or end < begin:
        print(f"report: {path} has no bench markers; left alone", file=sys.stderr)
        return
    with open(path, "w") as f:
        f.write(text[:begin + len(DOC_BEGIN)] + "\n" + block + text[end:])


def main():
    args = sys.argv[1:]
    doc = None
    if "--doc" in args:
        k = args.index("--doc")
        doc = args[k + 1]
        del args[k:k + 2]
    if len(args) < 2:
        sys.exit(__doc__)
    out_dir, paths = args[0], [p for p in args[1:] if os.path.exists(p)]
    m, contexts = load(paths)
    text, block = report(m, contexts)
    if doc:
        update_doc(doc, block)
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "report.md"), "w") as f:
        f.write(text)
    plot(m, contexts, os.path.join(out_dir, "divergence.svg"))
    print(text)


if __name__ == "__main__":
    main()
