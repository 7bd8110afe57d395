#!/usr/bin/python3
"""Writes an mpslab run's initial cloud and settings as a public MPS code's input, so that the peer runs the same
case: the same particles, spacing, time step, radii, surface threshold, compressibility, collision and gravity.

    peer_inputs.py mps_basic RUN_DIR OUT_DIR [--threads T] [--relaxation R]
    peer_inputs.py polymps RUN_DIR OUT_DIR --template POLYMPS/input/InputDamWall_INC.json [--relaxation R]

RUN_DIR is an mpslab run folder with resolved.toml and snapshot_0000.vtu (the cloud at t = 0). Only what the codes
share is translated: fluid, wall and dummy particles, the classic policies and a fixed time step; anything else is an
error (exit 2) that names the key.

MPS-Basic gets settings.yml and input.prof. PolyMPS gets input/case.json, its own 2-D particle-wall incompressible
input (the template, read from the user's PolyMPS sources) with the case's keys replaced, and input/case.grid; run it
in OUT_DIR with "case" on its standard input. The relaxation R is the PPE source term's coefficient: MPS-Basic's
relaxationCoefficientForPressure and PolyMPS's relax_pnd (mpslab's density constraint runs at 1.0). The surface test
is the number density alone in both: MPS-Basic's particle-distribution test is off, and PolyMPS's neighbour-count
condition is made always true.
"""
import json
import argparse
import pathlib
import sys
import tomllib
import xml.etree.ElementTree as ET

# mpslab's ParticleKind (operators/particle_cloud.hpp) -> MPS-Basic's ParticleType (src/particle.hpp)
MPS_BASIC_TYPE = {0: 1, 2: 2, 3: 3}


def fail(message):
    print(f"peer_inputs.py: {message}", file=sys.stderr)
    sys.exit(2)


def read_cloud(vtu):
    """The positions, velocities and kinds of an mpslab snapshot (ascii VTU)."""
    try:
        root = ET.parse(vtu).getroot()
    except (OSError, ET.ParseError) as error:
        fail(f"{vtu}: {error}")
    arrays = {a.get("Name"): a.text.split() for a in root.iter("DataArray")}
    for name in ("position", "velocity", "kind"):
        if name not in arrays:
            fail(f"{vtu}: no DataArray '{name}'; expected an mpslab snapshot")
    pos = [float(v) for v in arrays["position"]]
    vel = [float(v) for v in arrays["velocity"]]
    kind = [int(v) for v in arrays["kind"]]
    n = len(kind)
    return [(kind[i], pos[3 * i:3 * i + 3], vel[3 * i:3 * i + 3]) for i in range(n)]


def check_classic(cfg, path):
    """The settings that MPS-Basic shares with mpslab's classic step; anything else has no counterpart."""
    policies, time = cfg["policies"], cfg["time"]
    expected = {"constraint": "density", "gradient": "classic", "laplacian": "classic", "radius": "uniform",
                "weight": "none", "free_surface": "number_density", "shifting": "off", "collision": "on",
                "negative_pressure": "clamp", "surface_pressure": "particle"}
    for key, value in expected.items():
        if policies[key] != value:
            fail(f"{path}: policies.{key} = '{policies[key]}'; MPS-Basic has only '{value}'")
    if time["adaptive"]:
        fail(f"{path}: time.adaptive = true; expected a fixed time step (time.adaptive = false)")


def domain(cloud, cfg):
    """The box of the cloud widened by mpslab's domain margin: (x_min, y_min, x_max, y_max)."""
    xs = [p[1][0] for p in cloud]
    ys = [p[1][1] for p in cloud]
    margin = cfg["geometry"]["domain_margin"]
    return min(xs) - margin, min(ys) - margin, max(xs) + margin, max(ys) + margin


def write_mps_basic(cloud, cfg, out, threads, relaxation):
    out.mkdir(parents=True, exist_ok=True)
    lines = ["0", str(len(cloud))]
    for kind, (x, y, z), (u, v, w) in cloud:
        if kind not in MPS_BASIC_TYPE:
            fail(f"particle kind {kind} (soil) has no counterpart in MPS-Basic")
        lines.append(f"{MPS_BASIC_TYPE[kind]} {x!r} {y!r} {z!r} {u!r} {v!r} {w!r}")
    (out / "input.prof").write_text("\n".join(lines) + "\n")
    x0, y0, x1, y1 = domain(cloud, cfg)
    p, t = cfg["policies"], cfg["time"]
    settings = {
        "dim": 2, "particleDistance": cfg["particles"]["l0"], "dt": t["dt"], "endTime": t["end"],
        "outputPeriod": t["end"], "cflCondition": 1.0, "numPhysicalCores": threads,
        "domainMin": f"[{x0!r}, {y0!r}, 0.0]", "domainMax": f"[{x1!r}, {y1!r}, 0.0]",
        "defaultDensity": cfg["fluid"]["density"], "kinematicViscosity": cfg["fluid"]["viscosity"],
        "xyz-input": "true", "gravity": f"[0.0, {-cfg['gravity']!r}, 0.0]",
        "surfaceDetection-numberDensity-threshold": p["beta"],
        "surfaceDetection-particleDistribution": "false",
        "surfaceDetection-particleDistribution-threshold": 1.0,
        "pressureCalculationMethod": "Implicit", "compressibility": p["density_compressibility"],
        "relaxationCoefficientForPressure": relaxation, "soundSpeed": 10.0,
        "collisionDistanceRatio": p["collision_ratio"], "coefficientOfRestitution": p["collision_restitution"],
        "radiusRatioForNumberDensity": p["re_n"], "radiusRatioForGradient": p["re_n"],
        "radiusRatioForLaplacian": p["re_lap"], "particlesPath": "./input.prof", "outputVtkInBinary": "true",
    }
    (out / "settings.yml").write_text("".join(f"{k}: {v}\n" for k, v in settings.items()))


def write_polymps(cloud, cfg, out, template, relaxation):
    """PolyMPS's own input file, with the keys that define the case replaced; its particle types are mpslab's."""
    try:
        case = json.loads(template.read_text())
    except (OSError, json.JSONDecodeError) as error:
        fail(f"{template}: {error}; expected PolyMPS's input/InputDamWall_INC.json")
    (out / "input").mkdir(parents=True, exist_ok=True)
    lines = ["0", str(len(cloud))]
    for kind, (x, y, z), (u, v, w) in cloud:
        if kind not in MPS_BASIC_TYPE:
            fail(f"particle kind {kind} (soil) has no counterpart in PolyMPS")
        lines.append(f"{kind} {x!r} {y!r} {z!r} {u!r} {v!r} {w!r} 0.0 0.0")
    (out / "input" / "case.grid").write_text("\n".join(lines) + "\n")
    x0, y0, x1, y1 = domain(cloud, cfg)
    p, t = cfg["policies"], cfg["time"]
    steps = round(t["end"] / t["dt"])
    try:
        case["flags"]["wall_type"] = 0
        case["flags"]["output_VTU"]["type"] = 0
        case["pathNames"]["particle_grid_file"] = "input/case.grid"
        case["pathNames"]["vtu_output_folder"] = "output"
        case["domain"]["min"] = {"x": x0, "y": y0, "z": 0.0}
        case["domain"]["max"] = {"x": x1, "y": y1, "z": 0.0}
        case["physical"]["fluid_density"] = cfg["fluid"]["density"]
        case["physical"]["wall_density"] = cfg["fluid"]["density"]
        case["physical"]["kinematic_visc"] = cfg["fluid"]["viscosity"]
        case["physical"]["fluid_type"] = 0
        case["physical"]["gravity"] = {"x": 0.0, "y": -cfg["gravity"], "z": 0.0}
        num = case["numerical"]
        num.update({"dimension": 2, "particle_dist": cfg["particles"]["l0"], "time_step": t["dt"],
                    "final_time": t["end"] + 0.5 * t["dt"], "iter_output": steps, "CFL_number": 1.0, "weight_type": 0, "mps_type": 2})
        num["effective_radius"] = {"small": p["re_n"], "large": p["re_lap"]}
        num["gradient"].update({"type": 0, "correction": False, "relax_fact": 1.0})
        num["semi_implicit_mps"]["solver_type"] = 0
        num["semi_implicit_mps"]["weak_compressibility"]["alpha"] = p["density_compressibility"]
        num["semi_implicit_mps"]["source_term"]["relax_pnd"] = relaxation
        num["particle_shifting"]["type"] = 0
        num["pnd"]["type"] = 0
        num["free_surface_threshold"].update({"type": 0, "pnd": p["beta"], "neigh": 1.0e6})
        num["particle_collision"].update({"type": 0, "ratio": p["collision_restitution"],
                                          "dist_limit_ratio": p["collision_ratio"]})
    except (KeyError, TypeError) as error:
        fail(f"{template}: no key {error}; expected PolyMPS's input/InputDamWall_INC.json")
    (out / "input" / "case.json").write_text(json.dumps(case, indent=1) + "\n")
    (out / "output").mkdir(exist_ok=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("peer", choices=["mps_basic", "polymps"])
    parser.add_argument("run_dir", type=pathlib.Path)
    parser.add_argument("out_dir", type=pathlib.Path)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--relaxation", type=float, default=1.0)
    parser.add_argument("--template", type=pathlib.Path, help="PolyMPS's input/InputDamWall_INC.json")
    args = parser.parse_args()
    resolved = args.run_dir / "resolved.toml"
    try:
        cfg = tomllib.loads(resolved.read_text())
    except (OSError, tomllib.TOMLDecodeError) as error:
        fail(f"{resolved}: {error}")
    check_classic(cfg, resolved)
    cloud = read_cloud(args.run_dir / "snapshot_0000.vtu")
    if args.peer == "mps_basic":
        write_mps_basic(cloud, cfg, args.out_dir, args.threads, args.relaxation)
    elif args.template is None:
        fail("polymps needs --template POLYMPS/input/InputDamWall_INC.json")
    else:
        write_polymps(cloud, cfg, args.out_dir, args.template, args.relaxation)


if __name__ == "__main__":
    main()
