#!/usr/bin/env bash
# Measures `capsim render` speed as docs/rendering.md reports it: a 1024x1024
# frame of the paper-resolution capsule (15,761 particles) per view, 5 runs
# each including start-up and the PNG write (median and best wall time, and
# the CPU time of the median run), then 100-frame sequences in one context.
#   render/measure-speed.sh [CAPSIM_BINARY] [WORK_DIR]
# On a shared machine, `nice -n -15 render/measure-speed.sh ...` (as root)
# keeps other jobs from inflating the figures.
set -euo pipefail
capsim="${1:-build/capsim}"
work="${2:-/tmp/capsim-render-speed}"
mkdir -p "$work"
if [[ ! -f "$work/run/run.h5" ]]; then
  "$capsim" run paper/scenes/validation.ini -o "$work/run" --set lattice.spacing=1.07e-6 \
    --set run.max_steps=99 --set output.frame_interval=2e-9 --set output.observable_interval=1e-9 --threads 2 -q
fi
# Prints "wall user+sys" in seconds.
timed() { /usr/bin/time -f "%e %U %S" "$@" 2>&1 >/dev/null | tail -1 | awk '{printf "%.2f %.2f\n", $1, $2 + $3}'; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for view in cutaway top side iso; do
  runs=$(for i in 1 2 3 4 5; do timed "$capsim" render "$work/run/run.h5" --view "$view" -q -o "$work/$view.png"; done | sort -n)
  echo "$view 1024x1024: median $(echo "$runs" | sed -n 3p | awk '{print $1 " s wall, " $2 " s CPU"}'), best $(echo "$runs" | head -1 | cut -d' ' -f1) s"
done
mkdir -p "$work/seq"
for view in cutaway iso; do
  read -r wall cpu < <(timed "$capsim" render "$work/run/run.h5" --view "$view" --frames all -q -o "$work/seq/${view}_%04d.png")
  echo "$view 100 frames 1024x1024: $wall s wall, $cpu s CPU ($(echo "scale=3; $wall / 100" | bc) s per frame)"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
