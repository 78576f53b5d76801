#!/usr/bin/env bash
# lammps_dem.sh — runs LAMMPS and viper on the identical DEM scene and prints both throughputs.
#
#   bench/peers/lammps_dem.sh [N=65536] [scene=dense] [steps=2000] [ranks=2] [rounds=1]
#
# With rounds > 1, LAMMPS and viper run alternately that many times and the medians are printed:
# this machine's speed drifts by up to 2× within minutes, so only interleaved runs compare.
#
# Scenes:
#   dense, agitated — (= bench/dem_benchmark.cpp) simple-cubic lattice of spheres R = 0.5
#     (spacing 1.0 dense, 1.05 agitated with random velocities), ρ = 1000 (m = 523.6 kg), box of
#     walls, gravity 9.81, dt = 1e-4, k_n = 1e7 N/m, c_n = c_t = 2e4 N·s/m, μ = 0.5.
#   dense_shuffled, agitated_shuffled — the same lattices; viper stores them in random order
#     (LAMMPS keeps its own order: it sorts atoms spatially itself, `atom_modify sort`).
#   pour — viper's embedded default scene (N is ignored: 25 000), the first `steps` steps of
#     its fall: R uniform in [0.475, 0.525], ρ = 2500, k_n = 1e9 N/m, c_n = c_t = 1.8e5 N·s/m,
#     μ = 0.4 (glass–glass and glass–steel: pairs take the smaller), a closed 30 × 60 × 30 box,
#     v = (0, −1, 0) + uniform ±0.1 per component, skin 0.105 (viper: 0.2 r_max). LAMMPS reads
#     viper's spheres of step 0 (placed at random without overlap by the scene's generator;
#     this LAMMPS's create_atoms has no overlap test) from a data file.
# LAMMPS pair_style gran/hooke (no shear history) is the same model with damping written as
# γ m_eff: γ = c / m_eff, m_eff = m/2 between spheres and m against walls (fix wall/gran); for the
# polydisperse pour m is that of R = 0.5, so LAMMPS damps the largest pairs up to 17% more and
# the smallest up to 14% less than viper. Differences: this LAMMPS (2022) has no limit_damping for
# fix wall/gran, so its wall normal force may turn attractive while viper's is clamped at 0.
# Needs: apt-get install lammps openmpi-bin and a release build (./setup.sh build release; or
# VIPER_BIN=build/ci/bin for the ci preset's).
set -euo pipefail
cd "$(dirname "$0")/../.."
n="${1:-65536}"; kind="${2:-dense}"; steps="${3:-2000}"; ranks="${4:-2}"; rounds="${5:-1}"
case "$kind" in
  dense|agitated|dense_shuffled|agitated_shuffled|pour) ;;
  *) echo "lammps_dem.sh: unknown scene '$kind' (dense, agitated, dense_shuffled, agitated_shuffled, pour)" >&2; exit 2 ;;
esac
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT  # KEEP=1 keeps the LAMMPS files
bin="${VIPER_BIN:-build/release/bin}"
if [ "$kind" = pour ]; then
  # The default scene's own spheres (positions, radii, masses, velocities of step 0, from viper's
  # CSV frame) as a LAMMPS data file: both codes start from the same configuration.
  n=25000
  POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}" "$bin/viper" run -n 0 -o "$work/frames" \
    -f csv -e 1 -q > /dev/null
  python3 - "$work/frames/pour_00000000.csv" "$work/pour.data" <<'PYTHON'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
with open(sys.argv[2], "w") as out:
    out.write(f"viper default scene\n\n{len(rows)} atoms\n1 atom types\n\n"
              "0 30 xlo xhi\n0 60 ylo yhi\n0 30 zlo zhi\n\nAtoms # sphere\n\n")
    for i, r in enumerate(rows, 1):
        radius, mass = float(r["radius"]), float(r["mass"])
        density = mass / (4 / 3 * math.pi * radius**3)
        out.write(f"{i} 1 {2 * radius!r} {density!r} {r['x']} {r['y']} {r['z']}\n")
    out.write("\nVelocities\n\n")
    for i, r in enumerate(rows, 1):
        out.write(f"{i} {r['velocity_x']} {r['velocity_y']} {r['velocity_z']} 0 0 0\n")
PYTHON
  mass=$(python3 -c "import math; print(4/3*math.pi*0.5**3*2500)")
  gamma_pair=$(python3 -c "print(1.8e5 / ($mass / 2))")
  gamma_wall=$(python3 -c "print(1.8e5 / $mass)")
  cat > "$work/in.dem" <<LAMMPS
units           si
atom_style      sphere
atom_modify     map array
boundary        f f f
read_data       $work/pour.data
pair_style      gran/hooke 1e9 0 $gamma_pair $gamma_pair 0.4 1 limit_damping
pair_coeff      * *
fix             walls_x all wall/gran hooke 1e9 0 $gamma_wall $gamma_wall 0.4 1 xplane 0 30
fix             walls_y all wall/gran hooke 1e9 0 $gamma_wall $gamma_wall 0.4 1 yplane 0 60
fix             walls_z all wall/gran hooke 1e9 0 $gamma_wall $gamma_wall 0.4 1 zplane 0 30
fix             integrate all nve/sphere
fix             g all gravity 9.81 vector 0 -1 0
comm_modify     vel yes
neighbor        0.105 bin
neigh_modify    delay 0 every 1 check yes
timestep        1e-4
thermo          1000
run             $steps
LAMMPS
fi
side=$(python3 -c "import math; print(round(math.ceil($n ** (1/3))))")
spacing=1.0; speed=0.0
case "$kind" in agitated*) spacing=1.05; speed=2.0 ;; esac
extent=$(python3 -c "print($side * $spacing)")
mass=$(python3 -c "import math; print(4/3*math.pi*0.5**3*1000)")
gamma_pair=$(python3 -c "print(2e4 / ($mass / 2))")
gamma_wall=$(python3 -c "print(2e4 / $mass)")
[ "$kind" = pour ] || cat > "$work/in.dem" <<LAMMPS
units           si
atom_style      sphere
atom_modify     map array
boundary        f f f
region          box block 0 $extent 0 $extent 0 $extent units box
create_box      1 box
lattice         sc $spacing origin 0.5 0.5 0.5
create_atoms    1 box
variable        keep equal count(all)
set             type 1 diameter 1.0 density 1000
velocity        all create 1e-30 1 dist uniform
velocity        all set NULL NULL NULL
pair_style      gran/hooke 1e7 0 $gamma_pair $gamma_pair 0.5 1 limit_damping
pair_coeff      * *
fix             walls_x all wall/gran hooke 1e7 0 $gamma_wall $gamma_wall 0.5 1 xplane 0 $extent
fix             walls_y all wall/gran hooke 1e7 0 $gamma_wall $gamma_wall 0.5 1 yplane 0 $extent
fix             walls_z all wall/gran hooke 1e7 0 $gamma_wall $gamma_wall 0.5 1 zplane 0 $extent
fix             integrate all nve/sphere
fix             g all gravity 9.81 vector 0 -1 0
comm_modify     vel yes
neighbor        0.1 bin
neigh_modify    delay 0 every 1 check yes
timestep        1e-4
thermo          1000
run             $steps
LAMMPS
case "$kind" in agitated*)
  sed -i "s|^velocity        all set NULL NULL NULL|velocity        all create 1.0 7 dist uniform loop geom\nvelocity        all scale $speed|" "$work/in.dem" ;;
esac
# Only the first $n atoms of the lattice are kept, as in viper.
sed -i "s|^variable        keep equal count(all)|group           extra id > $n\ndelete_atoms    group extra|" "$work/in.dem"

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
viper_json="$work/viper.json"
rate() {
  python3 -c "import json; print(next(b['particle_steps_per_second'] for b in json.load(open('$viper_json'))['benchmarks'] if b['name'].startswith('$1/')))"
}
lammps_rates=(); thesis_rates=(); fast_rates=()
for round in $(seq "$rounds"); do
  mpirun --oversubscribe -np "$ranks" lmp -in "$work/in.dem" -log "$work/log.lammps" > "$work/out.txt"
  loop=$(grep -m1 "^Loop time of" "$work/out.txt")
  seconds=$(echo "$loop" | awk '{print $4}')
  atoms=$(echo "$loop" | awk '{print $(NF-1)}')
  lammps_rates+=("$(python3 -c "print($steps * $atoms / $seconds)")")
  # Both viper programs on the same scene: the thesis program (the readable reference path) and
  # the fast program (dem_fast_step.hpp), bit-identical results.
  POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}" "$bin/dem_benchmark" \
    --benchmark_filter="^${kind}(_fast)?/$n/" --benchmark_format=json > "$viper_json"
  thesis_rates+=("$(rate "$kind")")
  fast_rates+=("$(rate "${kind}_fast")")
  printf "round %s: LAMMPS %.3g, viper thesis %.3g, viper fast %.3g particle-steps/s\n" "$round" \
    "${lammps_rates[-1]}" "${thesis_rates[-1]}" "${fast_rates[-1]}"
done
median() { python3 -c "import statistics, sys; print(statistics.median(map(float, sys.argv[1:])))" "$@"; }
lammps_rate=$(median "${lammps_rates[@]}")
thesis_rate=$(median "${thesis_rates[@]}")
fast_rate=$(median "${fast_rates[@]}")
printf "scene: %s, N = %s (LAMMPS kept %s), %s steps, medians of %s rounds\n" "$kind" "$n" "$atoms" \
  "$steps" "$rounds"
printf "LAMMPS gran/hooke, %s MPI ranks: %.3g particle-steps/s\n" "$ranks" "$lammps_rate"
printf "viper thesis program (PoCL):     %.3g particle-steps/s, ratio %.2f\n" "$thesis_rate" \
  "$(python3 -c "print($thesis_rate / $lammps_rate)")"
printf "viper fast program (PoCL):       %.3g particle-steps/s, ratio %.2f\n" "$fast_rate" \
  "$(python3 -c "print($fast_rate / $lammps_rate)")"
