#!/usr/bin/env python3
"""Makes a large set of program/scene pairs for measuring `shadecheck check` at scale.

Each pair is one of the chapter's nine programs (shaders/*.scene.toml), or of the programs of
another folder (--shaders shaders/examples: several lights, specular terms, meshes from files
and a texture, which are copied beside the scenes), in a scene of its own:
every table of the chapter's scenes but [program]'s files, [lighting] and [provenance] gets new
values drawn from a seeded random generator: the cube's size or the sphere's divisions, the
material's colour (where it is an attribute), the light's direction or position and colour, the
ambient colour, the model's steps (their angles, axes and translations; a rotation, and half the
time a translation, where the chapter has none and the normals go through the normal matrix), the
animation's axis and angle, the camera's eye, centre and up, the projection, the canvas's
size and clear colour, and the texture's filter and wrapping. Pair I of seed S draws from its own generator, seeded with "S/I", so the
same seed makes the same set and any slice of it can be made alone (--first). The shaders are
copied once; the scenes name them beside themselves (docs/scene-format.md). Only values change,
never keys, and every value stays in the range the format allows, so every scene stays as valid
as the chapter's and every program as correct.

    bench/make_program_set.py OUT_DIR [--count 120] [--first 0] [--seed 1] [--shaders shaders]
"""
import argparse
import math
import pathlib
import random
import re
import shutil
import sys

NUMBER = r"-?[0-9.]+(?:e-?[0-9]+)?"
VECTOR3 = re.compile(r"\[\s*" + r"\s*,\s*".join([f"({NUMBER})"] * 3) + r"\s*\]")


def vec(values):
    return "[" + ", ".join(f"{v:.4f}" for v in values) + "]"


def unit(rng):
    while True:
        d = [rng.uniform(-1, 1) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in d))
        if 0.3 < n <= 1:
            return [c / n for c in d]


def unit_direction(rng):
    # Towards the light, from the viewer's side of the cube so that most faces are lit.
    while True:
        d = [rng.uniform(-1, 1), rng.uniform(0.2, 1), rng.uniform(0.1, 1)]
        n = math.sqrt(sum(c * c for c in d))
        if n > 0.3:
            return [4 * c / n for c in d]


def light_position(rng, extent):
    # Outside the object's bounding sphere with room to spare: a light at a vertex or inside the
    # cube is the extremes catalogue's case, not an ordinary program's.
    scale = max(1.0, extent / 1.75)
    while True:
        p = [scale * rng.uniform(-4, 4), scale * rng.uniform(1, 5), scale * rng.uniform(2, 6)]
        if math.sqrt(sum(c * c for c in p)) > 1.5 * extent + 1.0:
            return p


def varied_eye(rng, x, y, z):
    # The same distance from the centre, turned about the vertical axis and tilted a little.
    turn = math.radians(rng.uniform(-40, 40))
    c, s = math.cos(turn), math.sin(turn)
    return [c * x + s * z, y * rng.uniform(0.7, 1.3), -s * x + c * z]


def canvas_size(rng):
    # Aspect ratios from 3:4 to 4:3, so that the chapter's fields of view still hold the object.
    width = rng.randint(160, 480)
    return width, max(1, min(4096, round(width / rng.uniform(0.75, 4 / 3))))


def model_steps(rng):
    steps = [f"  {{ rotate = {rng.uniform(-180, 180):.3f}, axis = {vec(unit(rng))} }},"]
    if rng.random() < 0.5:
        steps.insert(0, "  { translate = " + vec([rng.uniform(-0.4, 0.4) for _ in range(3)]) + " },")
    return ["steps = ["] + steps + ["]"]


class Shape:
    """What the scene draws, read before its values change: the light is kept outside it."""

    def __init__(self, text):
        half = re.search(r"^half_size = (" + NUMBER + ")", text, re.M)
        self.cube = re.search(r'^shape = "cube"', text, re.M) is not None
        self.half_size = float(half.group(1)) if half else 1.0
        self.normal_matrix = re.search(r"^normal_matrix = true", text, re.M) is not None


def vary(text, name, rng, light_colour_used):
    """The scene `text` with new values; `name` becomes its [program] name. The light's colour
    changes only where the shaders read it (u_LightColor): LightedCube_animation hard-codes
    white, and a scene that says otherwise would be a wrong scene, not a finding. The material's
    colour changes only where it is an attribute: the sphere's shaders write white themselves."""
    shape = Shape(text)
    size = rng.uniform(0.7, 1.2)
    half_size = shape.half_size * size
    extent = half_size * math.sqrt(3) if shape.cube else 1.0
    width, height = canvas_size(rng)
    out, table, source_shader = [], "", re.search(r'^source = "shader"', text, re.M) is not None
    for line in text.splitlines():
        header = re.match(r"^\[\[?([a-z_]+)\]\]?\s*$", line)
        if header:
            table = "light" if header.group(1) == "lights" else header.group(1)
        elif table == "program" and line.startswith("name ="):
            line = f'name = "{name}"'
        elif table == "geometry" and line.startswith("half_size ="):
            line = f"half_size = {half_size:.4f}"
        elif table == "geometry" and line.startswith("divisions ="):
            line = f"divisions = {rng.randint(8, 40)}"
        elif table == "material" and line.startswith("color =") and not source_shader:
            line = "color = [" + ", ".join(f"{v:.4f}" for v in [rng.uniform(0.2, 1.0) for _ in range(3)]
                                           + [rng.uniform(0.5, 1.0)]) + "]"
        elif table == "material" and line.startswith("shininess ="):
            line = f"shininess = {rng.uniform(2, 64):.3f}"
        elif table == "material" and line.startswith("specular_color ="):
            line = "specular_color = " + vec([rng.uniform(0.3, 1.0) for _ in range(3)])
        elif table == "texture" and line.startswith("filter ="):
            line = 'filter = "%s"' % rng.choice(["nearest", "linear"])
        elif table == "texture" and line.startswith(("wrap_s =", "wrap_t =")):
            line = line[:6] + ' = "%s"' % rng.choice(["clamp", "repeat", "mirrored-repeat"])
        elif table == "light" and line.startswith("attenuation ="):
            line = "attenuation = " + vec([rng.uniform(0.5, 1.5), rng.uniform(0, 0.1), rng.uniform(0, 0.05)])
        elif table == "light" and line.startswith("direction ="):
            line = "direction = " + vec(unit_direction(rng))
        elif table == "light" and line.startswith("position ="):
            line = "position = " + vec(light_position(rng, extent))
        elif table == "light" and line.startswith("color =") and light_colour_used:
            line = "color = " + vec([rng.uniform(0.6, 1.0) for _ in range(3)])
        elif table == "ambient" and line.startswith("color ="):
            line = "color = " + vec([rng.uniform(0.05, 0.3)] * 3)
        elif table == "model" and line.startswith("steps = []") and shape.normal_matrix:
            out.extend(model_steps(rng))
            continue
        elif table == "model" and "rotate =" in line:
            line = re.sub(r"rotate = " + NUMBER, f"rotate = {rng.uniform(-180, 180):.3f}", line)
            line = VECTOR3.sub(vec(unit(rng)), line)
        elif table == "model" and "translate =" in line:
            line = VECTOR3.sub(lambda m: vec([float(v) + rng.uniform(-0.4, 0.4) for v in m.groups()]), line)
        elif table == "animation" and line.startswith("axis ="):
            line = "axis = " + vec(unit(rng))
        elif table == "animation" and line.startswith("angle ="):
            line = f"angle = {rng.uniform(0, 360):.3f}"
        elif table == "view" and line.startswith("eye ="):
            eye = [float(v) for v in VECTOR3.search(line).groups()]
            line = "eye = " + vec(varied_eye(rng, *eye))
        elif table == "view" and line.startswith("center ="):
            line = "center = " + vec([rng.uniform(-0.3, 0.3) for _ in range(3)])
        elif table == "view" and line.startswith("up ="):
            line = "up = " + vec([rng.uniform(-0.3, 0.3), 1.0, rng.uniform(-0.3, 0.3)])
        elif table == "projection" and line.startswith("fovy ="):
            line = f"fovy = {rng.uniform(28, 40):.3f}"
        elif table == "projection" and line.startswith("near ="):
            line = f"near = {rng.uniform(0.5, 2.0):.4f}"
        elif table == "projection" and line.startswith("far ="):
            line = f"far = {rng.uniform(40, 200):.3f}"
        elif table == "canvas" and line.startswith("width ="):
            line = f"width = {width}"
        elif table == "canvas" and line.startswith("height ="):
            line = f"height = {height}"
        elif table == "canvas" and line.startswith("clear_color ="):
            line = "clear_color = [" + ", ".join(f"{rng.uniform(0, 0.3):.4f}" for _ in range(3)) + ", 1.0]"
        out.append(line)
    if not any(l.startswith("name =") for l in out):  # a scene that takes its name from its file
        out.insert(out.index("[program]") + 1, f'name = "{name}"')
    return "\n".join(out) + "\n"


def light_colour_names(text):
    """The uniforms a scene binds to a light's colour: the chapter's u_LightColor unless its
    [bindings] say otherwise, a struct's pattern ("u_Lights[].color") by its variable's name."""
    bound = re.findall(r'^"?([A-Za-z_][A-Za-z0-9_]*)[^=]*= "light_color', text, re.M)
    return bound or ["u_LightColor"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", type=pathlib.Path)
    parser.add_argument("--count", type=int, default=120)
    parser.add_argument("--first", type=int, default=0, help="index of the first pair to make (default 0)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--shaders", type=pathlib.Path, default=pathlib.Path("shaders"))
    args = parser.parse_args()
    if args.count < 0 or args.first < 0:
        parser.error("--count and --first must not be negative")
    scenes = sorted(args.shaders.glob("*.scene.toml"))
    if not scenes:
        sys.exit(f"{args.shaders}: no *.scene.toml")
    args.out.mkdir(parents=True, exist_ok=True)
    reads_light_colour = {}
    # The meshes and textures the scenes read.
    for data in sorted([*args.shaders.glob("*.obj"), *args.shaders.glob("*.png")]):
        shutil.copyfile(data, args.out / data.name)
    for scene in scenes:
        text = scene.read_text()
        reads_light_colour[scene] = False
        for key in ("vertex", "fragment"):
            shader = re.search(rf'^{key} = "([^"]+)"', text, re.M).group(1)
            shutil.copyfile(scene.parent / shader, args.out / pathlib.Path(shader).name)
            source = (scene.parent / shader).read_text()
            reads_light_colour[scene] |= any(re.search(rf"\b{re.escape(n)}\b", source)
                                             for n in light_colour_names(text))
    for i in range(args.first, args.first + args.count):
        scene = scenes[i % len(scenes)]
        base = scene.name[: -len(".scene.toml")]
        name = f"{base}_v{i:03d}"
        rng = random.Random(f"{args.seed}/{i}")
        text = re.sub(r'^(vertex|fragment) = "(?:[^"]*/)?([^"/]+)"', r'\1 = "\2"', scene.read_text(), flags=re.M)
        (args.out / f"{name}.scene.toml").write_text(vary(text, name, rng, reads_light_colour[scene]))
    print(f"{args.count} programs from {len(scenes)} chapter programs in {args.out}")


if __name__ == "__main__":
    main()
