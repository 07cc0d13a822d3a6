"""The command line: `vtkbtf` (installed) or `python3 -m vtkbtf`.

Every argument is checked while parsing, before any work: a bad one ends
the command with one line on stderr and exit status 2. A VTK algorithm that
fails during the work ends it with one line and exit status 1.
"""

import argparse
import math
import os
import sys

import numpy as np

import vtkbtf
from vtkbtf import commands, meshes, progress, synthesis
from vtkbtf.rendering import SURFACES

# vtkBTFHeightFieldSource::Seed and vtkBTFFactorize::Seed are unsigned int.
SEED_MAX = int(np.iinfo(np.uintc).max)


class Parser(argparse.ArgumentParser):
    """An argument parser whose error is one line (no usage block)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


class Formatter(argparse.ArgumentDefaultsHelpFormatter):
    """Shows each default, except for arguments whose default is None (their
    help says what happens without them)."""

    def _get_help_string(self, action):
        if action.default is None or action.default is False:
            return action.help
        return super()._get_help_string(action)


class Given(argparse.Action):
    """Stores the value and records that the option was given (for checks
    whose answer depends on whether a default is in force)."""

    def __call__(self, parser, namespace, values, option_string=None):
        setattr(namespace, self.dest, values)
        namespace.given = getattr(namespace, "given", frozenset()) | {self.dest}


class TopFormatter(Formatter, argparse.RawDescriptionHelpFormatter):
    """The top level's help keeps the examples' lines as written."""


EXAMPLES = """examples:
  %(prog)s generate weave.exr --pattern weave --size 64
  %(prog)s factorize weave.exr weave-model.exr --terms 12 --quantization int8
  %(prog)s render weave-model.exr torus.png --surface torus --terms 8
  %(prog)s inspect weave-model.exr --json
  %(prog)s synthesize bunny00.off --pattern hole --output bunny-hole
  %(prog)s main --output build/main

'%(prog)s COMMAND --help' lists a command's arguments and their defaults."""


# --- validators (argparse type= functions) ---------------------------------


def _int(text):
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None


def positive_int(text):
    value = _int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {value}")
    return value


def non_negative_int(text):
    value = _int(text)
    if value < 0:
        raise argparse.ArgumentTypeError(f"must not be negative, not {value}")
    return value


def seed(text):
    value = _int(text)
    if not 0 <= value <= SEED_MAX:
        raise argparse.ArgumentTypeError(f"must be in [0, {SEED_MAX}], not {value}")
    return value


def _float(text):
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"must be finite, not {text}")
    return value


def positive_float(text):
    value = _float(text)
    if value <= 0.0:
        raise argparse.ArgumentTypeError(f"must be positive, not {text}")
    return value


def non_negative_float(text):
    value = _float(text)
    if value < 0.0:
        raise argparse.ArgumentTypeError(f"must not be negative, not {text}")
    return value


def int_in(low, high):
    """An integer in [low, high] (e.g. vtkBTFAtlas's TextureSize and Gutter
    ranges)."""

    def check(text):
        value = _int(text)
        if not low <= value <= high:
            raise argparse.ArgumentTypeError(f"must be in [{low}, {high}], not {value}")
        return value

    check.__name__ = "integer"
    return check


def coordinate(text):
    return _float(text)


def fraction(text):
    value = _float(text)
    if not 0.0 < value < 1.0:
        raise argparse.ArgumentTypeError(f"must be between 0 and 1 (exclusive), not {text}")
    return value


def view_angle(text):
    value = _float(text)
    if not 0.0 < value < 180.0:
        raise argparse.ArgumentTypeError(f"must be between 0 and 180 degrees, not {text}")
    return value


def colour(text):
    value = _float(text)
    if not 0.0 <= value <= 1.0:
        raise argparse.ArgumentTypeError(f"must be in [0, 1], not {text}")
    return value


def input_path(text):
    """An existing, readable file or folder."""
    path = os.path.expanduser(text)
    if not os.path.exists(path):
        raise argparse.ArgumentTypeError(f"{text}: no such file or folder")
    if not os.access(path, os.R_OK):
        raise argparse.ArgumentTypeError(f"{text}: not readable")
    return path


def input_file(text):
    path = input_path(text)
    if not os.path.isfile(path):
        raise argparse.ArgumentTypeError(f"{text}: not a file")
    return path


def mesh_file(text):
    path = input_file(text)
    if os.path.splitext(path)[1].lower() not in meshes.EXTENSIONS:
        raise argparse.ArgumentTypeError(
            f"{text}: not a mesh file this reads (" + ", ".join(meshes.EXTENSIONS) + ")")
    return path


def _writable_folder(folder, text):
    if not os.path.isdir(folder):
        raise argparse.ArgumentTypeError(f"{text}: {folder} is not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise argparse.ArgumentTypeError(f"{text}: cannot write into {folder}")


def output_file(extension):
    """A file to write (created or replaced) with the given extension."""

    def check(text):
        path = os.path.expanduser(text)
        if os.path.isdir(path):
            raise argparse.ArgumentTypeError(f"{text}: is a folder, not a file")
        if not path.lower().endswith(extension):
            raise argparse.ArgumentTypeError(f"{text}: the file name must end in {extension}")
        if os.path.exists(path) and not os.access(path, os.W_OK):
            raise argparse.ArgumentTypeError(f"{text}: cannot overwrite it")
        _writable_folder(os.path.dirname(os.path.abspath(path)), text)
        return path

    check.__name__ = f"{extension} file"
    return check


def output_folder(text):
    """A folder to write into, created if missing."""
    path = os.path.expanduser(text)
    if os.path.exists(path) and not os.path.isdir(path):
        raise argparse.ArgumentTypeError(f"{text}: is a file, not a folder")
    existing = os.path.abspath(path)
    while not os.path.exists(existing):
        existing = os.path.dirname(existing)
    _writable_folder(existing, text)
    return path


# --- the parser ------------------------------------------------------------


def build_parser(prog):
    parser = Parser(prog=prog, formatter_class=TopFormatter, epilog=EXAMPLES,
                    description="Bidirectional Texture Functions for VTK: generate, factorize,\n"
                    "render and inspect BTF samples and models.")
    parser.add_argument("--version", action="version",
                        version=f"%(prog)s {vtkbtf.__version__} (VTK {vtkbtf.VTK_VERSION})")
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--progress", choices=progress.MODES, default="auto",
                        help="progress display on stderr: a bar on a terminal (auto, with "
                        "tqdm), plain lines such as 'factorizing: 40%%' in a pipe or file")
    commands_ = parser.add_subparsers(dest="command", required=True, metavar="COMMAND",
                                      parser_class=Parser)
    patterns = commands.PATTERNS

    generate = commands_.add_parser(
        "generate", parents=[common], formatter_class=Formatter,
        help="ray trace a built-in height field into a sample file",
        description="Ray trace a built-in height-field sample (vtkBTFHeightFieldSource) and "
        "write it as a vtkbtf sample file (OpenEXR, vtkBTFSampleWriter).")
    generate.add_argument("output", type=output_file(".exr"), help="the sample file to write")
    generate.add_argument("--pattern", choices=patterns, default="weave", help="the height field")
    generate.add_argument("--size", type=positive_int, default=128, help="texels per side")
    generate.add_argument("--grid", type=positive_int, default=8,
                          help="samples per angular dimension (n: n^4 images)")
    generate.add_argument("--rays", type=positive_int, default=4, help="jittered rays per texel")
    generate.add_argument("--seed", type=seed, default=1, help="seed of the ray placement")

    factorize = commands_.add_parser(
        "factorize", parents=[common], formatter_class=Formatter,
        help="factorize a sample into a model file",
        description="Factorize a BTF sample (a vtkbtf sample file, a UBO2014 .btf file or an "
        "image folder) into geometry maps and eigen PAFs (vtkBTFFactorize), optionally "
        "quantize it (vtkBTFQuantize), and write the model file (vtkBTFModelWriter). A "
        "sample on irregular directions is first reparameterized onto a grid "
        "(vtkBTFReparameterize).")
    factorize.add_argument("input", type=input_path,
                           help="sample file (.exr), UBO2014 file (.btf) or image folder")
    factorize.add_argument("output", type=output_file(".exr"), help="the model file to write")
    terms = factorize.add_mutually_exclusive_group()
    terms.add_argument("--terms", type=positive_int, default=12, help="terms N per channel")
    terms.add_argument("--error-budget", type=fraction, default=None,
                       help="instead of --terms: the fewest terms whose relative residual "
                       "e (paper Table 1) is at most this in every channel")
    factorize.add_argument("--max-terms", type=positive_int, default=40, action=Given,
                           help="the most terms --error-budget may take")
    factorize.add_argument("--method", choices=tuple(commands.METHODS), default="randomized",
                           help="the decomposition")
    factorize.add_argument("--colour", choices=tuple(commands.COLOUR_MODES), default="per-channel",
                           help="factorize R, G, B, or decorrelated colour axes")
    factorize.add_argument("--quantization", choices=tuple(commands.QUANTIZATIONS),
                           default="float32", help="storage precision of the model")
    factorize.add_argument("--grid", type=positive_int, default=8,
                           help="samples per angular dimension of the grid an irregular "
                           "sample is reparameterized onto")
    factorize.add_argument("--seed", type=seed, default=1,
                           help="seed of the randomized method's test matrix")

    render = commands_.add_parser(
        "render", parents=[common], formatter_class=Formatter,
        help="render a model file on a surface into a PNG",
        description="Render a model file on a mesh or a built-in surface with the GPU mapper "
        "(vtkBTFPolyDataMapper) in an offscreen window and write a PNG.")
    render.add_argument("model", type=input_file, help="the model file (.exr)")
    render.add_argument("output", type=output_file(".png"), help="the PNG to write")
    where = render.add_mutually_exclusive_group()
    where.add_argument("--surface", choices=tuple(SURFACES), default="torus",
                       help="a built-in surface")
    where.add_argument("--mesh", type=mesh_file, default=None,
                       help="instead of --surface: a mesh file (" + ", ".join(meshes.EXTENSIONS)
                       + ") with texture coordinates; its Normals and Tangents when it has "
                       "them (as the atlas mesh of synthesize), else frames made for it")
    render.add_argument("--tcoords", choices=tuple(meshes.TEXTURE_MAPS), default="file",
                        help="--mesh's texture coordinates: the file's, or a VTK texture map's")
    render.add_argument("--terms", type=positive_int, default=None,
                        help="terms to sum per channel (default: all the model holds)")
    render.add_argument("--size", type=positive_int, nargs=2, metavar=("WIDTH", "HEIGHT"),
                        default=[400, 400], help="image size in pixels")
    render.add_argument("--camera", type=coordinate, nargs=3, metavar=("X", "Y", "Z"),
                        default=None, help="camera position (default: the surface's view, or "
                        "fitted to the mesh)")
    render.add_argument("--focal", type=coordinate, nargs=3, metavar=("X", "Y", "Z"),
                        default=None, help="the point looked at (default: the surface's centre)")
    render.add_argument("--view-up", type=coordinate, nargs=3, metavar=("X", "Y", "Z"),
                        default=[0.0, 0.0, 1.0], help="camera up direction")
    render.add_argument("--view-angle", type=view_angle, default=30.0, help="degrees")
    render.add_argument("--light", type=coordinate, nargs=3, metavar=("X", "Y", "Z"),
                        action="append", default=None,
                        help="a directional light toward (X, Y, Z); repeat for more (default: "
                        "one from the upper left, (-0.6, 0.5, 1))")
    render.add_argument("--light-intensity", type=non_negative_float, default=1.0,
                        help="intensity of each light")
    render.add_argument("--exposure", type=positive_float, default=3.0,
                        help="radiance scale before sRGB encoding")
    render.add_argument("--tiling", type=positive_float, nargs=2, metavar=("U", "V"),
                        default=[1.0, 1.0], help="texture coordinates are multiplied by these")
    render.add_argument("--background", type=colour, nargs=3, metavar=("R", "G", "B"),
                        default=[0.12, 0.12, 0.15], help="background colour")

    inspect = commands_.add_parser(
        "inspect", parents=[common], formatter_class=Formatter,
        help="say what a sample or model file holds",
        description="Say what a sample file, a model file, a UBO2014 .btf file or an image "
        "folder holds: sizes, directions, terms, spectrum, quantization, colour model.")
    inspect.add_argument("file", type=input_path, help="the file or folder")
    inspect.add_argument("--json", action="store_true", help="print JSON instead of text")

    synthesize = commands_.add_parser(
        "synthesize", parents=[common], formatter_class=Formatter,
        help="synthesize a built-in pattern's BTF over a mesh without texture coordinates",
        description="Synthesize a built-in pattern's BTF over a mesh (paper section 3.3): "
        "clean it (vtkBTFCleanSurface), retile it (vtkBTFRetile), give it an orientation "
        "field (vtkBTFOrientationField), ray trace and factorize the pattern's sample, find "
        "its 3D textons (vtkBTFTextonAnalysis), synthesize the surface texton map and the "
        "per-vertex geometry maps (vtkBTFSurfaceSynthesis) and shade the vertices under "
        "three lights (vtkBTFVertexShading); then (paper section 4.4) make an atlas of the "
        "mesh (vtkBTFAtlas), carry the orientation field to it (vtkBTFTransferOrientation), "
        "splat the per-vertex geometry maps into 2D maps over it (vtkBTFSplatGeometryMaps) "
        "and render it with the GPU mapper (vtkBTFPolyDataMapper) under the same camera and "
        "lights. Writes MESH_atlas.vtp, PATTERN_vertex_lights.png, PATTERN_textons.png, "
        "PATTERN_synthesized.vtp, PATTERN_mapper_lights.png, PATTERN_mapper_progressive.png, "
        "PATTERN_atlas_model.exr and report.json into --output.")
    synthesize.add_argument("mesh", type=mesh_file,
                            help="the mesh (" + ", ".join(meshes.EXTENSIONS) + ")")
    synthesize.add_argument("--output", type=output_folder, required=True,
                            help="folder for the pictures, the mesh and report.json")
    synthesize.add_argument("--pattern", choices=patterns, default="hole",
                            help="the built-in height field whose BTF is synthesized")
    target = synthesize.add_mutually_exclusive_group()
    target.add_argument("--vertices", type=non_negative_int, default=250000,
                        help="retile to about this many vertices (0: keep the cleaned mesh's)")
    target.add_argument("--edge-length", type=positive_float, default=None,
                        help="instead of --vertices: retile to this edge length (mesh units)")
    synthesize.add_argument("--max-hausdorff", type=positive_float, default=0.001,
                            help="the largest Hausdorff distance between the retiled and the "
                            "input mesh, as a fraction of the bounding-box diagonal")
    synthesize.add_argument("--direction", type=coordinate, nargs=3, metavar=("X", "Y", "Z"),
                            default=list(synthesis.VIEW_UP),
                            help="the user direction the orientation field follows")
    synthesize.add_argument("--terms", type=positive_int, default=12,
                            help="terms N per channel of the factorization (the geometry maps "
                            "the textons are found on and the vertices carry)")
    synthesize.add_argument("--textons", type=positive_int, default=64,
                            help="the number of 3D textons")
    synthesize.add_argument("--scale", type=positive_float, default=None,
                            help="sample texels per unit length on the mesh (default: one texel "
                            "per mean edge of the retiled mesh)")
    synthesize.add_argument("--levels", type=positive_int, default=None,
                            help="levels of the synthesis's mesh hierarchy, 3 to 12 (default: "
                            "vtkBTFSurfaceSynthesis's own, the fewest whose coarsest "
                            "neighbourhood spans a quarter of the sample: 5 for 128 texels)")
    synthesize.add_argument("--size", type=positive_int, default=128,
                            help="texels per side of the sample")
    synthesize.add_argument("--grid", type=positive_int, default=8,
                            help="samples per angular dimension of the sample")
    synthesize.add_argument("--rays", type=positive_int, default=4, help="jittered rays per texel")
    synthesize.add_argument("--seed", type=seed, default=1,
                            help="seed of the rays, the factorization, the textons and the "
                            "synthesis")
    synthesize.add_argument("--view", type=coordinate, nargs=3, metavar=("X", "Y", "Z"),
                            default=list(synthesis.VIEW_FROM),
                            help="direction from the mesh toward the camera of the pictures")
    synthesize.add_argument("--view-up", type=coordinate, nargs=3, metavar=("X", "Y", "Z"),
                            default=list(synthesis.VIEW_UP), help="camera up direction")
    synthesize.add_argument("--exposure", type=positive_float, default=3.0,
                            help="radiance scale before sRGB encoding")
    synthesize.add_argument("--image-size", type=positive_int, nargs=2,
                            metavar=("WIDTH", "HEIGHT"), default=[400, 400],
                            help="size of each picture in pixels")
    synthesize.add_argument("--atlas-size", type=int_in(1, 32768), default=synthesis.ATLAS_SIZE,
                            help="texels per side of the atlas and of the splatted geometry "
                            "maps (too small for the charts and the gutter: refused with the "
                            "smallest that works)")
    synthesize.add_argument("--atlas-gutter", type=int_in(0, 64), default=synthesis.ATLAS_GUTTER,
                            help="texels kept free between the atlas's charts and at its border")

    main = commands_.add_parser(
        "main", parents=[common], formatter_class=Formatter,
        help="the main job: the built-in samples, their sheets and figures",
        description="Generate the built-in samples and write their Fig. 1-style sheets, "
        "Table 1 and the factorization figures of one sample, the GPU renderings of some, "
        "and report.json.")
    main.add_argument("--output", type=output_folder, default="build/main",
                      help="folder for the pictures and report")
    main.add_argument("--patterns", nargs="+", default=list(patterns), choices=patterns,
                      help="the samples to generate")
    main.add_argument("--size", type=positive_int, default=128, help="texels per side")
    main.add_argument("--grid", type=positive_int, default=8,
                      help="samples per angular dimension")
    main.add_argument("--rays", type=positive_int, default=4, help="jittered rays per texel")
    main.add_argument("--seed", type=seed, default=1, help="seed of the ray placement")
    main.add_argument("--render", nargs="*", default=["hole", "bean", "weave"], choices=patterns,
                      action=Given,
                      help="the generated samples rendered with the GPU mapper (none: --render)")
    main.add_argument("--terms", type=positive_int, default=12, help="terms of the GPU renderings")
    main.add_argument("--factorize", default="hole", choices=patterns + ("none",), action=Given,
                      help="the generated sample to factorize for Table 1 and Figs. 1 and 9")
    main.add_argument("--synthesize", nargs="*", default=["hole", "bean", "weave"],
                      choices=patterns, action=Given,
                      help="the generated samples synthesized on libcgal-demo's bunny00.off "
                      "(none: --synthesize)")
    main.add_argument("--synthesis-vertices", type=positive_int, default=250000,
                      help="the bunny is retiled to about this many vertices (once, for all "
                      "the --synthesize samples)")
    main.add_argument("--synthesis-hausdorff", type=positive_float, default=0.001,
                      help="the largest Hausdorff distance of the retiled bunny to the input, "
                      "as a fraction of its bounding-box diagonal")
    main.add_argument("--synthesis-terms", type=positive_int, default=12,
                      help="terms of the geometry maps the textons are found on and the "
                      "vertices carry")
    main.add_argument("--synthesis-textons", type=positive_int, default=64,
                      help="3D textons of each synthesized sample")
    parser.set_defaults(given=frozenset())
    return parser


def check(parser, args):
    """The checks that involve several arguments or a file's contents."""
    sub = f"{parser.prog} {args.command}"

    def fail(message):
        parser.exit(2, f"{sub}: error: {message} (see {sub} --help)\n")

    if args.command == "factorize":
        kind = commands.input_kind(args.input)
        if kind not in ("sample", "ubo2014", "folder"):
            what = "a model file, not a sample" if kind == "model" else \
                "neither a vtkbtf sample file, a UBO2014 .btf file nor a folder"
            fail(f"argument input: {args.input}: is {what}")
        if os.path.abspath(args.input) == os.path.abspath(args.output):
            fail("the output would overwrite the input")
        if args.error_budget is None and "max_terms" in args.given:
            fail("argument --max-terms: only with --error-budget")
    if args.command == "render":
        if commands.input_kind(args.model) != "model":
            fail(f"argument model: {args.model}: is not a vtkbtf model file")
        if args.tcoords != "file" and args.mesh is None:
            fail("argument --tcoords: only with --mesh")
        if not any(args.view_up):
            fail("argument --view-up: must not be zero")
        if any(not any(light) for light in args.light or []):
            fail("argument --light: must not be zero")
        if args.camera is not None and args.camera == args.focal:
            fail("argument --camera: the camera sits on the --focal point")
    if args.command == "inspect" and commands.input_kind(args.file) is None:
        fail(f"argument file: {args.file}: is neither a vtkbtf sample or model file, a UBO2014 "
             ".btf file nor a folder")
    if args.command == "synthesize":
        for name in ("direction", "view", "view_up"):
            if not any(getattr(args, name)):
                fail(f"argument --{name.replace('_', '-')}: must not be zero")
        if np.linalg.norm(np.cross(args.view, args.view_up)) < 1e-9 * np.linalg.norm(
                args.view) * np.linalg.norm(args.view_up):
            fail("argument --view-up: parallel to --view")
        if args.atlas_size <= 2 * args.atlas_gutter:
            fail(f"argument --atlas-size: {args.atlas_size} texels leave no room inside a "
                 f"gutter of {args.atlas_gutter} at the border")
    if args.command == "main":
        # The defaults name samples that may not be generated; a sample
        # named on the command line must be.
        if args.factorize not in args.patterns + ["none"]:
            if "factorize" in args.given:
                fail(f"argument --factorize: {args.factorize} is not among --patterns")
            args.factorize = "none"
        missing = [p for p in args.render if p not in args.patterns]
        if missing and "render" in args.given:
            fail(f"argument --render: {', '.join(missing)} not among --patterns")
        args.render = [p for p in args.render if p in args.patterns]
        missing = [p for p in args.synthesize if p not in args.patterns]
        if missing and "synthesize" in args.given:
            fail(f"argument --synthesize: {', '.join(missing)} not among --patterns")
        args.synthesize = [p for p in args.synthesize if p in args.patterns]


RUN = {"generate": commands.generate, "factorize": commands.factorize, "render": commands.render,
       "inspect": commands.inspect, "synthesize": commands.synthesize}


def main(argv=None, prog="python3 -m vtkbtf"):
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(prog)
    args = parser.parse_args(argv)
    check(parser, args)
    monitor = progress.Monitor(args.progress)
    try:
        if args.command == "main":
            from vtkbtf import main_job

            main_job.run(args, monitor)
        else:
            RUN[args.command](args, monitor)
    except progress.StageError as error:
        sys.stdout.flush()
        sys.stderr.write(f"{prog}: error: {error}\n")
        return 1
    except KeyboardInterrupt:
        sys.stderr.write(f"{prog}: interrupted\n")
        return 130
    except BrokenPipeError:
        # Whoever read stdout has gone (| head): say nothing more there.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 1
    return 0
