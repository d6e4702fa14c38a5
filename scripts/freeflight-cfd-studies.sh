#!/usr/bin/env bash
# Thesis chapter 4's free-flight studies computed by the fluid solver, one run after another
# (docs/studies/freeflight-cfd.md): each about an hour per five wingbeats on one core (coarse
# grid). A run that is complete is skipped; one that stopped (a signal, the end of a session)
# continues from its checkpoint.flight into OUT/<run>-continued.
#   (a)  cases/freeflight-cfd.toml: the straight rigid body under the PD controller;
#   (b)  cases/freeflight-cfd-tethered-flexion.toml: straight, concave (+15 deg) and convex
#        (-15 deg) bodies held for two wingbeats; then the same bodies free;
#   (c)  passive flexion: E_j0 = 0.025, 0.03, 0.045, 0.1 MPa (E_j1 = 2 E_j0) and the rigid body,
#        five wingbeats free under the controller.
#
#   scripts/freeflight-cfd-studies.sh [FLEXFLY] [OUTPUT_FOLDER] [STUDY ...]   (build/flexfly, out, a b c)
set -euo pipefail

flexfly=${1:-build/flexfly}
out=${2:-out}
shift $(( $# < 2 ? $# : 2 )) || true
studies=("${@:-a b c}")
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-1}

# run NAME CASE [--set key=value ...]: complete -> skip; stopped with a checkpoint -> continue.
run() {
  local name=$1 case_file=$2
  shift 2
  local dir=$out/$name
  # A continued run that stopped too: its checkpoint is the newer one.
  if [[ -f $dir-continued/checkpoint.flight ]]; then
    rm -rf "$dir" && mv "$dir-continued" "$dir"
  fi
  if [[ -f $dir/case.resolved.toml && -f $dir/checkpoint.flight && -f $dir/done ]]; then
    echo "== $name: done"
    return
  fi
  if [[ -f $dir/checkpoint.flight ]]; then
    echo "== $name: continues from $dir/checkpoint.flight"
    "$flexfly" run "$case_file" "$@" --set freeflight.restart="$dir/checkpoint.flight" --output "$dir-continued"
    rm -rf "$dir" && mv "$dir-continued" "$dir"
  else
    echo "== $name"
    "$flexfly" run "$case_file" "$@" --output "$dir"
  fi
  touch "$dir/done"
}

for s in ${studies[*]}; do
  case $s in
    a) run freeflight-cfd cases/freeflight-cfd.toml ;;
    b)
      # The bent bodies fly the straight body's kinematics (a trim of each would cancel the moment).
      run tethered-flexion_0 cases/freeflight-cfd-tethered-flexion.toml
      row=$(sed -n 2p "$out/tethered-flexion_0/free_flight_wingbeats.csv")
      kin=(--set freeflight.trim=false --set freeflight.free_trim=false
           --set flapping.frequency="$(cut -d, -f5 <<< "$row")" --set flapping.stroke_plane="$(cut -d, -f6 <<< "$row")"
           --set flapping.positional_offset="$(cut -d, -f7 <<< "$row")")
      for f in 15 -15; do
        run "tethered-flexion_$f" cases/freeflight-cfd-tethered-flexion.toml --set freeflight.abdominal_flexion=$f "${kin[@]}"
      done
      for f in 15 -15; do
        run "freeflight-cfd-flexion_$f" cases/freeflight-cfd.toml --set freeflight.abdominal_flexion=$f
      done
      ;;
    c)
      for e in 0.025e6 0.03e6 0.045e6 0.1e6; do
        run "freeflight-cfd-E_j0_$e" cases/freeflight-cfd.toml --set freeflight.E_j0=$e
      done
      ;;
    *) echo "unknown study '$s' (a, b or c)" >&2; exit 2 ;;
  esac
done
