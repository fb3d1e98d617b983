#!/usr/bin/env bash
# The batch engine's check on a machine with an accelerator, in one command (issue 55):
# installs the warp extra where it is missing (from PyPI, or offline from WHEELS=<folder of
# wheels>), prints the device, 16 s trials per second at 256 to 8,192 worlds and the
# fidelity figures (bench/bench_warp.py), and writes them to OUT (default
# bench/warp-device.json). About 2 minutes of kernel compilation the first time, then
# cached under ~/.cache/warp; meant to finish in under 5 minutes on one GPU.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
OUT=${OUT:-bench/warp-device.json}
WORLDS=${WORLDS:-256,1024,4096,8192}
if ! "$PYTHON" -c "import mujoco_warp, snakebot" 2>/dev/null; then
  if [ -n "${WHEELS:-}" ]; then
    "$PYTHON" -m pip install --quiet --no-index --find-links "$WHEELS" -e '.[warp]'
  else
    "$PYTHON" -m pip install --quiet -c constraints.txt -e '.[warp]'
  fi
fi
"$PYTHON" -c "import warp as wp; wp.config.quiet = True; wp.init(); d = wp.get_device(); print('device:', d.alias, getattr(d, 'name', ''))"
# The CPU-against-CPU controls are the same on every machine (docs/benchmarks.md has them).
exec timeout 290 "$PYTHON" bench/bench_warp.py --worlds "$WORLDS" --skip-controls --out "$OUT"
