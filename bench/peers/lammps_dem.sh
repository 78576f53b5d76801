#!/usr/bin/env bash
# lammps_dem.sh — runs LAMMPS and viper on the identical DEM scene and prints both throughputs.
#
#   bench/peers/lammps_dem.sh [N=65536] [dense|agitated] [steps=2000] [ranks=2] [rounds=1]
#
# With rounds > 1, LAMMPS and viper run alternately that many times and the medians are printed:
# this machine's speed drifts by up to 2× within minutes, so only interleaved runs compare.
#
# Scene (= bench/dem_benchmark.cpp): simple-cubic lattice of spheres R = 0.5 (spacing 1.0 dense,
# 1.05 agitated), ρ = 1000 (m = 523.6 kg), box of walls, gravity 9.81, dt = 1e-4,
# k_n = 1e7 N/m, c_n = c_t = 2e4 N·s/m, μ = 0.5. LAMMPS pair_style gran/hooke (no shear
# history) is the same model with damping written as γ m_eff: γ = c / m_eff, m_eff = m/2
# between spheres and m against walls (fix wall/gran). Differences: this LAMMPS (2022) has no
# limit_damping for fix wall/gran, so its wall normal force may turn attractive while viper's is
# clamped at 0 (walls touch only the outer layer). Needs: apt-get install lammps openmpi-bin
# and a release build (./setup.sh build release).
set -euo pipefail
cd "$(dirname "$0")/../.."
n="${1:-65536}"; kind="${2:-dense}"; steps="${3:-2000}"; ranks="${4:-2}"; rounds="${5:-1}"
side=$(python3 -c "import math; print(round(math.ceil($n ** (1/3))))")
spacing=1.0; speed=0.0
if [ "$kind" = agitated ]; then spacing=1.05; speed=2.0; fi
extent=$(python3 -c "print($side * $spacing)")
mass=$(python3 -c "import math; print(4/3*math.pi*0.5**3*1000)")
gamma_pair=$(python3 -c "print(2e4 / ($mass / 2))")
gamma_wall=$(python3 -c "print(2e4 / $mass)")
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT  # KEEP=1 keeps the LAMMPS files
cat > "$work/in.dem" <<LAMMPS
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
if [ "$kind" = agitated ]; then
  sed -i "s|^velocity        all set NULL NULL NULL|velocity        all create 1.0 7 dist uniform loop geom\nvelocity        all scale $speed|" "$work/in.dem"
fi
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
  POCL_CACHE_DIR="${POCL_CACHE_DIR:-$PWD/build/pocl-cache}" build/release/bin/dem_benchmark \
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
