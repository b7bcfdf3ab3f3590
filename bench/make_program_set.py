#!/usr/bin/env python3
"""Makes a large set of program/scene pairs for measuring `shadecheck check` at scale.

Each pair is one of the chapter's nine programs (shaders/*.scene.toml) with its own lights and
matrices: the light's direction or position and colour, the ambient colour where the program
has one, the model's rotation angles, the animation's angle and the camera's eye all drawn from
a seeded random generator, so the same seed makes the same set. The shaders are copied once; the
scenes name them beside themselves (docs/scene-format.md). Only values are changed, never keys,
so every scene stays as valid as the chapter's.

    bench/make_program_set.py OUT_DIR [--count 120] [--seed 1] [--shaders shaders]
"""
import argparse
import math
import pathlib
import random
import re
import shutil
import sys

NUMBER = r"-?[0-9.]+"
VECTOR3 = re.compile(r"\[\s*" + r"\s*,\s*".join([NUMBER] * 3) + r"\s*\]")


def vec(values):
    return "[" + ", ".join(f"{v:.4f}" for v in values) + "]"


def unit_direction(rng):
    # Towards the light, from the viewer's side of the cube so that most faces are lit.
    while True:
        d = [rng.uniform(-1, 1), rng.uniform(0.2, 1), rng.uniform(0.1, 1)]
        n = math.sqrt(sum(c * c for c in d))
        if n > 0.3:
            return [4 * c / n for c in d]


def varied_eye(rng, x, y, z):
    # The same distance from the centre, turned about the vertical axis and tilted a little.
    turn = math.radians(rng.uniform(-40, 40))
    c, s = math.cos(turn), math.sin(turn)
    return [c * x + s * z, y * rng.uniform(0.7, 1.3), -s * x + c * z]


def vary(text, name, rng, light_colour_used):
    """The scene `text` with new values; `name` becomes its [program] name. The light's colour
    changes only where the shaders read it (u_LightColor): LightedCube_animation hard-codes
    white, and a scene that says otherwise would be a wrong scene, not a finding."""
    out, table = [], ""
    for line in text.splitlines():
        header = re.match(r"^\[([a-z_]+)\]\s*$", line)
        if header:
            table = header.group(1)
        elif table == "program" and line.startswith("name ="):
            line = f'name = "{name}"'
        elif table == "light" and line.startswith("direction ="):
            line = "direction = " + vec(unit_direction(rng))
        elif table == "light" and line.startswith("position ="):
            line = "position = " + vec([rng.uniform(-4, 4), rng.uniform(1, 5), rng.uniform(2, 6)])
        elif table == "light" and line.startswith("color =") and light_colour_used:
            line = "color = " + vec([rng.uniform(0.6, 1.0) for _ in range(3)])
        elif table == "ambient" and line.startswith("color ="):
            line = "color = " + vec([rng.uniform(0.05, 0.3)] * 3)
        elif table == "animation" and line.startswith("angle ="):
            line = f"angle = {rng.uniform(0, 360):.3f}"
        elif table == "model" and "rotate =" in line:
            line = re.sub(r"rotate = " + NUMBER, f"rotate = {rng.uniform(-180, 180):.3f}", line)
        elif table == "view" and line.startswith("eye ="):
            eye = [float(v) for v in re.findall(NUMBER, VECTOR3.search(line).group(0))]
            line = "eye = " + vec(varied_eye(rng, *eye))
        out.append(line)
    if not any(l.startswith("name =") for l in out):  # a scene that takes its name from its file
        out.insert(out.index("[program]") + 1, f'name = "{name}"')
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("--count", type=int, default=120)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--shaders", type=pathlib.Path, default=pathlib.Path("shaders"))
    args = parser.parse_args()
    scenes = sorted(args.shaders.glob("*.scene.toml"))
    if not scenes:
        sys.exit(f"{args.shaders}: no *.scene.toml")
    args.out.mkdir(parents=True, exist_ok=True)
    rng = random.Random(args.seed)
    reads_light_colour = {}
    for scene in scenes:
        text = scene.read_text()
        reads_light_colour[scene] = False
        for key in ("vertex", "fragment"):
            shader = re.search(rf'^{key} = "([^"]+)"', text, re.M).group(1)
            shutil.copyfile(scene.parent / shader, args.out / pathlib.Path(shader).name)
            reads_light_colour[scene] |= "u_LightColor" in (scene.parent / shader).read_text()
    for i in range(args.count):
        scene = scenes[i % len(scenes)]
        base = scene.name[: -len(".scene.toml")]
        name = f"{base}_v{i:03d}"
        text = re.sub(r'^(vertex|fragment) = "(?:[^"]*/)?([^"/]+)"', r'\1 = "\2"', scene.read_text(), flags=re.M)
        (args.out / f"{name}.scene.toml").write_text(vary(text, name, rng, reads_light_colour[scene]))
    print(f"{args.count} programs from {len(scenes)} chapter programs in {args.out}")


if __name__ == "__main__":
    main()
