# SPDX-License-Identifier: GPL-3.0-or-later
#
# Sourced by run, workPrecision, growthPairs, scaling and updateCost: the set-up shared by both engines, the driver
# build, and one function per deposit. Expects here, libnscd, window, tmaxLarge.
# ---- set-up shared by both engines (see README.md for the reasons)
h=1e-3          # libnscd time step, s
tol=1e-4        # NLGS tolerance (library residual)
maxIter=2000    # NLGS iteration cap per step
mu=0.4          # Coulomb friction, grain-grain and grain-wall
vrest=5e-3      # "at rest": max grain speed below this (m/s) ...
tmax=1.0        # ... or this physical time (s)
young=2e8       # LIGGGHTS Young's modulus, Pa
poisson=0.25
erest=0.1       # LIGGGHTS restitution (0 is not allowed)
dtfrac=0.2      # LIGGGHTS time step as a fraction of the Rayleigh time of the smallest grain
rmin=0.9e-3
density=2500
ovevery=20      # LIGGGHTS overlap sampling interval, steps

build="$here/build"
runs="$build/runs"
mkdir -p "$runs"
echo "== building the driver against $libnscd"
cmake -S "$here" -B "$build/cmake" -DNSCD_LIBNSCD="$libnscd" -DCMAKE_BUILD_TYPE=Release >"$build/cmake.log" 2>&1 \
    || { cat "$build/cmake.log"; exit 1; }
cmake --build "$build/cmake" >>"$build/cmake.log" 2>&1 || { cat "$build/cmake.log"; exit 1; }
deposit="$build/cmake/deposit"

# Rayleigh time of the smallest grain and the LIGGGHTS step
read -r trayleigh dt < <(python3 -c "
import math
E,nu,rho,r,f=$young,$poisson,$density,$rmin,$dtfrac
G=E/(2*(1+nu)); t=math.pi*r*math.sqrt(rho/G)/(0.1631*nu+0.8766)
print('%.6e %.6e'%(t,f*t))")
chunk=2000                                    # LIGGGHTS steps between rest checks
nchunk=$(python3 -c "import math; print(math.ceil($tmax/($chunk*$dt)))")

# nscd_case dim n [seed [tolerance [name]]]: the libnscd deposit (seed 1 and $tol by default)
nscd_case() {
    local dim=$1 n=$2 seed=${3:-1} caseTol=${4:-$tol}
    local name=${5:-"nscd${1}d_$2"} extra=""
    if [ "$n" -ge 100000 ]; then extra="--tmax $tmaxLarge"; fi
    echo "== libnscd ${dim}D N=$n seed $seed tolerance $caseTol $extra"
    local load_start
    load_start=$(cut -d' ' -f1 /proc/loadavg)
    nice -n 10 "$deposit" --dim "$dim" --n "$n" --h $h --tol "$caseTol" --max-iter $maxIter --mu $mu --vrest $vrest \
        --tmax $tmax --seed "$seed" --window "$window" $extra --init "$runs/$name.init" --out "$runs/$name.xyzr" \
        >"$runs/$name.log" 2>&1 \
        || { echo "libnscd ${dim}D N=$n failed:"; tail "$runs/$name.log"; }
    printf 'load_start %s\nload_end %s\n' "$load_start" "$(cut -d' ' -f1 /proc/loadavg)" >"$runs/$name.load"
}

# need_liggghts: Debian's liggghts, installed when missing (bin/nscdInstallPackages), for the side-by-side runs (6b)
need_liggghts() {
    command -v liggghts >/dev/null || "$project/bin/nscdInstallPackages" liggghts || exit 1
}

# liggghts_case n [seed [name]]: the LIGGGHTS deposit of the same initial grains
liggghts_case() {
    local n=$1 seed=${2:-1}
    local d="$runs/${3:-"liggghts3d_$1"}"
    mkdir -p "$d"
    echo "== LIGGGHTS 3D N=$n seed $seed"
    "$deposit" --dim 3 --n "$n" --seed "$seed" --init "$d/init.txt" --init-only >"$d/geometry.txt"
    local lx ly lz tmin
    lx=$(awk '$1=="lx"{print $2}' "$d/geometry.txt")
    ly=$(awk '$1=="ly"{print $2}' "$d/geometry.txt")
    lz=$(awk '$1=="lz"{print $2}' "$d/geometry.txt")
    # same rest criterion as the driver: not before the free-fall time of the top grain
    tmin=$(awk '!/^#/ && $3>m{m=$3} END{printf "%.6g", sqrt(2*m/9.81)}' "$d/init.txt")
    awk -v lx="$lx" -v ly="$ly" -v lz="$lz" -v rho=$density '
        !/^#/ {n++; x[n]=$1; y[n]=$2; z[n]=$3; r[n]=$4}
        END {print "LIGGGHTS data file written by benchmarks/dryDeposit/run\n"; print n " atoms"; print "1 atom types\n"
             printf "%.10g %.10g xlo xhi\n%.10g %.10g ylo yhi\n%.10g %.10g zlo zhi\n\nAtoms\n\n", \
                    -0.001, lx + 0.001, -0.001, ly + 0.001, -0.001, lz + 0.005
             for (i = 1; i <= n; i++) printf "%d 1 %.10e %g %.10e %.10e %.10e\n", i, 2*r[i], rho, x[i], y[i], z[i]}' \
        "$d/init.txt" >"$d/init.data"
    sed -e "s|@DATA@|init.data|; s|@SKIN@|0.0005|; s|@YOUNG@|$young|g; s|@POISSON@|$poisson|; s|@EREST@|$erest|g" \
        -e "s|@MU@|$mu|; s|@DT@|$dt|g; s|@DTFRAC@|$dtfrac|; s|@LX@|$lx|g; s|@LY@|$ly|g; s|@CHUNK@|$chunk|g" \
        -e "s|@OVEVERY@|$ovevery|g; s|@OVFILE@|overlap.txt|; s|@NCHUNK@|$nchunk|; s|@TMIN@|$tmin|; s|@VREST@|$vrest|" \
        -e "s|@DUMP@|final.dump|" "$here/liggghts.in.template" >"$d/in.deposit"
    local load_start
    load_start=$(cut -d' ' -f1 /proc/loadavg)
    (cd "$d" && nice -n 10 /usr/bin/time -f "time_cpu_user %U\ntime_cpu_sys %S\ntime_wall %e\ntime_maxrss_kib %M" -o time.txt \
        liggghts -in in.deposit -log log.liggghts >stdout.txt 2>&1) || { echo "LIGGGHTS N=$n failed:"; tail "$d/stdout.txt"; return; }
    printf 'load_start %s\nload_end %s\n' "$load_start" "$(cut -d' ' -f1 /proc/loadavg)" >"$d/load.txt"
    awk '/^ITEM: ATOMS/{on=1; next} on && NF==5 {print $2, $3, $4, $5}' "$d/final.dump" >"$d/final.xyzr"
    "$deposit" --dim 3 --n "$n" --phi "$d/final.xyzr" >"$d/phi.txt"
}

