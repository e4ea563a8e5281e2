#!/usr/bin/env bash
# Quick start, command 1, exactly as README.md gives it (a test checks that the two agree).
set -euo pipefail
pip install -e ".[test]" && tetherdyn waves osu_sphere_test5 --at 0,0,-2 --duration 130 --plot out/waves.png --csv out/waves.csv
