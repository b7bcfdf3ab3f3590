#!/usr/bin/env python3
"""Ports a generated tree of GLSL ES 1.00 shaders with `shadecheck port DIR --out-dir OUT`
(with and without --prove) and converts the same files with the chain of command-line tools
(glslangValidator -G, spirv-val, spirv-opt -O, spirv-cross), both with 2 jobs; prints the
median wall time of each and the ratios. bench/README.md#port_tree_benchpy.

    bench/port_tree_bench.py build/bin/shadecheck [--shaders 1000] [--rounds 3] [--target glsl330]
"""
import argparse
import os
import random
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

VERTEX = """attribute vec4 a_Position;
attribute vec3 a_Normal;
uniform mat4 u_MvpMatrix;
uniform mat4 u_NormalMatrix;
uniform vec3 u_Color;
{uniforms}varying vec4 v_Color;
void main() {{
  gl_Position = u_MvpMatrix * a_Position;
  vec3 normal = normalize(vec3(u_NormalMatrix * vec4(a_Normal, 0.0)));
  float diffuse = 0.0;
{terms}  v_Color = vec4(u_Color * diffuse, 1.0);
}}
"""

FRAGMENT = """precision mediump float;
uniform float u_Gamma;
{uniforms}varying vec4 v_Color;
void main() {{
  vec3 c = v_Color.rgb;
{terms}  gl_FragColor = vec4(pow(c, vec3(u_Gamma)), v_Color.a);
}}
"""


def make_program(rng, index):
    lights = rng.randint(1, 4)
    vu = "".join(f"uniform vec3 u_Light{k};\nuniform float u_Weight{k};\n" for k in range(lights))
    vt = "".join(f"  diffuse += max(dot(normal, normalize(u_Light{k})), 0.0) * u_Weight{k};\n"
                 for k in range(lights))
    steps = rng.randint(1, 6)
    fu = "".join(f"uniform vec3 u_Tint{k};\n" for k in range(steps))
    ops = ["c = c * u_Tint{k};", "c = mix(c, u_Tint{k}, 0.25);", "c = c + u_Tint{k} * 0.125;",
           "c = clamp(c - u_Tint{k} * 0.0625, 0.0, 1.0);"]
    ft = "".join("  " + rng.choice(ops).format(k=k) + "\n" for k in range(steps))
    return VERTEX.format(uniforms=vu, terms=vt), FRAGMENT.format(uniforms=fu, terms=ft)


def lift(text, fragment):
    """The lift the chain needs, as shadecheck's does it for these shaders: glslang makes no
    SPIR-V from #version 100, so the chain is given GLSL ES 3.10 text, written before timing."""
    text = text.replace("attribute ", "in ").replace("varying ", "in " if fragment else "out ")
    head = "#version 310 es\n"
    if fragment:
        head += "layout(location = 0) out mediump vec4 fragColor;\n"
        text = text.replace("gl_FragColor", "fragColor")
    return head + text


CHAIN = """#!/bin/sh
# One file through the chain; $1 the lifted file, $2 its stage, $3 the output folder.
set -e
b="$3/$(basename "$1")"
glslangValidator -G --aml --amb -S "$2" -o "$b.spv" "$1" > /dev/null
spirv-val "$b.spv"
spirv-opt -O "$b.spv" -o "$b.opt.spv"
spirv-val "$b.opt.spv"
spirv-cross --version {version} {es}--no-420pack-extension "$b.opt.spv" --output "$b.glsl"
"""


def timed(command):
    start = time.perf_counter()
    result = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return time.perf_counter() - start, result


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("shadecheck")
    parser.add_argument("--shaders", type=int, default=1000)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--target", default="glsl330")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args()
    for tool in ("glslangValidator", "spirv-val", "spirv-opt", "spirv-cross"):
        if shutil.which(tool) is None:
            sys.exit(f"port_tree_bench: {tool} is not on PATH (scripts/setup.sh installs it)")
    version = {"glsl120": "120", "glsl330": "330", "glsl450": "450", "essl100": "100",
               "essl300": "300"}[args.target]
    es = "--es " if args.target.startswith("essl") else ""
    rng = random.Random(args.seed)
    work = tempfile.mkdtemp(prefix="port_tree_bench.")
    tree, lifted = os.path.join(work, "tree"), os.path.join(work, "lifted")
    os.makedirs(lifted)
    jobs = []
    for i in range(args.shaders // 2):
        folder = os.path.join(tree, f"lib{i % 10}")
        os.makedirs(folder, exist_ok=True)
        for stage, text in zip(("vert", "frag"), make_program(rng, i)):
            name = f"p{i:04d}.{stage}"
            with open(os.path.join(folder, name), "w") as f:
                f.write(text)
            path = os.path.join(lifted, name)
            with open(path, "w") as f:
                f.write(lift(text, stage == "frag"))
            jobs.append(f"{path} {stage}")
    chain = os.path.join(work, "chain.sh")
    with open(chain, "w") as f:
        f.write(CHAIN.format(version=version, es=es))
    os.chmod(chain, 0o755)
    job_list = os.path.join(work, "jobs.txt")
    with open(job_list, "w") as f:
        f.write("\n".join(jobs) + "\n")

    times = {"port": [], "port --prove": [], "chain": []}
    for _ in range(args.rounds):
        for method in times:
            out = tempfile.mkdtemp(dir=work)
            if method == "chain":
                command = ["sh", "-c", f"xargs -P 2 -L 1 sh -c '{chain} \"$0\" \"$1\" {out}' < {job_list}"]
            else:
                command = [args.shadecheck, "port", tree, "--target", args.target, "-O",
                           "--out-dir", out, "--jobs", "2"] + (["--prove"] if "prove" in method else [])
            seconds, result = timed(command)
            if result.returncode != 0:
                sys.exit(f"port_tree_bench: {method} failed ({result.returncode}): {result.stderr[-2000:]}")
            times[method].append(seconds)
            shutil.rmtree(out)
    print(f"port_tree_bench: {args.shaders} shaders ({args.shaders // 2} programs) to {args.target}, "
          f"2 jobs, {args.rounds} rounds; load average {os.getloadavg()[0]:.2f}")
    medians = {m: statistics.median(t) for m, t in times.items()}
    for method, t in times.items():
        print(f"  {method:14s} median {medians[method]:7.2f} s  (min {min(t):.2f}, max {max(t):.2f})")
    print(f"  chain / port          {medians['chain'] / medians['port']:.2f}x")
    print(f"  chain / port --prove  {medians['chain'] / medians['port --prove']:.2f}x")
    shutil.rmtree(work)


if __name__ == "__main__":
    main()
