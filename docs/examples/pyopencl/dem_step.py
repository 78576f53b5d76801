#!/usr/bin/env python3
"""dem_step.py: steps viper's DEM of spheres from another OpenCL host (docs/kernels.md).

Builds the installed kernels (share/viper/kernels) with pyopencl and drives one DEM step the way
DemSimulator's fused program does:

    dem_forces once (the forces of the initial state), then per step
    verlet_advance_positions, verlet_advance_rotations, dem_forces,
    verlet_advance_velocities, verlet_advance_angular_velocities

The neighbour lists are built here on the host: every other sphere, ascending. A contact sum
only sees the spheres that touch, in list order, so these lists give the same bits as viper's
broad phase (canonical lists, ascending j, docs/broadphase.md) as long as they hold every
touching pair.

    python3 dem_step.py --kernels <prefix>/share/viper/kernels --scene scene.json [--compare]

The scene file is JSON ("viper dem_step 1", written by tests/install/dem_step_reference.cpp):
step parameters, the material pair table, the spheres' initial state and the walls; with
--compare, also the state DemSimulator reached after the same steps, which the result must
match bit for bit (exit 1 and the first difference otherwise). Exit 77: pyopencl is missing.
"""
import argparse
import json
import sys

try:
    import numpy as np
    import pyopencl as cl
except ImportError as missing:  # the test skips (SKIP_RETURN_CODE 77)
    print("dem_step.py: needs python3-pyopencl and numpy (%s)" % missing)
    sys.exit(77)

LOCAL_SIZE = 64  # VP_PARTICLE_LOCAL_SIZE, kernels/common/viper_shared.h

# The structs of kernels/common/viper_shared.h (sizes and offsets: docs/kernels.md).
CONTACT_PARAMS = np.dtype([("stiffness", np.float32), ("normal_damping", np.float32),
                           ("tangential_damping", np.float32), ("friction", np.float32)])
# The boundary fields stay zero here: walls at rest (docs/dem.md, "The moving boundary").
DEM_PARAMS = np.dtype({
    "names": ["gravity", "external_force", "boundary_offset", "boundary_offset_low",
              "boundary_velocity", "dt", "half_dt", "sphere_count", "wall_count",
              "material_count", "pad0", "pad1", "pad2"],
    "formats": [(np.float32, 4)] * 5 + [np.float32, np.float32, np.uint32, np.uint32, np.uint32,
                                        np.uint32, np.uint32, np.uint32],
    "offsets": [0, 16, 32, 48, 64, 80, 84, 88, 92, 96, 100, 104, 108],
    "itemsize": 112})


def float4s(rows, w=0.0):
    """xyz rows (or xyzw rows) as an (n, 4) float32 array; the w of xyz rows is `w`."""
    out = np.full((max(len(rows), 1), 4), w, dtype=np.float32)
    for i, row in enumerate(rows):
        out[i, :len(row)] = row
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--kernels", required=True, help="the installed kernels' folder")
    parser.add_argument("--scene", required=True, help="scene JSON (viper dem_step 1)")
    parser.add_argument("--compare", action="store_true",
                        help="compare with the scene's expected state, bit for bit")
    args = parser.parse_args()
    with open(args.scene) as f:
        scene = json.load(f)
    if scene.get("format") != "viper dem_step 1":
        sys.exit("%s: not a 'viper dem_step 1' scene" % args.scene)

    platform = cl.get_platforms()[0]
    context = cl.Context([platform.get_devices()[0]])
    queue = cl.CommandQueue(context)
    options = ["-cl-std=CL1.2", "-I", args.kernels]  # what viper passes, plus the include root

    def program(path):
        with open("%s/%s" % (args.kernels, path)) as f:
            return cl.Program(context, f.read()).build(options=options)

    dem = program("dem/dem.cl")
    verlet = program("integrators/velocity_verlet.cl")

    s, w = scene["spheres"], scene["walls"]
    n, walls, materials = len(s["radius"]), len(w["material"]), scene["material_count"]
    host = {
        "position": float4s(s["position"]),
        "position_low": float4s(s["position_low"]),
        "velocity": float4s(s["velocity"]),
        "angular_velocity": float4s(s["angular_velocity"]),
        "orientation": float4s(s["orientation"]),
        "force": float4s([]).repeat(n, axis=0),
        "torque": float4s([]).repeat(n, axis=0),
        "radius": np.array(s["radius"], dtype=np.float32),
        "mass": np.array(s["mass"], dtype=np.float32),
        "material": np.array(s["material"], dtype=np.uint32),
        "max_overlap": np.zeros(n, dtype=np.float32),
        "wall_point": float4s(w["point"]),
        "wall_normal": float4s(w["normal"]),
        "wall_material": np.array(w["material"] or [0], dtype=np.uint32),
        "pairs": np.array([tuple(p) for p in scene["pairs"]], dtype=CONTACT_PARAMS),
        # every other sphere, ascending: capacity n - 1 per sphere
        "neighbour_counts": np.full(n, n - 1, dtype=np.uint32),
        "neighbours": np.array([j for i in range(n) for j in range(n) if j != i] or [0],
                               dtype=np.uint32),
    }
    flags = cl.mem_flags.READ_WRITE | cl.mem_flags.COPY_HOST_PTR
    buf = {name: cl.Buffer(context, flags, hostbuf=array) for name, array in host.items()}

    p = np.zeros((), dtype=DEM_PARAMS)
    p["gravity"][:3] = scene["params"]["gravity"]
    p["external_force"][:3] = scene["params"]["external_force"]
    dt = np.float32(scene["params"]["dt"])
    p["dt"], p["half_dt"] = dt, np.float32(0.5) * dt
    p["sphere_count"], p["wall_count"], p["material_count"] = n, walls, materials
    count = np.uint32(n)

    # One work-item per sphere; the global size is rounded up to the local size and the
    # kernels return for i >= count.
    global_size = ((n + LOCAL_SIZE - 1) // LOCAL_SIZE * LOCAL_SIZE,)
    local_size = (LOCAL_SIZE,)

    def forces():
        dem.dem_forces(queue, global_size, local_size, buf["position"], buf["position_low"],
                       buf["velocity"], buf["angular_velocity"], buf["radius"],
                       buf["material"], buf["neighbour_counts"], buf["neighbours"],
                       np.uint32(n - 1), buf["wall_point"], buf["wall_normal"],
                       buf["wall_material"], buf["mass"], buf["pairs"], buf["force"],
                       buf["torque"], buf["max_overlap"], p)

    forces()
    for _ in range(scene["steps"]):
        verlet.verlet_advance_positions(queue, global_size, local_size, buf["position"],
                                        buf["position_low"], buf["velocity"], buf["force"],
                                        buf["mass"], dt, count)
        verlet.verlet_advance_rotations(queue, global_size, local_size,
                                        buf["angular_velocity"], buf["orientation"],
                                        buf["torque"], buf["mass"], buf["radius"], dt, count)
        forces()
        verlet.verlet_advance_velocities(queue, global_size, local_size, buf["velocity"],
                                         buf["force"], buf["mass"], dt, count)
        verlet.verlet_advance_angular_velocities(queue, global_size, local_size,
                                                 buf["angular_velocity"], buf["torque"],
                                                 buf["mass"], buf["radius"], dt, count)
    result = {}
    for name in ("position", "position_low", "velocity", "angular_velocity", "orientation",
                 "force", "torque"):
        cl.enqueue_copy(queue, host[name], buf[name])
        result[name] = host[name]
    queue.finish()
    print("dem_step.py: %d steps of %d spheres and %d walls on %s"
          % (scene["steps"], n, walls, context.devices[0].name))

    if not args.compare:
        json.dump({k: v[:, :4 if k == "orientation" else 3].tolist() for k, v in result.items()},
                  sys.stdout)
        print()
        return 0
    for name, value in result.items():
        width = 4 if name == "orientation" else 3
        expected = np.array(scene["expected"][name], dtype=np.float32)
        got = np.ascontiguousarray(value[:, :width])
        differ = np.argwhere(got.view(np.uint32) != expected.view(np.uint32))
        if len(differ):
            i, c = differ[0]
            print("dem_step.py: %s of sphere %d, component %d: %r here, %r from DemSimulator "
                  "(%d components differ)" % (name, i, c, float(got[i, c]),
                                              float(expected[i, c]), len(differ)))
            return 1
    print("dem_step.py: the same bits as DemSimulator (%s)" % ", ".join(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
